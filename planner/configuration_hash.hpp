#pragma once
// Exact keys for the caches of configurations and local paths: a hash of the coordinates' bits, and the equality
// it stands for (equal bits, equal configuration).
#include <cstdint>
#include <cstring>

#include "core/math.hpp"

namespace porter::planner {

/// The bits of the coordinates, a word at a time, folded into `h` (chain two calls for a pair).
inline std::uint64_t hashBits(const VecX& q, std::uint64_t h = 1469598103934665603ull) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    std::uint64_t w;
    std::memcpy(&w, q.data() + i, sizeof w);
    h = (h ^ w) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 32;
  }
  return h;
}

inline bool sameBits(const VecX& a, const VecX& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

}  // namespace porter::planner
