// Content hashes: the names of results (job hashes, scenario and model hashes, digests).
//
// Not cryptographic: a hash names what decided a result, it does not authenticate it. The
// algorithm is fixed, since stored results are looked up by these names: changing it orphans
// every results store (--resume would redo every episode).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace solobench::core {

// FNV-1a over `bytes`, from `basis` (14695981039346656037 is the standard offset basis).
uint64_t Fnv1a(std::string_view bytes, uint64_t basis = 14695981039346656037ULL);

// 128-bit content hash as 32 lowercase hex digits: standard FNV-1a, then a second FNV-1a with
// another basis, mixed with the length and finished by SplitMix64.
std::string HashHex(std::string_view bytes);

}  // namespace solobench::core
