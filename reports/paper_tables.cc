#include "reports/paper_tables.h"

#include <cmath>

namespace solobench::reports {

namespace {
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
}

const std::vector<PaperTableIIEntry>& PaperTableII() {
  static const std::vector<PaperTableIIEntry> table = {
      {"uneven ground", "leap", "solo8", {86.24, 5.24}},
      {"uneven ground", "leap", "solo9", {99.60, 0.63}},
      {"uneven ground", "crawl", "solo8", {82.78, 6.62}},
      {"uneven ground", "crawl", "solo9", {87.62, 2.67}},
      {"uneven ground", "trot", "solo8", {88.58, 7.31}},
      {"uneven ground", "trot", "solo9", {99.00, 0.54}},
      {"irregular steps", "leap", "solo8", {81.14, 3.62}},
      {"irregular steps", "leap", "solo9", {92.25, 1.25}},
      {"irregular steps", "crawl", "solo8", {58.94, 6.78}},
      {"irregular steps", "crawl", "solo9", {71.51, 3.23}},
      {"irregular steps", "trot", "solo8", {56.17, 5.49}},
      {"irregular steps", "trot", "solo9", {93.04, 1.58}},
  };
  return table;
}

const std::vector<PaperTableIIIEntry>& PaperTableIII() {
  // "solo9 free" fell every time; the paper prints a bare 0 with no spread
  static const std::vector<PaperTableIIIEntry> table = {
      {"solo8", 0.5, {87.72, 3.24}},       {"solo8", 0.7, {74.54, 4.65}},
      {"solo8", 1.0, {63.91, 6.84}},       {"solo9", 0.5, {93.00, 1.37}},
      {"solo9", 0.7, {85.49, 2.25}},       {"solo9", 1.0, {79.46, 4.19}},
      {"solo9 fixed", 0.5, {86.35, 4.15}}, {"solo9 fixed", 0.7, {75.38, 3.89}},
      {"solo9 fixed", 1.0, {65.03, 3.26}}, {"solo9 free", 0.5, {0, kNone}},
      {"solo9 free", 0.7, {0, kNone}},     {"solo9 free", 1.0, {0, kNone}},
  };
  return table;
}

std::optional<PublishedSurvival> FindPaperTableII(const std::string& terrain,
                                                  const std::string& gait,
                                                  const std::string& robot) {
  for (const auto& e : PaperTableII())
    if (e.terrain == terrain && e.gait == gait && e.robot == robot) return e.survival;
  return std::nullopt;
}

std::optional<PublishedSurvival> FindPaperTableIII(const std::string& row, double push_m_s) {
  for (const auto& e : PaperTableIII())
    if (e.row == row && std::fabs(e.push_m_s - push_m_s) < 1e-9) return e.survival;
  return std::nullopt;
}

}  // namespace solobench::reports
