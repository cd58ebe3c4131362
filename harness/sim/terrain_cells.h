// Internal to solobench_sim (not for other targets): the metre-to-cell arithmetic that terrain
// generation (terrain.cc) and spec validation (terrain_spec.cc) must share, so that a spec is
// checked against exactly the layout that is then generated.
#pragma once

#include <cmath>

#include "harness/sim/terrain.h"

namespace solobench::sim::internal {

// Python's int() of a float: truncation toward zero. legged_gym converts every metre parameter
// to cells or units this way (3.0/0.1 = 30.000000000000004 → 30, 0.0275/0.005 = 5.5 → 5), so
// the ports truncate exactly the same way. Our own kinds (ramp, stairs) round instead.
inline int PyInt(double x) { return static_cast<int>(x); }

// len(range(start, stop, step)) for step > 0.
inline int RangeCount(int start, int stop, int step) {
  return stop > start ? (stop - start + step - 1) / step : 0;
}

// Samples along one side of the tile.
inline int TileSamples(const TerrainSpec& s) { return PyInt(s.size_m / s.horizontal_scale_m); }

// Stairs layout in whole cells: run-up, tread and landing lengths, rounded.
struct StairCells {
  int run_up, tread, landing;
};
inline StairCells StairLayout(const TerrainSpec& spec) {
  const StairsSpec& s = spec.stairs;
  const double hs = spec.horizontal_scale_m;
  return {static_cast<int>(std::lround(s.run_up_m / hs)),
          static_cast<int>(std::lround(s.step_width_m / hs)),
          static_cast<int>(std::lround(s.landing_m / hs))};
}

// Tile columns the stairs layout takes.
inline int StairCellsUsed(const TerrainSpec& spec) {
  const StairCells c = StairLayout(spec);
  const int flight = (spec.stairs.num_steps - 1) * c.tread;
  return c.run_up + flight + c.landing + (spec.stairs.symmetric ? flight : 0);
}

}  // namespace solobench::sim::internal
