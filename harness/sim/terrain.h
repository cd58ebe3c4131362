// Terrain generation: a TerrainSpec and an Rng in, a HeightField and a TerrainInfo out.
//
// Pure geometry, no Bullet (terrain_collision.h turns a field into collision objects). The
// uneven and steps kinds port Isaac Gym's terrain_utils (random_uniform_terrain,
// discrete_obstacles_terrain) as legged_gym calls them, including its integer truncations, so
// the same parameters give the same kind of ground the paper's policies were trained and tested
// on; ramp and stairs are solobench's own layouts for the paper's real-world ramp task.
//
// Layout: one square tile of size_m, centred on the world origin, surrounded by a flat border
// at z = 0. Sample (ix, iy) lies at world (origin_x_m + ix·cell_m, origin_y_m + iy·cell_m);
// the tile's centre sample (tile_ix0 + tile_samples/2) lies exactly at x = 0 (same for y).
#pragma once

#include <string>
#include <vector>

#include "harness/core/rng.h"

namespace solobench::sim {

enum class TerrainKind { kFlat, kUneven, kSteps, kRamp, kStairs };

// The allowed strings, in enum order: "flat", "uneven", "steps", "ramp", "stairs".
const std::vector<std::string>& TerrainKindNames();
// Throws std::invalid_argument naming the bad value and listing the allowed ones.
TerrainKind ParseTerrainKind(const std::string& name);
const std::string& TerrainKindName(TerrainKind kind);

// random_uniform_terrain: levels drawn on a coarse grid, interpolated onto the fine grid.
struct UnevenSpec {
  double min_height_m = -0.035;      // lowest level (the paper's "irregular ground ±3.5 cm")
  double max_height_m = 0.035;       // highest level
  double step_m = 0.005;             // spacing of the drawn levels
  double downsampled_scale_m = 0.2;  // nominal spacing of the coarse grid
};

// discrete_obstacles_terrain: num_rects rectangles at ±h, ±h/2 around a flat central platform.
struct StepsSpec {
  double max_height_m = 0.025;   // h; the paper's 2.5 / 2.75 / 2.9 cm
  double min_size_m = 1.0;       // rectangle side, lower bound (inclusive, in cells)
  double max_size_m = 2.0;       // rectangle side, upper bound (exclusive, in cells)
  int num_rects = 20;            // rectangles drawn (later ones overwrite earlier ones)
  double platform_size_m = 3.0;  // side of the flat square at the centre, z = 0
  // true: legged_gym's integer units, h = int(max_height/vertical_scale), heights
  // (−h, −h//2, h//2, h)·vertical_scale with floor division (0.025, 0.0275 and 0.029 all give
  // −2.5/−1.5/+1.0/+2.5 cm); false: exact (−h, −h/2, h/2, h) in metres.
  bool quantize = true;
};

// A ramp along +x across the whole tile width: flat run-up, incline, flat top, then either a
// decline with the same slope and flat 0 to the end of the tile, or (down = false) the top
// continues to the tile's +x edge, where it drops to the border over one cell. The tile's ±y
// edges drop to the border the same way.
struct RampSpec {
  double slope_deg = 25.0;  // incline angle (the paper's real-world ramp)
  double run_up_m = 2.0;    // flat length from the tile's −x edge to the foot of the incline
  double incline_length_m = 1.0;  // horizontal length of the incline (rise = length·tan(slope))
  double top_length_m = 1.0;      // flat top
  bool down = true;               // descend back to 0 after the top
};

// Stairs along +x across the whole tile width (not symmetric: the landing level continues to
// the tile's +x edge, where it drops to the border).
struct StairsSpec {
  double run_up_m = 2.0;        // flat length from the tile's −x edge to the first riser
  double step_width_m = 0.3;    // tread (rounded to whole cells)
  double step_height_m = 0.05;  // riser; levels are exact multiples of it (not quantized)
  int num_steps = 4;            // risers up to the landing
  double landing_m = 1.0;       // length of the top level (rounded to whole cells)
  bool down = false;            // mirror: steps go down into a pit instead of up
  bool symmetric = true;        // after the landing, the same stairs back to 0
};

// What ground to generate. Friction and restitution belong to the world, not the terrain.
struct TerrainSpec {
  TerrainKind kind = TerrainKind::kFlat;
  double size_m = 8.0;              // side of the square tile (legged_gym terrain_length)
  double horizontal_scale_m = 0.1;  // sample spacing
  double vertical_scale_m = 0.005;  // legged_gym's int16 height unit
  // Flat margin around the tile. A robot spawned at the tile centre walking 15 s at ≤ 1 m/s
  // travels ≤ 15 m: 4 m of half tile plus 12 m keeps it on the field (legged_gym uses 25 m).
  double border_m = 12.0;
  // Trimesh kinds (steps, stairs): a jump between neighbouring samples steeper than this
  // rise/run is made a vertical wall (convert_heightfield_to_trimesh's slope_threshold).
  // legged_gym uses 0.75, which leaves every step under 7.5 cm a one-cell ramp (14° for a
  // 2.5 cm step); 0.05 makes every step of these kinds a wall.
  double wall_slope_threshold = 0.05;
  UnevenSpec uneven;
  StepsSpec steps;
  RampSpec ramp;
  StairsSpec stairs;
};

// Throws std::invalid_argument naming the field, its value and the constraint it breaks.
void ValidateTerrainSpec(const TerrainSpec& spec);

// Heights on a regular grid. Empty (nx = ny = 0) for flat ground: the plane z = 0.
struct HeightField {
  int nx = 0;                     // samples along x
  int ny = 0;                     // samples along y
  double cell_m = 0.1;            // sample spacing, both axes
  double origin_x_m = 0;          // world x of sample (0, 0)
  double origin_y_m = 0;          // world y of sample (0, 0)
  std::vector<double> heights_m;  // (ny x nx) row-major: sample (ix, iy) at iy*nx + ix
  double min_height_m = 0;        // over all samples (the border makes it ≤ 0)
  double max_height_m = 0;        // over all samples (≥ 0)

