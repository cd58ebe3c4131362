#include "metrics/slip.h"

#include <limits>
#include <stdexcept>
#include <string>

#include "metrics/statistics.h"
#include "metrics/window.h"

namespace solobench::metrics {

double FootSlip(const Trajectory& trajectory, double steady_start_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  if (!IsUsable(window)) return kNaN;
  double speed_sum = 0;
  long in_contact = 0;
  for (const TrajectorySample& s : window) {
    if (s.foot_contact.size() != s.v_WF_W.size()) {
      throw std::invalid_argument("FootSlip: sample at t = " + std::to_string(s.t_s) + " has " +
                                  std::to_string(s.foot_contact.size()) + " contact flags but " +
                                  std::to_string(s.v_WF_W.size()) + " foot velocities");
    }
    for (size_t k = 0; k < s.foot_contact.size(); ++k) {
      if (!s.foot_contact[k]) continue;
      speed_sum += s.v_WF_W[k].head<2>().norm();
      ++in_contact;
    }
  }
  return in_contact > 0 ? speed_sum / static_cast<double>(in_contact) : kNaN;
}

}  // namespace solobench::metrics
