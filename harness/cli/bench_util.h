// Shared pieces of the benchmarks: the bare Bullet loop they compare against and a heap probe.
#pragma once

#include "harness/sim/simulation.h"

namespace solobench::cli {

// Physics steps per second of the same Bullet objects as the harness builds, stepped with an
// inline PD and nothing else: the ceiling the harness is measured against.
double BareStepsPerSecond(const sim::RobotModel& model, const sim::SimulationSpec& spec,
                          double seconds, uint64_t seed = 7);

// Heap bytes in use (glibc mallinfo2): unlike RSS it falls when memory is freed, so deltas
// measure what a piece of work holds.
double HeapBytes();

// `bench --episodes`: full-harness episode throughput against the bare loop.
void RunEpisodeBench(const std::filesystem::path& robots_dir,
                     const std::vector<std::string>& terrains, int episodes, bool markdown);

}  // namespace solobench::cli
