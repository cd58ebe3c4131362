#include "reports/trajectory_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "reports/csv_reporter.h"

namespace solobench::reports {

namespace {

std::string Num(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& TrajectoryCsvColumns() {
  static const std::vector<std::string> c = {"t_s",
                                             "x_m",
                                             "y_m",
                                             "z_m",
                                             "roll_rad",
                                             "pitch_rad",
                                             "yaw_rad",
                                             "forward_speed_m_s",
                                             "yaw_rate_rad_s",
                                             "cmd_vx_m_s",
                                             "cmd_yaw_rate_rad_s",
                                             "waist_rad",
                                             "contact_FL",
                                             "contact_FR",
                                             "contact_HL",
                                             "contact_HR"};
  return c;
}

void WriteTrajectoryCsv(const metrics::Trajectory& trajectory, std::ostream& out) {
  const auto& cols = TrajectoryCsvColumns();
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n";
  for (const auto& s : trajectory.samples) {
    const Eigen::Matrix3d R = s.q_WR.toRotationMatrix();
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
    const double forward = s.v_WB_W.head<2>().dot(heading);
    const double waist = trajectory.waist_joint >= 0 && trajectory.waist_joint < s.q.size()
                             ? s.q[trajectory.waist_joint]
                             : std::nan("");
    out << Num(s.t_s) << "," << Num(s.p_WR.x()) << "," << Num(s.p_WR.y()) << "," << Num(s.p_WR.z())
        << "," << Num(roll) << "," << Num(pitch) << "," << Num(yaw) << "," << Num(forward) << ","
        << Num(s.w_WB_W.z()) << "," << Num(s.cmd_vx_m_s) << "," << Num(s.cmd_yaw_rate_rad_s) << ","
        << Num(waist);
    for (size_t f = 0; f < 4; ++f)
      out << "," << (f < s.foot_contact.size() ? (s.foot_contact[f] ? "1" : "0") : "");
    out << "\n";
  }
}

const std::vector<double>& SeriesTable::at(const std::string& column) const {
  const auto it = values.find(column);
  if (it == values.end()) throw std::invalid_argument("series has no column \"" + column + "\"");
  return it->second;
}

SeriesTable ReadSeriesCsv(std::istream& in) {
  SeriesTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("series CSV: empty");
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) {
    t.columns.push_back(c);
    t.values[c];
  }
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (cells.size() != t.columns.size())
      throw std::runtime_error("series CSV line " + std::to_string(n) + ": " +
                               std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(t.columns.size()));
    for (size_t i = 0; i < cells.size(); ++i)
      t.values[t.columns[i]].push_back(cells[i].empty() ? std::nan("") : std::stod(cells[i]));
  }
  return t;
}

void WriteTrajectoryIndexHeader(std::ostream& out) {
  out << "file,job_hash,scenario,robot,variant,gait,condition_label,repeat,episode,seed,status\n";
}

void WriteTrajectoryIndexLine(const metrics::EpisodeRecord& r, const std::string& file,
                              std::ostream& out) {
  out << CsvField(file) << "," << r.job_hash << "," << CsvField(r.scenario) << ","
      << CsvField(r.robot) << "," << CsvField(r.variant) << "," << CsvField(r.gait) << ","
      << CsvField(r.condition_label) << "," << r.repeat << "," << r.episode << "," << r.seed << ","
      << CsvField(core::ToString(r.status)) << "\n";
}

}  // namespace solobench::reports
