// The project's one parallel loop: jobs 0..n−1 over `threads` OpenMP threads, each writing
// only its own results, so the outcome does not depend on the thread count. No exception
// leaves the parallel region (that would be std::terminate): each job's exception is kept,
// and after the loop the one of the lowest-indexed failing job is rethrown as it was
// thrown (type and message), whatever the thread count.
#pragma once

#include <exception>
#include <vector>

namespace auvtune {

template <typename Job>
void parallel_for(int n, int threads, const Job& job) {
  if (n <= 0) return;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : 1)
  for (int i = 0; i < n; ++i) {
    try {
      job(i);
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace auvtune
