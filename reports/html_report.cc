#include "reports/html_report.h"
#include "harness/core/output_file.h"

#include "reports/junit_reporter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "metrics/metric.h"
#include "reports/aggregate.h"
#include "reports/markdown_reporter.h"
#include "reports/reporter.h"

namespace solobench::reports {

namespace {

namespace fs = std::filesystem;

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1400px;
       padding: 0 1em; color: #222; background: #fff; }
h1 { font-size: 1.6em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; }
th { background: #f2f2f2; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.failed td { background: #fff3f3; }
dl.prov { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; }
dl.prov dt { font-weight: bold; } dl.prov dd { margin: 0; font-family: monospace; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure img, figure video { max-width: 640px; height: auto; border: 1px solid #ddd; }
div.wide { overflow-x: auto; }
figcaption { font-size: 0.85em; color: #555; max-width: 640px; }
code { font-size: 0.9em; }
.note { color: #666; font-size: 0.9em; }
)";

// Marks the page with whether every image loaded (see the header).
const char* kImageCheck = R"(
window.addEventListener("load", function () {
  var broken = [];
  var images = document.images;
  for (var i = 0; i < images.length; ++i) {
    if (!(images[i].complete && images[i].naturalWidth > 0))
      broken.push(images[i].getAttribute("src"));
  }
  var verdict = broken.length === 0
      ? "ok " + images.length + "/" + images.length
      : "broken: " + broken.join(" ");
  document.documentElement.setAttribute("data-image-check", verdict);
  document.title = document.title + " [" + verdict + "]";
});
)";

std::string Fixed(double v, int decimals) {
  return std::isfinite(v) ? FormatFixed(v, decimals) : "—";
}

std::string MeanStd(double mean, double std, int count) {
  if (!std::isfinite(mean)) return "—";
  const int d = DisplayDecimals(mean, std);
  std::string out = FormatFixed(mean, d);
  if (std::isfinite(std)) out += " ± " + FormatFixed(std, d);
  if (count == 1) out += " (n=1)";
  return out;
}

std::string Td(const std::string& text, bool numeric = false) {
  return std::string(numeric ? "<td class=\"num\">" : "<td>") + HtmlEscape(text) + "</td>";
}

std::string Short(const std::string& hash) { return hash.substr(0, 12); }

void Table(std::ostream& out, const std::vector<AggregateRow>& rows) {
  if (rows.empty()) {
    out << "<p class=\"note\">No episodes.</p>\n";
    return;
  }
  out << "<div class=\"wide\"><table>\n<thead><tr>";
  for (const auto& [column, value] : rows.front().keys)
    out << "<th>" << HtmlEscape(column) << "</th>";
  out << "<th>episodes</th><th>repeats</th><th>survival (%)</th><th>"
      << HtmlEscape(FormatFixed(100 * rows.front().bootstrap.confidence, 0))
      << " % CI</th><th>survived</th><th>fell</th><th>diverged</th><th>error</th>";
  for (const auto& m : rows.front().metrics)
    out << "<th>" << HtmlEscape(MarkdownMetricHeader(m.info)) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const auto& r : rows) {
    out << "<tr>";
    for (const auto& [column, value] : r.keys) out << Td(value);
    out << Td(std::to_string(r.episodes), true) << Td(std::to_string(r.repeats), true)
        << Td(Fixed(r.survival_mean_pct, 2) + " ± " + Fixed(r.survival_std_pct, 2), true)
        << Td("[" + Fixed(r.survival_ci_pct.low, 1) + ", " + Fixed(r.survival_ci_pct.high, 1) + "]",
              true)
        << Td(std::to_string(r.status.survived), true) << Td(std::to_string(r.status.fell), true)
        << Td(std::to_string(r.status.diverged), true) << Td(std::to_string(r.status.error), true);
    for (const auto& m : r.metrics) out << Td(MeanStd(m.mean, m.std, m.count), true);
    out << "</tr>\n";
  }
  out << "</tbody>\n</table></div>\n";
}

void Provenance(std::ostream& out, const RunContext& c, const std::vector<std::string>& runs) {
  auto item = [&](const std::string& k, const std::string& v) {
    out << "<dt>" << HtmlEscape(k) << "</dt><dd>" << HtmlEscape(v) << "</dd>\n";
  };
  out << "<dl class=\"prov\">\n";
  item("solobench", c.solobench_version);
  item("git commit", c.git_commit + (c.git_dirty ? " (dirty)" : ""));
  item("build", c.build_type);
  item("compiler", c.compiler);
  item("host", c.host);
  item("started (UTC)", c.start_time_utc);
  item("command", c.command_line);
  for (const auto& s : c.scenarios) item("scenario", s.name + " " + s.hash);
  std::string seeds;
  for (auto s : c.seeds) seeds += (seeds.empty() ? "" : " ") + std::to_string(s);
  if (!seeds.empty()) item("seeds", seeds);
  item("report schema", std::to_string(c.schema_version));
  out << "</dl>\n";
  if (runs.empty()) return;
  out << "<table>\n<thead><tr><th>run</th><th>started (UTC)</th><th>commit</th><th>host</th>"
         "<th>command</th></tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto j = nlohmann::json::parse(runs[i], nullptr, false);
    auto field = [&](const char* key) {
      return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                                    : std::string("unknown");
    };
    const bool dirty = j.is_object() && j.value("git_dirty", false);
    out << "<tr>" << Td(std::to_string(i + 1), true) << Td(field("start_time_utc"))
        << Td(field("git_commit").substr(0, 12) + (dirty ? " (dirty)" : "")) << Td(field("host"))
        << Td(field("command_line")) << "</tr>\n";
  }
  out << "</tbody>\n</table>\n";
}

bool IsRender(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".gif" || ext == ".mp4";
}

bool IsVideo(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".mp4";
}

// A relative path as a URL path: each segment percent-encoded where it is not plain.
std::string UrlPath(const fs::path& relative) {
  std::string out;
  for (const auto& part : relative) {
    if (!out.empty()) out += '/';
    for (unsigned char c : part.string()) {
      if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
        out += static_cast<char>(c);
      } else {
        char buf[4];
        std::snprintf(buf, sizeof buf, "%%%02X", c);
        out += buf;
      }
    }
  }
  return out;
}

void Media(std::ostream& out, const fs::path& relative_to_html, const std::string& caption) {
  const std::string src = HtmlEscape(UrlPath(relative_to_html));
  out << "<figure>";
  if (IsVideo(relative_to_html)) {
    out << "<video controls preload=\"metadata\" src=\"" << src << "\"></video>";
  } else {
    out << "<img src=\"" << src << "\" alt=\"" << HtmlEscape(caption) << "\">";
  }
  out << "<figcaption>" << HtmlEscape(caption) << "</figcaption></figure>\n";
}

}  // namespace

// The same five entities as XML: a page with hostile text in a reason or a label stays a page.
std::string HtmlEscape(const std::string& text) { return XmlEscape(text); }

std::string CaptionFromFileName(const fs::path& relative_path) {
  std::string stem = relative_path.stem().string();
  std::replace(stem.begin(), stem.end(), '_', ' ');
  const fs::path parent = relative_path.parent_path();
  return parent.empty() ? stem : parent.generic_string() + ": " + stem;
}

std::vector<fs::path> HtmlReport::Files() const {
  std::vector<fs::path> out = {index};
  for (const auto& p : plots)
    for (const auto& f : p.Files()) out.push_back(f);
  out.insert(out.end(), renders.begin(), renders.end());
  return out;
}

namespace {

// The results folder's renders, copied with their folders into html_dir/renders in name
// order; returns their paths relative to renders/.
std::vector<fs::path> CopyRenders(const fs::path& results_dir, const fs::path& html_dir,
                                  std::vector<fs::path>* copied) {
  const fs::path renders_dir = results_dir / "renders";
  std::vector<fs::path> renders;
  if (!results_dir.empty() && fs::is_directory(renders_dir))
    for (const auto& e : fs::recursive_directory_iterator(renders_dir))
      if (e.is_regular_file() && IsRender(e.path()))
        renders.push_back(fs::relative(e.path(), renders_dir));
  std::sort(renders.begin(), renders.end(), [](const fs::path& a, const fs::path& b) {
    return NaturalLess(a.string(), b.string());
  });
  for (const auto& r : renders) {
    const fs::path to = html_dir / "renders" / r;
    core::CreateDirectories(to.parent_path());
    core::CopyFileAtomically(renders_dir / r, to);
    copied->push_back(to);
  }
  return renders;
}

// "Results": one table per grouping of the request (by default scenario, robot, variant, gait,
// condition).
void Tables(std::ostream& out, const std::vector<metrics::EpisodeRecord>& records,
            const RunContext& context, const HtmlReportRequest& request, int failed) {
  std::vector<metrics::MetricInfo> infos;
  for (const auto& name : request.metrics)
    if (const auto* m = metrics::FindMetric(name)) infos.push_back(*m);
  auto groupings = request.groupings;
  if (groupings.empty()) groupings = {{"scenario", "robot", "variant", "gait", "condition_label"}};
  out << "<h2 id=\"tables\">Results</h2>\n<p class=\"note\">" << records.size() << " episodes, "
      << failed << " did not survive. " << kAggregationRule << "</p>\n";
  for (const auto& note : TableNotes(context))
    out << "<p class=\"note\">Note (" << HtmlEscape(note) << ")</p>\n";
  for (const auto& g : groupings) {
    AggregateOptions options;
    options.group_by = g;
    options.metrics = infos;
    const auto rows = GroupBy(records, options);
    std::string title = "by";
    for (const auto& c : g) title += (title == "by" ? " " : ", ") + c;
    out << "<h3>" << HtmlEscape(rows.empty() ? title : DefaultTitle(rows)) << "</h3>\n";
    Table(out, rows);
  }
}

// "Episodes that did not survive": their rows, then the stills rendered of them.
void FailedEpisodes(std::ostream& out, const std::vector<metrics::EpisodeRecord>& records,
                    const std::vector<fs::path>& renders, int failed) {
  out << "<h2 id=\"failed\">Episodes that did not survive</h2>\n";
  if (failed == 0) {
    out << "<p class=\"note\">Every episode survived.</p>\n";
    return;
  }
  out << "<div "
         "class=\"wide\"><table>\n<thead><tr><th>scenario</th><th>robot</th><th>variant</"
         "th><th>gait</th>"
         "<th>condition</th><th>repeat</th><th>episode</th><th>seed</th><th>status</th>"
         "<th>reason</th><th>end (s)</th><th>job</th></tr></thead>\n<tbody>\n";
  for (const auto& r : records) {
    if (r.status == core::EpisodeStatus::kSurvived) continue;
    out << "<tr class=\"failed\">" << Td(r.scenario) << Td(r.robot) << Td(r.variant) << Td(r.gait)
        << Td(r.condition_label) << Td(std::to_string(r.repeat), true)
        << Td(std::to_string(r.episode), true) << Td(std::to_string(r.seed), true)
        << Td(core::ToString(r.status)) << Td(r.reason) << Td(FormatFixed(r.end_time_s, 2), true)
        << "<td><code>" << HtmlEscape(Short(r.job_hash)) << "</code></td></tr>\n";
  }
  out << "</tbody>\n</table></div>\n";
  bool heading = false;
  for (const auto& r : records) {
    if (r.status == core::EpisodeStatus::kSurvived || r.job_hash.empty()) continue;
    const std::string key = r.job_hash.size() > 8 ? r.job_hash.substr(0, 8) : r.job_hash;
    for (const auto& f : renders) {
      if (f.filename().string().find(key) == std::string::npos) continue;
      if (!heading) out << "<h3>Stills of failed episodes</h3>\n";
      heading = true;
      Media(out, fs::path("renders") / f,
            r.robot + " " + r.variant + " " + r.condition_label + " repeat " +
                std::to_string(r.repeat) + " episode " + std::to_string(r.episode) + ": " +
                core::ToString(r.status) + std::string(" (") + r.reason + ")");
    }
  }
}

}  // namespace

HtmlReport WriteHtmlReport(const std::vector<metrics::EpisodeRecord>& records,
                           const RunContext& context, const HtmlReportRequest& request,
                           const fs::path& html_dir) {
  core::CreateDirectories(html_dir);
  HtmlReport report;
  report.index = html_dir / "index.html";
  if (request.plots) {
    ResultPlotsRequest plots = request.plot_request;
    if (plots.trajectories_dir.empty())
      plots.trajectories_dir = request.results_dir / "trajectories";
    report.plots = PlotResults(records, plots, html_dir / "plots");
  }
  const std::vector<fs::path> renders = CopyRenders(request.results_dir, html_dir, &report.renders);
  int failed = 0;
  for (const auto& r : records) failed += r.status != core::EpisodeStatus::kSurvived;

  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << HtmlEscape(request.heading) << "</title>\n<style>" << kStyle
      << "</style>\n</head>\n<body>\n<h1>" << HtmlEscape(request.heading) << "</h1>\n";
  out << "<h2 id=\"provenance\">Provenance</h2>\n";
  Provenance(out, context, request.run_provenance);
  Tables(out, records, context, request, failed);
  if (!report.plots.empty()) {
    out << "<h2 id=\"plots\">Plots</h2>\n<p class=\"note\">Each figure's data (.dat) and gnuplot "
        << "script (.gp) are beside it in plots/; edit the script and run gnuplot to "
           "restyle.</p>\n";
    for (const auto& p : report.plots) {
      const fs::path image = !p.svg.empty() ? p.svg : p.png;
      Media(out, fs::path("plots") / image.filename(), p.title);
    }
  }
  if (!renders.empty()) {
    out << "<h2 id=\"renders\">Renders</h2>\n";
    for (const auto& r : renders) Media(out, fs::path("renders") / r, CaptionFromFileName(r));
  }
  FailedEpisodes(out, records, renders, failed);
  out << "<script>" << kImageCheck << "</script>\n</body>\n</html>\n";
  core::WriteFileAtomically(report.index, out.str());
  return report;
}

}  // namespace solobench::reports
