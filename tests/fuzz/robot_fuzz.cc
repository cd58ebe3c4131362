// Fuzz target: the robot loader. An input is robot.json, then (after fuzz_support.h's kNextFile
// line) the URDF it names as "robot.urdf"; both are read the way a plan reads a robot:
// LoadRobotSpec, then BuildRobotModel, then the link poses a renderer asks of the model.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <exception>

#include "harness/sim/robot_model.h"
#include "robots/robot_spec.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace solobench;
  const auto [robot_json, urdf] = fuzz::SplitInput(fuzz::AsText(data, size));
  const std::filesystem::path dir = fuzz::WorkDir("robot");
  fuzz::WriteFile(dir / "robot.json", robot_json);
  fuzz::WriteFile(dir / "robot.urdf", urdf);
  try {
    const sim::RobotModel model = sim::BuildRobotModel(robots::LoadRobotSpec(dir / "robot.json"));
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
    model.LinkPoses(Eigen::Isometry3d::Identity(), q);
  } catch (const std::exception&) {
    // a file the loader refuses, with a message: what it is meant to do
  }
  return 0;
}
