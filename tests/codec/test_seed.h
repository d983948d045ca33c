// The seed of a randomised codec test: FBA_TEST_SEED reproduces a failing run; otherwise a
// fresh seed is drawn (the test prints it).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <random>

namespace fba::codec::testing {

inline uint32_t TestSeed() {
  if (const char* env = std::getenv("FBA_TEST_SEED")) return static_cast<uint32_t>(std::strtoul(env, nullptr, 10));
  return std::random_device{}();
}

}  // namespace fba::codec::testing
