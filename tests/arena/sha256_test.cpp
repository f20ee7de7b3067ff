// SHA-256: the FIPS 180-4 test vectors, and streaming equals hashing in one piece.
#include "arena/io/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace arena {
namespace {

TEST(Sha256Test, MatchesFipsTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256Test, StreamingEqualsOnePiece) {
  const std::string text = "{\"type\":\"header\"}\n{\"type\":\"frame\",\"tick\":0}\n";
  Sha256 hash;
  for (char c : text) hash.update(std::string_view(&c, 1));
  EXPECT_EQ(hash.hex_digest(), sha256_hex(text));
  EXPECT_EQ(hash.hex_digest(), sha256_hex(text));  // finishing twice gives the same digest
}

}  // namespace
}  // namespace arena
