// The field visitor of the tg backend's GaitShape: the one place that names its keys and the
// values each may take, for the core reader (core::ReadObject) to read a gait_shape object of a
// policy file or a training config in file order and report every problem with its pointer.
#pragma once

#include <string>

#include "harness/core/json_reader.h"
#include "harness/policy/tg_policy.h"

namespace solobench::policy {

template <class V>
void Visit(GaitShape& g, V& v) {
  using core::Range;
  v.Required("phase_offset_cycle", g.phase_offset, Range::HalfOpen(0, 1));
  v.Required("duty_factor", g.duty_factor, Range::Closed(0.05, 0.95));
  v("turn_phase_shift_cycle_per_radps", g.turn_phase_shift, Range::Closed(-0.5, 0.5));
  // FL is the reference the other lags are measured from
  v.After([&g](core::JsonReader& r, const std::string& ptr) {
    if (g.phase_offset[0] != 0)
      r.Error(core::Pointer(ptr, "phase_offset_cycle") + "/0", "0 (FL is the reference)",
              core::Json(g.phase_offset[0]).dump());
  });
}

}  // namespace solobench::policy
