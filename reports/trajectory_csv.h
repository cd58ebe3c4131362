// Trajectory CSV: the recorded series of an episode that plots and people read back, one row
// per control step. Written by `run` for the first episodes of each group into
// DIR/trajectories/<job_hash>.csv, with DIR/trajectories/index.csv saying which is which.
//
// Columns (SI): t_s, x_m, y_m, z_m (root position), roll_rad, pitch_rad, yaw_rad (ZYX),
// forward_speed_m_s (base velocity along the heading), yaw_rate_rad_s (world z), cmd_vx_m_s,
// cmd_yaw_rate_rad_s, waist_rad (empty without a waist), contact_FL, contact_FR, contact_HL,
// contact_HR (0/1).
#pragma once

#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "metrics/record.h"
#include "metrics/trajectory.h"

namespace solobench::reports {

const std::vector<std::string>& TrajectoryCsvColumns();

// Numbers at %.9g: enough for plots, a tenth of the size of full precision.
void WriteTrajectoryCsv(const metrics::Trajectory& trajectory, std::ostream& out);

// A read-back table: columns by name; empty cells are NaN. Throws naming the line on a
// malformed row.
struct SeriesTable {
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> values;
  const std::vector<double>& at(const std::string& column) const;  // throws if absent
  size_t rows() const { return values.empty() ? 0 : values.begin()->second.size(); }
};
SeriesTable ReadSeriesCsv(std::istream& in);

// index.csv: one line per kept trajectory (file, and the record's identifying columns).
void WriteTrajectoryIndexHeader(std::ostream& out);
void WriteTrajectoryIndexLine(const metrics::EpisodeRecord& record, const std::string& file,
                              std::ostream& out);

}  // namespace solobench::reports
