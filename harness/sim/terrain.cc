#include "harness/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>

#include "harness/sim/terrain_cells.h"

namespace solobench::sim {
namespace {

using internal::PyInt;
using internal::RangeCount;
using internal::StairCells;
using internal::StairLayout;
using internal::TileSamples;

// Python's // on integers (floors, so -5 // 2 == -3).
int64_t FloorDiv(int64_t a, int64_t b) {
  int64_t q = a / b;
  if (a % b != 0 && ((a < 0) != (b < 0))) --q;
  return q;
}

// n / d rounded to nearest with ties to even, like np.rint, for d > 0; exact in integers so
// that ties (frequent: interpolation halfway between two levels) never depend on float error.
int64_t RoundHalfEvenDiv(int64_t n, int64_t d) {
  int64_t q = FloorDiv(n, d);
  const int64_t r = n - q * d;
  if (2 * r > d || (2 * r == d && (q & 1))) ++q;
  return q;
}

// The square tile being generated, before the border is added: (n x n), index j*n + i with i
// along x (legged_gym's first array axis) and j along y.
struct Tile {
  int n = 0;
  std::vector<double> h;
  double& at(int i, int j) { return h[static_cast<size_t>(j) * n + i]; }
  double at(int i, int j) const { return h[static_cast<size_t>(j) * n + i]; }
};

void GenerateUneven(const TerrainSpec& spec, core::Rng& rng, Tile& tile, TerrainInfo& info) {
  const UnevenSpec& u = spec.uneven;
  const double vs = spec.vertical_scale_m;
  const int min_u = PyInt(u.min_height_m / vs);
  const int max_u = PyInt(u.max_height_m / vs);
  const int step_u = PyInt(u.step_m / vs);
  std::vector<int64_t> levels;  // np.arange(min_u, max_u + step_u, step_u)
  for (int v = min_u; v < max_u + step_u; v += step_u) levels.push_back(v);
  for (int64_t v : levels) info.level_choices_m.push_back(v * vs);

  // coarse grid, drawn x-major like np.random.choice(levels, (ncx, ncy))
  const int n = tile.n;
  const int nc = PyInt(n * spec.horizontal_scale_m / u.downsampled_scale_m);
  std::vector<int64_t> coarse(static_cast<size_t>(nc) * nc);
  for (int a = 0; a < nc; ++a)
    for (int b = 0; b < nc; ++b)
      coarse[static_cast<size_t>(a) * nc + b] = levels[rng.Below(levels.size())];

  // Both grids span [0, n·hs] (two np.linspace), so fine sample i sits at coarse coordinate
  // i·(nc−1)/(n−1), not at i·hs/downsampled_scale. Bilinear interpolation (interp2d, linear)
  // in integers scaled by D² with D = n − 1, then rint.
  const int64_t D = n - 1;
  auto split = [&](int i, int64_t& a, int64_t& r) {
    const int64_t num = static_cast<int64_t>(i) * (nc - 1);
    a = num / D;
    r = num % D;
    if (a >= nc - 1) a = nc - 2, r = D;  // last fine sample: right end of the last interval
  };
  for (int i = 0; i < n; ++i) {
    int64_t a, rx;
    split(i, a, rx);
    for (int j = 0; j < n; ++j) {
      int64_t b, ry;
      split(j, b, ry);
      auto z = [&](int64_t da, int64_t db) { return coarse[(a + da) * nc + (b + db)]; };
      const int64_t num = (D - rx) * (D - ry) * z(0, 0) + rx * (D - ry) * z(1, 0) +
                          (D - rx) * ry * z(0, 1) + rx * ry * z(1, 1);
      tile.at(i, j) = static_cast<double>(RoundHalfEvenDiv(num, D * D)) * vs;
    }
  }
}

void GenerateSteps(const TerrainSpec& spec, core::Rng& rng, Tile& tile, TerrainInfo& info) {
  const StepsSpec& s = spec.steps;
  const double vs = spec.vertical_scale_m, hs = spec.horizontal_scale_m;
  const int h_u = PyInt(s.max_height_m / vs);
  const int min_c = PyInt(s.min_size_m / hs);
  const int max_c = PyInt(s.max_size_m / hs);
  const int platform_c = PyInt(s.platform_size_m / hs);
  const double heights[4] = {
      s.quantize ? -h_u * vs : -s.max_height_m,
      s.quantize ? static_cast<double>(FloorDiv(-h_u, 2)) * vs : -s.max_height_m / 2,
      s.quantize ? static_cast<double>(FloorDiv(h_u, 2)) * vs : s.max_height_m / 2,
      s.quantize ? h_u * vs : s.max_height_m};
  info.level_choices_m.assign(heights, heights + 4);

  const int n = tile.n;
  const int num_sizes = RangeCount(min_c, max_c, 4);       // range(min_size, max_size, 4)
  std::vector<int> owner(static_cast<size_t>(n) * n, -1);  // last writer per sample
  for (int r = 0; r < s.num_rects; ++r) {
    // draw order as in discrete_obstacles_terrain
    const int w = min_c + 4 * static_cast<int>(rng.Below(num_sizes));
    const int l = min_c + 4 * static_cast<int>(rng.Below(num_sizes));
    const int i0 = 4 * static_cast<int>(rng.Below(RangeCount(0, n - w, 4)));
    const int j0 = 4 * static_cast<int>(rng.Below(RangeCount(0, n - l, 4)));
    const double height = heights[rng.Below(4)];
    for (int j = j0; j < j0 + l; ++j)
      for (int i = i0; i < i0 + w; ++i) {
        tile.at(i, j) = height;
        owner[static_cast<size_t>(j) * n + i] = r;
      }
    TerrainRect rect;
    rect.ix0 = i0;  // tile-local for now, shifted to field indices by the caller
    rect.iy0 = j0;
    rect.nx = w;
    rect.ny = l;
    rect.height_m = height;
    info.rects.push_back(rect);
  }
  const int p0 = (n - platform_c) / 2, p1 = (n + platform_c) / 2;
  for (int j = p0; j < p1; ++j)
    for (int i = p0; i < p1; ++i) {
      tile.at(i, j) = 0;
      owner[static_cast<size_t>(j) * n + i] = -1;
    }
  info.platform_ix0 = p0;
  info.platform_iy0 = p0;
  info.platform_samples = p1 - p0;
  for (int o : owner)
    if (o >= 0) ++info.rects[o].visible_samples;
}

void GenerateRamp(const TerrainSpec& spec, Tile& tile, TerrainInfo& info) {
  const RampSpec& r = spec.ramp;
  const double grade = std::tan(r.slope_deg * M_PI / 180.0);
  const double foot = r.run_up_m, top = foot + r.incline_length_m;
  const double top_end = top + r.top_length_m;
  // distances along x from the tile's first sample; the ground is uniform in y
  for (int i = 0; i < tile.n; ++i) {
    const double d = i * spec.horizontal_scale_m;
    double h = grade * std::clamp(d - foot, 0.0, r.incline_length_m);
    if (r.down) h -= grade * std::clamp(d - top_end, 0.0, r.incline_length_m);
    for (int j = 0; j < tile.n; ++j) tile.at(i, j) = h;
  }
  info.ramp_foot_x_m = foot;  // tile-local for now
  info.ramp_top_x_m = top;
  info.ramp_top_end_x_m = top_end;
  info.ramp_end_x_m = r.down ? top_end + r.incline_length_m : top_end;
  info.ramp_rise_m = grade * r.incline_length_m;
}

void GenerateStairs(const TerrainSpec& spec, Tile& tile, TerrainInfo& info) {
  const StairsSpec& s = spec.stairs;
  const StairCells c = StairLayout(spec);
  const int N = s.num_steps;
  const double sign = s.down ? -1.0 : 1.0;
  // level per tile column: 0 on the run-up, 1..N−1 on the treads, N on the landing, then (when
  // symmetric) N−1..1 and 0 again
  std::vector<int> level(tile.n, s.symmetric ? 0 : N);
  int i = c.run_up;
  for (int k = 1; k < N; ++k)
    for (int t = 0; t < c.tread; ++t) level[i++] = k;
  for (int t = 0; t < c.landing; ++t) level[i++] = N;
  if (s.symmetric)
    for (int k = N - 1; k >= 1; --k)
      for (int t = 0; t < c.tread; ++t) level[i++] = k;
  for (int x = 0; x < c.run_up; ++x) level[x] = 0;
  for (int x = 0; x < tile.n; ++x)
    for (int j = 0; j < tile.n; ++j) tile.at(x, j) = sign * level[x] * s.step_height_m;
  for (int k = 0; k <= N; ++k) info.level_choices_m.push_back(sign * k * s.step_height_m);
  info.stair_tread_m = c.tread * spec.horizontal_scale_m;
  info.stair_landing_m = c.landing * spec.horizontal_scale_m;
  info.stair_first_riser_x_m = c.run_up * spec.horizontal_scale_m;  // tile-local for now
}

}  // namespace

double HeightField::HeightAt(double x_m, double y_m) const {
  if (empty()) return 0;
  const double u = std::clamp((x_m - origin_x_m) / cell_m, 0.0, nx - 1.0);
  const double v = std::clamp((y_m - origin_y_m) / cell_m, 0.0, ny - 1.0);
  const int ix = std::min(static_cast<int>(u), std::max(nx - 2, 0));
  const int iy = std::min(static_cast<int>(v), std::max(ny - 2, 0));
  const double fx = nx > 1 ? u - ix : 0, fy = ny > 1 ? v - iy : 0;
  const int ix1 = std::min(ix + 1, nx - 1), iy1 = std::min(iy + 1, ny - 1);
  const double h00 = at(ix, iy), h10 = at(ix1, iy), h01 = at(ix, iy1), h11 = at(ix1, iy1);
  // the triangle below the diagonal (fx >= fy) has corners 00, 10, 11; the other 00, 11, 01
  if (fx >= fy) return h00 + fx * (h10 - h00) + fy * (h11 - h10);
  return h00 + fy * (h01 - h00) + fx * (h11 - h01);
}

namespace {

// The tile of spec's kind (not flat), all heights tile-local.
Tile GenerateTile(const TerrainSpec& spec, core::Rng& rng, TerrainInfo& info) {
  Tile tile;
  tile.n = TileSamples(spec);
  tile.h.assign(static_cast<size_t>(tile.n) * tile.n, 0.0);
  switch (spec.kind) {
    case TerrainKind::kUneven:
      GenerateUneven(spec, rng, tile, info);
      break;
    case TerrainKind::kSteps:
      GenerateSteps(spec, rng, tile, info);
      break;
    case TerrainKind::kRamp:
      GenerateRamp(spec, tile, info);
      break;
    case TerrainKind::kStairs:
      GenerateStairs(spec, tile, info);
      break;
    case TerrainKind::kFlat:
      break;
  }
  return tile;
}

// Places the tile in the bordered field, its centre sample at the world origin.
void PlaceTile(const Tile& tile, int border, HeightField& field) {
  const int n = tile.n;
  field.nx = field.ny = n + 2 * border;
  const int centre = border + n / 2;
  field.origin_x_m = field.origin_y_m = -centre * field.cell_m;
  field.heights_m.assign(static_cast<size_t>(field.nx) * field.ny, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      field.heights_m[static_cast<size_t>(j + border) * field.nx + (i + border)] = tile.at(i, j);
  const auto [lo, hi] = std::minmax_element(field.heights_m.begin(), field.heights_m.end());
  field.min_height_m = *lo;
  field.max_height_m = *hi;
}

// Moves info's tile-local records to field indices and world coordinates.
void PlaceRecords(const TerrainSpec& spec, const Tile& tile, int border, const HeightField& field,
                  TerrainInfo& info) {
  info.tile_ix0 = info.tile_iy0 = border;
  info.tile_samples = tile.n;
  const double x0 = field.X(border);  // world x (and y) of the tile's first sample
  for (TerrainRect& r : info.rects) {
    r.ix0 += border;
    r.iy0 += border;
    r.x_min_m = field.X(r.ix0);
    r.x_max_m = field.X(r.ix0 + r.nx - 1);
    r.y_min_m = field.Y(r.iy0);
    r.y_max_m = field.Y(r.iy0 + r.ny - 1);
  }
  if (spec.kind == TerrainKind::kSteps) {
    info.platform_ix0 += border;
    info.platform_iy0 += border;
  }
  if (spec.kind == TerrainKind::kRamp)
    for (double* x :
         {&info.ramp_foot_x_m, &info.ramp_top_x_m, &info.ramp_top_end_x_m, &info.ramp_end_x_m})
      *x += x0;
  if (spec.kind == TerrainKind::kStairs) info.stair_first_riser_x_m += x0;
  std::set<double> used(tile.h.begin(), tile.h.end());
  info.levels_used_m.assign(used.begin(), used.end());
}

// The spawn point: legged_gym's env origin is the tile centre with z the highest sample in the
// central 2 m square, tile samples [int((size/2 − 1)/hs), int((size/2 + 1)/hs)); ramp and
// stairs start in the middle of the run-up, with the same ±1 m window around it. x0: world x
// of the tile's first sample.
void SetSpawn(const TerrainSpec& spec, const Tile& tile, double x0, TerrainInfo& info) {
  const int n = tile.n;
  const double hs = spec.horizontal_scale_m;
  int si = n / 2;
  if (spec.kind == TerrainKind::kRamp || spec.kind == TerrainKind::kStairs) {
    const double run_up =
        spec.kind == TerrainKind::kRamp ? spec.ramp.run_up_m : StairLayout(spec).run_up * hs;
    info.spawn_x_m = x0 + run_up / 2;
    si = static_cast<int>(std::lround(run_up / 2 / hs));
  }
  const int w = PyInt(1.0 / hs);
  int i1 = si - w, i2 = si + w, j1 = n / 2 - w, j2 = n / 2 + w;
  if (spec.kind == TerrainKind::kUneven || spec.kind == TerrainKind::kSteps) {
    i1 = j1 = PyInt((spec.size_m / 2 - 1) / hs);
    i2 = j2 = PyInt((spec.size_m / 2 + 1) / hs);
  }
  i1 = std::max(i1, 0), j1 = std::max(j1, 0), i2 = std::min(i2, n), j2 = std::min(j2, n);
  info.spawn_z_m = i1 < i2 && j1 < j2 ? tile.at(i1, j1) : 0.0;  // np.max: may be < 0
  for (int j = j1; j < j2; ++j)
    for (int i = i1; i < i2; ++i) info.spawn_z_m = std::max(info.spawn_z_m, tile.at(i, j));
}

}  // namespace

HeightField GenerateTerrain(const TerrainSpec& spec, core::Rng& rng, TerrainInfo* info_out) {
  ValidateTerrainSpec(spec);
  TerrainInfo info;
  info.kind = spec.kind;
  HeightField field;
  field.cell_m = spec.horizontal_scale_m;
  if (spec.kind == TerrainKind::kFlat) {
    if (info_out) *info_out = info;
    return field;
  }
  Tile tile = GenerateTile(spec, rng, info);
  const int border = PyInt(spec.border_m / spec.horizontal_scale_m);
  PlaceTile(tile, border, field);
  PlaceRecords(spec, tile, border, field, info);
  SetSpawn(spec, tile, field.X(border), info);
  if (info_out) *info_out = std::move(info);
  return field;
}

}  // namespace solobench::sim
