// TerrainSpec's kind names and validation.
#include <sstream>
#include <stdexcept>

#include "harness/sim/terrain.h"
#include "harness/sim/terrain_cells.h"

namespace solobench::sim {
namespace {

using internal::PyInt;
using internal::RangeCount;
using internal::StairCells;
using internal::StairCellsUsed;
using internal::StairLayout;
using internal::TileSamples;

[[noreturn]] void Invalid(const std::string& field, double value, const std::string& why) {
  std::ostringstream os;
  os << "TerrainSpec." << field << " = " << value << ": " << why;
  throw std::invalid_argument(os.str());
}

}  // namespace

const std::vector<std::string>& TerrainKindNames() {
  static const std::vector<std::string> names = {"flat", "uneven", "steps", "ramp", "stairs"};
  return names;
}

const std::string& TerrainKindName(TerrainKind kind) {
  return TerrainKindNames().at(static_cast<size_t>(kind));
}

TerrainKind ParseTerrainKind(const std::string& name) {
  const auto& names = TerrainKindNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<TerrainKind>(i);
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + ("\"" + n + "\"");
  throw std::invalid_argument("unknown terrain kind \"" + name + "\"; allowed: " + allowed);
}

void ValidateTerrainSpec(const TerrainSpec& s) {
  if (!(s.horizontal_scale_m > 0))
    Invalid("horizontal_scale_m", s.horizontal_scale_m, "must be > 0");
  if (!(s.vertical_scale_m > 0)) Invalid("vertical_scale_m", s.vertical_scale_m, "must be > 0");
  if (!(s.border_m >= 0)) Invalid("border_m", s.border_m, "must be >= 0");
  if (!(s.wall_slope_threshold > 0))
    Invalid("wall_slope_threshold", s.wall_slope_threshold, "must be > 0");
  const int n = TileSamples(s);
  if (s.kind != TerrainKind::kFlat && n < 4)
    Invalid("size_m", s.size_m, "needs at least 4 samples of horizontal_scale_m");
  const double hs = s.horizontal_scale_m, vs = s.vertical_scale_m;
  switch (s.kind) {
    case TerrainKind::kFlat:
      break;
    case TerrainKind::kUneven: {
      const UnevenSpec& u = s.uneven;
      if (!(u.min_height_m <= u.max_height_m))
        Invalid("uneven.min_height_m", u.min_height_m, "must be <= uneven.max_height_m");
      if (PyInt(u.step_m / vs) < 1)
        Invalid("uneven.step_m", u.step_m, "must be at least one vertical_scale_m");
      const int nc = PyInt(n * hs / u.downsampled_scale_m);
      if (!(u.downsampled_scale_m >= hs) || nc < 2)
        Invalid("uneven.downsampled_scale_m", u.downsampled_scale_m,
                "must be >= horizontal_scale_m and leave >= 2 coarse samples per side");
      break;
    }
    case TerrainKind::kSteps: {
      const StepsSpec& st = s.steps;
      if (!(st.max_height_m >= 0)) Invalid("steps.max_height_m", st.max_height_m, "must be >= 0");
      if (st.num_rects < 0) Invalid("steps.num_rects", st.num_rects, "must be >= 0");
      const int min_c = PyInt(st.min_size_m / hs), max_c = PyInt(st.max_size_m / hs);
      const int count = RangeCount(min_c, max_c, 4);
      if (min_c < 1 || count < 1)
        Invalid("steps.min_size_m", st.min_size_m,
                "needs 1 <= int(min_size/hs) < int(max_size/hs) (range(min, max, 4) non-empty)");
      if (min_c + 4 * (count - 1) >= n)
        Invalid("steps.max_size_m", st.max_size_m, "rectangles must be smaller than the tile");
      const int p = PyInt(st.platform_size_m / hs);
      if (p < 0 || p > n)
        Invalid("steps.platform_size_m", st.platform_size_m, "must be within [0, size_m]");
      break;
    }
    case TerrainKind::kRamp: {
      const RampSpec& r = s.ramp;
      if (!(r.slope_deg >= 0 && r.slope_deg < 90))
        Invalid("ramp.slope_deg", r.slope_deg, "must be in [0, 90)");
      if (!(r.run_up_m >= 0)) Invalid("ramp.run_up_m", r.run_up_m, "must be >= 0");
      if (!(r.incline_length_m >= 0))
        Invalid("ramp.incline_length_m", r.incline_length_m, "must be >= 0");
      if (!(r.top_length_m >= 0)) Invalid("ramp.top_length_m", r.top_length_m, "must be >= 0");
      const double used = r.run_up_m + r.incline_length_m * (r.down ? 2 : 1) + r.top_length_m;
      if (used > (n - 1) * hs)
        Invalid("size_m", s.size_m,
                "too small for the ramp layout (" + std::to_string(used) + " m)");
      break;
    }
    case TerrainKind::kStairs: {
      const StairsSpec& st = s.stairs;
      const StairCells c = StairLayout(s);
      if (st.num_steps < 1) Invalid("stairs.num_steps", st.num_steps, "must be >= 1");
      if (c.tread < 1) Invalid("stairs.step_width_m", st.step_width_m, "must round to >= 1 cell");
      if (c.landing < 1) Invalid("stairs.landing_m", st.landing_m, "must round to >= 1 cell");
      if (c.run_up < 0) Invalid("stairs.run_up_m", st.run_up_m, "must be >= 0");
      if (!(st.step_height_m >= 0))
        Invalid("stairs.step_height_m", st.step_height_m, "must be >= 0");
      if (StairCellsUsed(s) > n)
        Invalid(
            "size_m", s.size_m,
            "too small for the stairs layout (" + std::to_string(StairCellsUsed(s)) + " cells)");
      break;
    }
  }
}

}  // namespace solobench::sim
