// The trainer's thread pool: rollouts are independent jobs whose results are stored by index,
// so what a run computes never depends on how many threads ran it.
#pragma once

#include <functional>

namespace solobench::train {

// Runs fn(0..n-1) on up to `threads` threads (<= 0: all cores), each index exactly once, and
// waits for all. When jobs throw, rethrows the exception of the lowest index after all finished.
void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

}  // namespace solobench::train
