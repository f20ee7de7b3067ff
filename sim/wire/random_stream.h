// A named, seeded random stream (DESIGN.md section 4). Every consumer of randomness (a team's
// camera noise, its radio loss, the referee, a team's decisions) gets its own stream derived
// from (match seed, stream name), so a draw added in one stream never shifts another.
// The generator is xoshiro256** (Blackman and Vigna, 2018) seeded through SplitMix64; the
// distributions are written here because std::uniform_real_distribution and
// std::normal_distribution may differ between standard libraries.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace sim::wire {

class RandomStream {
 public:
  RandomStream(std::uint64_t match_seed, std::string_view name) {
    std::uint64_t sm = match_seed ^ fnv1a(name);
    for (auto& word : state_) word = splitmix64(sm);
  }

  // A child stream, e.g. "yellow" -> "yellow/radio"; independent of this stream's draws.
  static RandomStream derive(std::uint64_t match_seed, std::string_view parent,
                             std::string_view child) {
    RandomStream r(match_seed, parent);
    r.mix(fnv1a(child));
    return r;
  }

  // A child of this stream as it is now, e.g. a team's "decisions" -> one robot's planner.
  // Draws from either never shift the other; the child depends only on this stream's state at
  // the call (so derive children before drawing, as a team does at construction).
  RandomStream child(std::string_view name) const {
    RandomStream r = *this;
    r.mix(fnv1a(name));
    return r;
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool bernoulli(double p) { return uniform() < p; }
  // Uniform integer in [0, n), n > 0, without modulo bias (rejection of the top remainder).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x = next_u64();
    while (x >= limit) x = next_u64();
    return x % n;
  }
  // Standard normal by the Box-Muller transform; one value per call keeps the stream simple.
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

  static constexpr std::uint64_t fnv1a(std::string_view s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (char c : s) {
      h ^= static_cast<unsigned char>(c);
      h *= 0x100000001b3ULL;
    }
    return h;
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static constexpr std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  void mix(std::uint64_t salt) {
    std::uint64_t sm = state_[0] ^ salt;
    for (auto& word : state_) word ^= splitmix64(sm);
  }

  std::uint64_t state_[4];
};

}  // namespace sim::wire
