// SPDX-License-Identifier: MIT
// Element-wise loops split over the pool in fixed chunks. Only for work whose result does not depend on who
// computes which element (predictors, correctors); sums are never reduced here.
#pragma once

#include <algorithm>
#include <cstddef>

#include "thread_pool.hpp"

namespace gran::detail {

inline constexpr std::size_t kParallelChunk = 4096;

/// Calls fn(begin, end) over [0, n) in chunks of kParallelChunk, on the pool when there is one.
template <class Fn>
void forChunks(ThreadPool* pool, std::size_t n, Fn&& fn) {
  const std::size_t chunks = (n + kParallelChunk - 1) / kParallelChunk;
  if (!pool || chunks < 2) {
    fn(std::size_t{0}, n);
    return;
  }
  pool->run(static_cast<int>(chunks), [&](int c) {
    const std::size_t b = static_cast<std::size_t>(c) * kParallelChunk;
    fn(b, std::min(n, b + kParallelChunk));
  });
}

}  // namespace gran::detail
