// Element loops on all cores. The per-element work (element matrices, integration-point
// stresses) of a batch of elements runs in parallel (OpenMP); the scatter of the results into the
// shared global arrays stays serial and in element order, so a result is bitwise the one of a
// serial loop whatever the number of threads.
#pragma once

#include <algorithm>
#include <exception>
#include <vector>

namespace flexstress::fem {

/// For e = 0 .. n-1: scatter(e, compute(e)), with compute running in parallel within batches.
/// An exception thrown by compute is rethrown after its batch (the one of the lowest element).
template <class T, class Compute, class Scatter>
void ForEachElementBatch(int n, const Compute& compute, const Scatter& scatter) {
  constexpr int kBatch = 256;  // results held at once: 256 element matrices or stress blocks
  std::vector<T> result(static_cast<size_t>(std::min(n, kBatch)));
  std::vector<std::exception_ptr> error(result.size());
  for (int e0 = 0; e0 < n; e0 += kBatch) {
    const int count = std::min(kBatch, n - e0);
#pragma omp parallel for schedule(dynamic, 8)
    for (int k = 0; k < count; ++k) {
      try {
        result[static_cast<size_t>(k)] = compute(e0 + k);
      } catch (...) {
        error[static_cast<size_t>(k)] = std::current_exception();
      }
    }
    for (int k = 0; k < count; ++k) {
      if (error[static_cast<size_t>(k)]) std::rethrow_exception(error[static_cast<size_t>(k)]);
    }
    for (int k = 0; k < count; ++k) scatter(e0 + k, result[static_cast<size_t>(k)]);
  }
}

}  // namespace flexstress::fem
