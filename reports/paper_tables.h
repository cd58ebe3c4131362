// The published survival rates of the paper's Tables II and III, as data, so that a report can
// print them beside the harness's own numbers. Transcribed from REFERENCE.md §4; survival after
// 15 s, mean ± std over repeats, in percent.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace solobench::reports {

struct PublishedSurvival {
  double mean_pct = 0;
  double std_pct = std::numeric_limits<double>::quiet_NaN();  // NaN where the paper gives none
};

// Table II: trained on flat ground, tested on "uneven ground" (±3.5 cm) and "irregular steps"
// (2.5, 2.75, 2.9 cm), gaits "leap", "crawl", "trot", robots "solo8", "solo9".
struct PaperTableIIEntry {
  std::string terrain;
  std::string gait;
  std::string robot;
  PublishedSurvival survival;
};
const std::vector<PaperTableIIEntry>& PaperTableII();

// Table III: pushes of ±push_m_s in x and y, rows "solo8", "solo9", "solo9 fixed", "solo9 free".
struct PaperTableIIIEntry {
  std::string row;
  double push_m_s = 0;
  PublishedSurvival survival;
};
const std::vector<PaperTableIIIEntry>& PaperTableIII();

// Lookups by the paper's names; nullopt when the paper has no such cell.
std::optional<PublishedSurvival> FindPaperTableII(const std::string& terrain,
                                                  const std::string& gait,
                                                  const std::string& robot);
// push_m_s matches within 1e-9, so 0.7 parsed from "push=0.7" finds the paper's 0.7.
std::optional<PublishedSurvival> FindPaperTableIII(const std::string& row, double push_m_s);

}  // namespace solobench::reports
