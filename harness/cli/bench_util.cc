#include "harness/cli/bench_util.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>

namespace solobench::cli {

double BareStepsPerSecond(const sim::RobotModel& model, const sim::SimulationSpec& spec,
                          double seconds, uint64_t seed) {
  sim::Simulation s(model, spec, seed);
  btMultiBody& mb = s.world().bullet_multibody();
  btMultiBodyDynamicsWorld& world = s.world().bullet_world();
  struct Dof {
    int link;
    double target, kp, kd, limit;
  };
  std::vector<Dof> dofs;
  for (int j = 0; j < model.num_dofs(); ++j)
    if (s.world().IsDof(j))
      dofs.push_back({s.world().BulletDof(j), model.joints[j].default_rad,
                      model.spec.standing_kp_Nm_per_rad, model.spec.standing_kd_Nm_s_per_rad,
                      model.joints[j].actuator.TorqueLimit()});
  const double dt = spec.physics_dt_s;
  const long steps = std::lround(seconds / dt);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    for (const Dof& d : dofs) {
      const double tau = d.kp * (d.target - mb.getJointPos(d.link)) - d.kd * mb.getJointVel(d.link);
      mb.addJointTorque(d.link, std::clamp(tau, -d.limit, d.limit));
    }
    world.stepSimulation(dt, 0, dt);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return steps / wall;
}

double HeapBytes() {
  const struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks + mi.hblkhd);
}

}  // namespace solobench::cli
