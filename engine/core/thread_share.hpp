// The contiguous share of n items that OpenMP thread k of `threads` takes in a stage that
// calls one vectorised range function per thread (as schedule(static) would divide them).
#pragma once
#include <cstdint>
#include <utility>

namespace packsim {

inline std::pair<std::int64_t, std::int64_t> thread_share(std::int64_t n, int k, int threads) {
  return {n * k / threads, n * (k + 1) / threads};
}

}  // namespace packsim
