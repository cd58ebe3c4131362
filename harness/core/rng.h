// Rng: the only source of randomness in solobench: episodes, sweeps, training and the
// bootstrap all draw from it.
//
// std::uniform_real_distribution and friends are implementation-defined, so the same seed could
// give different draws with another standard library. Rng fixes every bit: xoshiro256** seeded
// through SplitMix64, and draws built from the raw 64-bit output with documented formulas.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace solobench::core {

// SplitMix64 step: a fixed mixing function, also used to derive per-episode seeds.
constexpr uint64_t SplitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The SplitMix64 sequence itself (Steele, Lea, Flood 2014), for draws that need no more than
// it: the bootstrap's resampling indices.
class SplitMix64Stream {
 public:
  explicit constexpr SplitMix64Stream(uint64_t seed) : state_(seed) {}
  constexpr uint64_t Next() { return SplitMix64(state_); }
  // Uniform in [0, n) by Lemire's multiply-shift map (bias below n / 2^64), n > 0.
  constexpr uint64_t Below(uint64_t n) { return MultiplyShift(Next(), n); }

  // x * n / 2^64: maps 64 random bits to [0, n).
  static constexpr uint64_t MultiplyShift(uint64_t x, uint64_t n) {
    __extension__ using u128 = unsigned __int128;
    return static_cast<uint64_t>((static_cast<u128>(x) * n) >> 64);
  }

 private:
  uint64_t state_;
};

// A seed for (scenario seed, job index, stream...) that does not depend on thread or machine.
// Each part is mixed into the full hash so far, so no two short tuples collide in practice.
constexpr uint64_t DeriveSeed(std::initializer_list<uint64_t> parts) {
  uint64_t h = 0x736f6c6f62656e63ULL;  // "solobenc"
  for (uint64_t p : parts) {
    uint64_t state = h ^ p;
    h = SplitMix64(state);
  }
  return h;
}

class Rng {
 public:
  explicit Rng(uint64_t seed) : seed_(seed) {
    uint64_t sm = seed;
    for (auto& s : s_) s = SplitMix64(sm);
  }

  // Next raw 64 random bits (xoshiro256**).
  uint64_t NextU64() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

  // Uniform in [lo, hi); lo == hi gives lo.
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  // Uniform integer in [0, n) for n > 0 (Lemire's multiply; the tiny bias for huge n is
  // irrelevant here and keeps the draw count fixed at one, which keeps streams aligned).
  uint64_t Below(uint64_t n) { return SplitMix64Stream::MultiplyShift(NextU64(), n); }

  // Uniform integer in [lo, hi], inclusive.
  int64_t UniformInt(int64_t lo, int64_t hi) {
    return lo + static_cast<int64_t>(Below(static_cast<uint64_t>(hi - lo) + 1));
  }

  // An independent child stream (terrain, spawn, pushes, ...), derived from this generator's
  // seed and the stream id only, so adding draws to one part of an episode never shifts the
  // draws of another.
  Rng Stream(uint64_t stream) const { return Rng(DeriveSeed({seed_, stream})); }

  uint64_t seed() const { return seed_; }

 private:
  static constexpr uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t seed_;
  uint64_t s_[4];
};

}  // namespace solobench::core
