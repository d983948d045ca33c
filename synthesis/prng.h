// A portable, counter-based random source. std::uniform_*_distribution is not used because its
// output differs between standard libraries; splitmix64 (Steele, Lea, Flood 2014) is a fixed
// function of its input, so a seed gives the same numbers everywhere. Being counter-based
// (value = f(seed, stream, index)), any sample can be computed on its own, in any order.
#pragma once

#include <cmath>
#include <cstdint>

namespace fba::synthesis {

constexpr uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A well-mixed 64-bit value for (seed, stream, index).
constexpr uint64_t RandomBits(uint64_t seed, uint64_t stream, uint64_t index) {
  return SplitMix64(SplitMix64(SplitMix64(seed) ^ stream) ^ index);
}

// Uniform in [0, 1) with 53 random bits (exact in IEEE double, so identical on every platform).
constexpr double RandomUnit(uint64_t seed, uint64_t stream, uint64_t index) {
  return static_cast<double>(RandomBits(seed, stream, index) >> 11) * (1.0 / 9007199254740992.0);
}

// A standard normal deviate for (seed, stream, index), by Box-Muller from the uniforms at 2 index
// and 2 index + 1: the same on every platform up to the last bits of log / cos.
inline double RandomGaussian(uint64_t seed, uint64_t stream, uint64_t index) {
  const double u1 = RandomUnit(seed, stream, 2 * index);
  const double u2 = RandomUnit(seed, stream, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace fba::synthesis
