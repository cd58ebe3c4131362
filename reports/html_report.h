// HTML report: DIR/html/index.html, one page a browser opens from disk, with no network at all:
// inline CSS, one small inline script, no external fonts or scripts. It holds
//   - the provenance of the newest run and a line per run in the store;
//   - one table per grouping (GroupBy): survival mean ± std over repeats and its bootstrap
//     interval, status counts, each metric as mean ± std;
//   - the plots (PlotResults, drawn into html/plots/, shown as SVG through <img>);
//   - renders: every *.png, *.gif (as <img>) and *.mp4 (as <video>) under DIR/renders/,
//     copied into html/renders/, captioned from the file name;
//   - the failed-episode gallery: every episode that did not survive, with its reason, and the
//     stills whose file name holds its job hash (or the hash's first 8 characters).
// Every text that comes from data is HTML-escaped.
//
// The inline script only checks the page once it has loaded: it marks <html> with
// data-image-check="ok N/N" or "broken: SRC ..." and repeats it in the title, so a headless
// browser's --dump-dom tells whether every image resolved.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/record.h"
#include "reports/plots.h"
#include "reports/provenance.h"

namespace solobench::reports {

struct HtmlReportRequest {
  std::filesystem::path results_dir;  // DIR: renders/ and trajectories/ are read from here
  std::string heading = "solobench report";
  // Groupings, one table each; empty: one table by scenario, robot, variant, gait,
  // condition_label.
  std::vector<std::vector<std::string>> groupings;
  // Table metrics, catalogue names (metrics::FindMetric); unknown names are left out.
  std::vector<std::string> metrics = {"yaw_rate_mean_rad_s",    "yaw_rate_mae_rad_s",
                                      "forward_speed_mean_m_s", "forward_speed_mae_m_s",
                                      "turning_radius_m",       "base_roll_rms_rad",
                                      "foot_slip_m_s",          "cost_of_transport"};
  // Provenance JSON of every run in the store, oldest first (ResultStore::RunProvenance).
  std::vector<std::string> run_provenance;
  bool plots = true;  // draw PlotResults into html/plots/
  // trajectories_dir empty: DIR/trajectories.
  ResultPlotsRequest plot_request;
};

struct HtmlReport {
  std::filesystem::path index;                       // html/index.html
  std::vector<PlotResult> plots;                     // drawn into html/plots/
  std::vector<std::filesystem::path> renders;        // copied into html/renders/
  std::vector<std::filesystem::path> Files() const;  // index, plot files, renders
};

// Writes html_dir/index.html (creating html_dir), html_dir/plots/ and html_dir/renders/.
// Throws std::runtime_error when a file cannot be written or gnuplot fails.
HtmlReport WriteHtmlReport(const std::vector<metrics::EpisodeRecord>& records,
                           const RunContext& context, const HtmlReportRequest& request,
                           const std::filesystem::path& html_dir);

// & < > " ' as entities.
std::string HtmlEscape(const std::string& text);

// "solo9_trot_push=0.5-ep3.png" -> "solo9 trot push=0.5-ep3"; a folder under renders/ becomes
// a prefix: "fell/solo8_0.png" -> "fell: solo8 0".
std::string CaptionFromFileName(const std::filesystem::path& relative_path);

}  // namespace solobench::reports
