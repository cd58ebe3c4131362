// The episode row's schema: the one list of an EpisodeRecord's key fields, in column order,
// that the result store, the per-episode exports and the reporters' group columns all walk.
//
// VisitRowFields(record, v) calls v(name, field) for each key field; the fields are
// std::string, int, uint64_t, double or core::EpisodeStatus, so a visitor overloads on those
// (a const record gives const fields). The metric columns follow the key fields, one per
// catalogue metric (metrics/metric.h), in catalogue order. Adding a key field here adds it to
// the store (a new column in new files), the CSV and JSON exports and `--group-by` at once.
#pragma once

#include "metrics/record.h"

namespace solobench::metrics {

template <class Record, class V>
void VisitRowFields(Record& r, V&& v) {
  v("job_hash", r.job_hash);  // the primary key: everything that decided the episode
  v("scenario", r.scenario);
  v("robot", r.robot);
  v("variant", r.variant);
  v("gait", r.gait);
  v("policy", r.policy);
  v("condition", r.condition);
  v("condition_label", r.condition_label);
  v("repeat", r.repeat);
  v("episode", r.episode);
  v("seed", r.seed);
  v("status", r.status);
  v("reason", r.reason);
  v("end_time_s", r.end_time_s);
  v("wall_s", r.wall_s);  // the one field that is not deterministic
}

}  // namespace solobench::metrics
