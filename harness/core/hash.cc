#include "harness/core/hash.h"

#include <cstdio>

#include "harness/core/rng.h"

namespace solobench::core {

uint64_t Fnv1a(std::string_view bytes, uint64_t basis) {
  uint64_t h = basis;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string HashHex(std::string_view bytes) {
  const uint64_t a = Fnv1a(bytes);
  uint64_t mix = Fnv1a(bytes, 0x84222325cbf29ce4ULL) ^ bytes.size();
  const uint64_t b = SplitMix64(mix);
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return hex;
}

}  // namespace solobench::core
