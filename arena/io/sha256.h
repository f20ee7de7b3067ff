// Streaming SHA-256 (FIPS 180-4) over libcrypto's EVP interface, for the match log digest
// (DESIGN.md section 4: every match summary carries a digest of its log). Bytes are fed as
// they are written; hex_digest() finishes the hash once and returns 64 lower-case hex digits.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace arena {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::string_view bytes);
  // The digest of everything fed so far; later calls return the same value and update() is
  // ignored after the first call.
  std::string hex_digest();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  std::string digest_;
};

// The digest of one string.
std::string sha256_hex(std::string_view bytes);

}  // namespace arena
