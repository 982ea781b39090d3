#pragma once
// 64-bit FNV-1a: study keys and checkpoint checksums (portable, no dependency).

#include <cstddef>
#include <cstdint>

namespace cdpr::engine {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

/// FNV-1a of `size` bytes, continuing from `seed` (the offset basis by default).
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t seed = kFnvOffset);

}  // namespace cdpr::engine