  bool empty() const { return nx == 0 || ny == 0; }
  double at(int ix, int iy) const { return heights_m[static_cast<size_t>(iy) * nx + ix]; }
  double X(int ix) const { return origin_x_m + ix * cell_m; }
  double Y(int iy) const { return origin_y_m + iy * cell_m; }
  // Ground height at world (x, y), clamped to the field's edges; 0 when empty. Equal to the
  // samples at sample points and linear along cell edges (so bilinear there); inside a cell it
  // is linear on the two triangles split by the diagonal (ix, iy)–(ix+1, iy+1), the same
  // surface the heightfield collision shape has (a bilinear patch is not planar, and would
  // differ from the collision ground by up to a centimetre on uneven ground). For steps and
  // stairs the collision walls are vertical: within one cell of a wall this interpolates
  // across what is really a step (terrain_collision.h says where the wall stands).
  double HeightAt(double x_m, double y_m) const;
};

// One rectangle of the steps kind, in draw order.
struct TerrainRect {
  int ix0 = 0, iy0 = 0;             // first covered field sample
  int nx = 0, ny = 0;               // samples covered along x and y
  double x_min_m = 0, x_max_m = 0;  // world x of the first and last covered samples
  double y_min_m = 0, y_max_m = 0;  // world y of the first and last covered samples
  double height_m = 0;      // effective height (quantized mode: integer units · vertical_scale)
  int visible_samples = 0;  // samples it still owns after later rectangles and the platform
};

// What was generated, for tests, reports and spawning.
struct TerrainInfo {
  TerrainKind kind = TerrainKind::kFlat;
  // Where the robot starts: the tile centre (flat, uneven, steps) or the middle of the run-up
  // (ramp, stairs); z is the highest sample within 1 m of it (legged_gym's env origin z).
  double spawn_x_m = 0, spawn_y_m = 0, spawn_z_m = 0;
  int tile_ix0 = 0, tile_iy0 = 0;  // first field sample of the tile
  int tile_samples = 0;            // tile side in samples, int(size/horizontal_scale)
  // uneven: the drawn levels arange(int(min/vs), int(max/vs)+step, step)·vs; steps: the four
  // effective heights; stairs: the stair levels (0 included); flat, ramp: empty.
  std::vector<double> level_choices_m;
  std::vector<double> levels_used_m;  // sorted distinct sample heights in the tile
  std::vector<TerrainRect> rects;     // steps only
  int platform_ix0 = 0, platform_iy0 = 0, platform_samples = 0;  // steps: the z = 0 platform
  // ramp: world x of the incline's foot, its top, the end of the top and of the decline
  // (= top end when not down), and the rise.
  double ramp_foot_x_m = 0, ramp_top_x_m = 0, ramp_top_end_x_m = 0, ramp_end_x_m = 0;
  double ramp_rise_m = 0;
  // stairs: effective tread and landing after rounding to cells.
  double stair_tread_m = 0, stair_landing_m = 0, stair_first_riser_x_m = 0;
};

// Generates the ground described by spec (validated first). Draws from rng, in this order:
//   flat, ramp, stairs: nothing.
//   uneven: one Below(number of levels) per coarse sample, x-major (for each coarse x index,
//           for each coarse y index), as numpy fills np.random.choice(levels, (ncx, ncy)).
//   steps:  per rectangle: Below(#widths), Below(#lengths), Below(#x starts), Below(#y starts),
//           Below(4) for the height, as discrete_obstacles_terrain calls np.random.choice.
// The same seed gives a bit-identical field. info may be null.
HeightField GenerateTerrain(const TerrainSpec& spec, core::Rng& rng, TerrainInfo* info);

}  // namespace solobench::sim
