// `solobench stand`: each robot and variant holds its default pose under PD for a while, on a
// chosen terrain, optionally pushed. The quickest check that a model, its actuators and the
// world are sane; the default suite of the set-up script until scenarios land.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/sim/simulation.h"
#include "reports/text_table.h"

namespace solobench::cli {

namespace {

struct StandOptions {
  std::vector<std::string> robots;
  std::vector<std::string> variants;
  std::string terrain = "flat";
  double duration_s = 10;
  uint64_t seed = 1;
  double physics_hz = 1000;
  int decimation = 20;
  std::string push_kind;
  double push_max = 0;
  double push_interval_s = 1.0;
  bool table_i = false;
  bool digest = false;
};

struct StandRow {
  std::string robot, variant;
  sim::Termination end;
  double height_m = 0, expected_m = 0, drift_m = 0, limit_excess_rad = 0, wall_s = 0;
  double max_abs_waist_rad = NAN;
  uint64_t digest = 1469598103934665603ULL;  // FNV-1a over every observed state
};

// Folds the raw bytes of a state into an FNV-1a hash: equal digests mean bit-identical runs.
void Fold(uint64_t& h, const double* v, size_t n) {
  const auto* b = reinterpret_cast<const unsigned char*>(v);
  for (size_t i = 0; i < n * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ULL;
}

void Fold(uint64_t& h, const sim::RobotState& s) {
  Fold(h, s.p_WR.data(), 3);
  Fold(h, s.q_WR.coeffs().data(), 4);
  Fold(h, s.v_WB_W.data(), 3);
  Fold(h, s.w_WB_W.data(), 3);
  Fold(h, s.q.data(), s.q.size());
  Fold(h, s.dq.data(), s.dq.size());
  Fold(h, s.tau.data(), s.tau.size());
}

StandRow RunOne(const sim::RobotModel& model, const std::string& variant, const StandOptions& o) {
  sim::SimulationSpec spec;
  spec.physics_dt_s = 1.0 / o.physics_hz;
  spec.decimation = o.decimation;
  spec.variant = variant;
  spec.terrain.kind = sim::ParseTerrainKind(o.terrain);
  if (o.table_i) spec.randomization = sim::RandomizationSpec::PaperTableI();
  if (!o.push_kind.empty()) {
    sim::PushSpec p;
    p.kind = sim::ParsePushKind(o.push_kind);
    p.start_s = o.push_interval_s;
    p.interval_s = sim::Distribution::Constant(o.push_interval_s);
    p.x = p.y = sim::Distribution::Uniform(-o.push_max, o.push_max);
    spec.pushes.push_back(p);
  }
  const auto t0 = std::chrono::steady_clock::now();
  sim::Simulation s(model, spec, o.seed);
  const Eigen::Vector3d p0 = s.state().p_WR;
  const auto hold = s.HoldDefaultPose();
  const int waist = model.JointIndex("waist");
  StandRow row;
  row.robot = model.spec.name;
  row.variant = variant;
  row.expected_m = model.spec.default_base_height_m;
  const long steps = std::lround(o.duration_s / s.control_dt_s());
  double max_waist = 0;
  for (long k = 0; k < steps && !row.end.done(); ++k) {
    row.end = s.ControlStep(hold);
    const auto& st = s.state();
    for (int j = 0; j < model.num_dofs(); ++j) {
      const auto& l = model.links[model.joints[j].link];
      row.limit_excess_rad =
          std::max({row.limit_excess_rad, st.q[j] - l.upper_rad, l.lower_rad - st.q[j]});
    }
    if (waist >= 0) max_waist = std::max(max_waist, std::abs(st.q[waist]));
    Fold(row.digest, st);
  }
  if (!row.end.done()) row.end.status = core::EpisodeStatus::kSurvived;
  const auto& st = s.state();
  row.height_m = st.p_WR.z() - s.world().terrain().HeightAt(st.p_WR.x(), st.p_WR.y());
  row.drift_m = (st.p_WR - p0).head<2>().norm();
  if (waist >= 0) row.max_abs_waist_rad = max_waist;
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

}  // namespace

void AddStandCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto o = std::make_shared<StandOptions>();
  auto* cmd = app.add_subcommand(
      "stand", "Hold each robot's default pose under PD and report height, drift and limits");
  cmd->add_option("-r,--robot", o->robots, "robots (default: all)");
  cmd->add_option("-v,--variant", o->variants, "variants (default: every variant of each robot)");
  cmd->add_option("-t,--terrain", o->terrain, "flat, uneven, steps, ramp, stairs")
      ->capture_default_str();
  cmd->add_option("-d,--duration", o->duration_s, "simulated seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("-s,--seed", o->seed, "episode seed")->capture_default_str();
  cmd->add_option("--physics-hz", o->physics_hz, "physics rate")
      ->capture_default_str()
      ->check(CLI::Range(100.0, 100000.0));
  cmd->add_option("--decimation", o->decimation, "physics steps per control step")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--push", o->push_kind, "push kind: set_velocity, add_velocity, force");
  cmd->add_option("--push-max", o->push_max, "push draw U(±max) in x and y (m/s or N)")
      ->capture_default_str();
  cmd->add_option("--push-interval", o->push_interval_s, "seconds between pushes; 0: every step")
      ->capture_default_str();
  cmd->add_flag("--table-i", o->table_i, "apply the paper's Table I randomization");
  cmd->add_flag("--digest", o->digest,
                "add a column with a hash of every observed state (equal: bit-identical runs)");
  cmd->callback([&global, &exit_code, o] {
    std::vector<std::string> names =
        o->robots.empty() ? robots::ListRobots(global.robots_dir) : o->robots;
    std::vector<std::string> header = {
        "robot",   "variant",          "terrain",         "status", "height m", "expected m",
        "drift m", "limit excess rad", "max |waist| rad", "wall s", "reason"};
    if (o->digest) header.push_back("digest");
    reports::TextTable t(header);
    t.SetAlign(1, reports::TextTable::Align::kLeft);
    t.SetAlign(2, reports::TextTable::Align::kLeft);
    t.SetAlign(3, reports::TextTable::Align::kLeft);
    t.SetAlign(10, reports::TextTable::Align::kLeft);
    bool all_survived = true;
    for (const auto& name : names) {
      const sim::RobotModel model = sim::LoadRobotModel(global.robots_dir, name);
      std::vector<std::string> variants;
      if (o->variants.empty()) {
        for (const auto& v : model.spec.variants) variants.push_back(v.name);
      } else {  // a robot without a requested variant is skipped, not an error
        for (const auto& v : o->variants)
          for (const auto& known : model.spec.variants)
            if (known.name == v) variants.push_back(v);
      }
      for (const auto& v : variants) {
        const StandRow r = RunOne(model, v, *o);
        all_survived &= r.end.status == core::EpisodeStatus::kSurvived;
        using reports::Fmt;
        std::vector<std::string> cells = {
            r.robot,
            r.variant,
            o->terrain,
            core::ToString(r.end.status),
            Fmt("%.4f", r.height_m),
            Fmt("%.4f", r.expected_m),
            Fmt("%.4f", r.drift_m),
            Fmt("%.4f", std::max(0.0, r.limit_excess_rad)),
            std::isnan(r.max_abs_waist_rad) ? "-" : Fmt("%.4f", r.max_abs_waist_rad),
            Fmt("%.2f", r.wall_s),
            r.end.reason};
        if (o->digest) {
          char hex[20];
          std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(r.digest));
          cells.push_back(hex);
        }
        t.AddRow(std::move(cells));
      }
    }
    t.Print(std::cout);
    exit_code = all_survived ? 0 : 1;
  });
}

}  // namespace solobench::cli
