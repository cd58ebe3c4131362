// `solobench robots [NAME]`: what robots there are, and everything about one of them.
#include <cmath>
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/sim/robot_model.h"
#include "reports/text_table.h"

namespace solobench::cli {

namespace {

using reports::Fmt;
using reports::TextTable;

void PrintList(const std::filesystem::path& dir) {
  TextTable t({"robot", "DOF", "mass kg", "links", "variants", "URDF source"});
  t.SetAlign(4, TextTable::Align::kLeft);
  t.SetAlign(5, TextTable::Align::kLeft);
  for (const auto& name : robots::ListRobots(dir)) {
    const sim::RobotModel m = sim::LoadRobotModel(dir, name);
    std::string variants;
    for (const auto& v : m.spec.variants) variants += (variants.empty() ? "" : ", ") + v.name;
    std::string source = m.spec.source.substr(0, 60);
    t.AddRow({name, std::to_string(m.num_dofs()), Fmt("%.4f", m.TotalMass()),
              std::to_string(m.links.size()), variants, source});
  }
  t.Print(std::cout);
}

void PrintRobot(const std::filesystem::path& dir, const std::string& name) {
  const sim::RobotModel m = sim::LoadRobotModel(dir, name);
  std::cout << m.spec.name << ": " << m.num_dofs() << " DOF, " << Fmt("%.5f", m.TotalMass())
            << " kg, URDF " << m.spec.urdf.string() << "\n"
            << "source: " << m.spec.source << "\n"
            << "standing: base height " << Fmt("%.4f", m.spec.default_base_height_m) << " m, PD kp "
            << m.spec.standing_kp_Nm_per_rad << " kd " << m.spec.standing_kd_Nm_s_per_rad << "\n\n";
  TextTable joints({"#", "joint", "default rad", "lower rad", "upper rad", "torque N·m",
                    "vel rad/s", "armature kg·m²", "damping", "friction N·m"});
  for (int j = 0; j < m.num_dofs(); ++j) {
    const auto& jm = m.joints[j];
    const auto& l = m.links[jm.link];
    joints.AddRow(
        {std::to_string(j), jm.name, Fmt("%.3f", jm.default_rad),
         std::isfinite(l.lower_rad) ? Fmt("%.3f", l.lower_rad) : "-inf",
         std::isfinite(l.upper_rad) ? Fmt("%.3f", l.upper_rad) : "inf",
         Fmt("%.3f", jm.actuator.TorqueLimit()), Fmt("%.1f", jm.actuator.velocity_limit_rad_s),
         Fmt("%.3g", jm.actuator.armature_kg_m2), Fmt("%.3g", jm.actuator.damping_Nm_s_per_rad),
         Fmt("%.3g", jm.actuator.friction_Nm)});
  }
  joints.SetAlign(1, TextTable::Align::kLeft);
  joints.Print(std::cout);
  std::cout << "\n";
  TextTable links({"link", "parent", "mass kg", "Ixx", "Iyy", "Izz", "collision shapes"});
  links.SetAlign(1, TextTable::Align::kLeft);
  for (const auto& l : m.links) {
    links.AddRow({l.name, l.parent < 0 ? "-" : m.links[l.parent].name, Fmt("%.5f", l.mass_kg),
                  Fmt("%.3e", l.inertia_B.x()), Fmt("%.3e", l.inertia_B.y()),
                  Fmt("%.3e", l.inertia_B.z()), std::to_string(l.collisions.size())});
  }
  links.Print(std::cout);
  std::cout << "\nvariants:\n";
  for (const auto& v : m.spec.variants)
    std::cout << "  " << v.name << (v.description.empty() ? "" : ": " + v.description) << "\n";
  std::cout << "\nassumptions:\n";
  for (const auto& a : m.spec.assumptions) std::cout << "  - " << a << "\n";
}

}  // namespace

void AddRobotsCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto* cmd = app.add_subcommand("robots", "List the robots, or describe one in full");
  auto name = std::make_shared<std::string>();
  cmd->add_option("name", *name, "robot to describe (joints, links, limits, assumptions)");
  cmd->callback([&global, &exit_code, name] {
    if (name->empty())
      PrintList(global.robots_dir);
    else
      PrintRobot(global.robots_dir, *name);
    exit_code = 0;
  });
}

}  // namespace solobench::cli
