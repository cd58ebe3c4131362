// `solobench report DIR` regenerates a results folder's reports from its store;
// `solobench export DIR` writes its episode rows as CSV or JSONL.
// `report DIR --plots` also draws DIR/plots/ (gnuplot); `--html` writes DIR/html/index.html with
// its plots, renders and failed-episode gallery.
#include <fstream>
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/run/outputs.h"
#include "harness/run/result_store.h"
#include "reports/csv_reporter.h"
#include "reports/html_report.h"
#include "reports/json_reporter.h"
#include "reports/plots.h"

namespace solobench::cli {

namespace {

std::filesystem::path StoreIn(const std::string& dir) {
  const auto db = std::filesystem::path(dir) / "results.sqlite";
  if (!std::filesystem::exists(db)) throw std::runtime_error(db.string() + ": no such file");
  return db;
}

// The provenance of the newest run in the store, which the report restates.
reports::RunContext ContextOf(const run::ResultStore& store) {
  reports::RunContext c;
  const auto runs = store.RunProvenance();
  if (runs.empty()) return c;
  const auto j = nlohmann::json::parse(runs.back(), nullptr, false);
  if (j.is_discarded()) return c;
  c.solobench_version = j.value("solobench_version", c.solobench_version);
  c.git_commit = j.value("git_commit", c.git_commit);
  c.git_dirty = j.value("git_dirty", false);
  c.build_type = j.value("build_type", c.build_type);
  c.compiler = j.value("compiler", c.compiler);
  c.host = j.value("host", c.host);
  c.start_time_utc = j.value("start_time_utc", "");
  c.command_line = j.value("command_line", "");
  if (j.contains("scenarios"))
    for (const auto& s : j["scenarios"])
      c.scenarios.push_back({s.value("name", ""), s.value("hash", "")});
  if (j.contains("seeds")) c.seeds = j["seeds"].get<std::vector<uint64_t>>();
  return c;
}

// Learning curves of the (robot, gait) pairs the records hold, where training left one.
std::vector<std::pair<std::string, std::filesystem::path>> LearningCurves(
    const std::vector<metrics::EpisodeRecord>& records, const std::filesystem::path& robots_dir) {
  std::vector<std::pair<std::string, std::filesystem::path>> out;
  for (const auto& r : records) {
    const auto file = robots_dir / r.robot / "policies" / r.gait / "learning_curve.csv";
    const std::string label = r.robot + " " + r.gait;
    bool seen = false;
    for (const auto& [l, f] : out) seen |= l == label;
    if (!seen && !r.gait.empty() && std::filesystem::exists(file)) out.emplace_back(label, file);
  }
  return out;
}

}  // namespace

void AddReportCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto formats = std::make_shared<std::string>("md,csv,json");
  auto group_by = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("report", "Regenerate the reports of a results folder");
  cmd->add_option("dir", *dir, "results folder (holds results.sqlite)")->required();
  cmd->add_option("--format", *formats, "comma-separated: md,csv,json,tex")->capture_default_str();
  cmd->add_option("--group-by", *group_by,
                  "record columns (scenario, robot, variant, gait, policy, condition_label, "
                  "condition.KEY, ...)");
  auto html = std::make_shared<bool>(false);
  auto plots = std::make_shared<bool>(false);
  cmd->add_flag("--html", *html, "also write DIR/html/index.html with its plots and renders");
  cmd->add_flag("--plots", *plots, "also draw the plots into DIR/plots/ (needs gnuplot)");
  cmd->callback([=, &global, &exit_code] {
    run::ResultStore store(StoreIn(*dir), run::ResultStore::Mode::kReadOnly);
    const auto records = store.Records();
    const auto context = ContextOf(store);
    run::OutputRequest req;
    req.dir = *dir;
    req.formats = run::ParseFormats(*formats);
    req.group_by = *group_by;
    run::WriteOutputs(records, context, req, std::cout);
    reports::ResultPlotsRequest plot_request;
    plot_request.trajectories_dir = std::filesystem::path(*dir) / "trajectories";
    plot_request.learning_curves = LearningCurves(records, global.robots_dir);
    if (*plots) {
      const auto drawn =
          reports::PlotResults(records, plot_request, std::filesystem::path(*dir) / "plots");
      std::cout << "drew " << drawn.size() << " plots in " << *dir << "/plots\n";
    }
    if (*html) {
      reports::HtmlReportRequest h;
      h.results_dir = *dir;
      if (!group_by->empty()) h.groupings = {*group_by};
      h.run_provenance = store.RunProvenance();
      h.plot_request = plot_request;
      const auto page =
          reports::WriteHtmlReport(records, context, h, std::filesystem::path(*dir) / "html");
      std::cout << "wrote " << page.index.string() << " (" << page.plots.size() << " plots, "
                << page.renders.size() << " renders)\n";
    }
    exit_code = 0;
  });

  auto format = std::make_shared<std::string>("csv");
  auto output = std::make_shared<std::string>();
  auto* ex = app.add_subcommand("export", "Write a results folder's episode rows as CSV or JSONL");
  ex->add_option("dir", *dir, "results folder (holds results.sqlite)")->required();
  ex->add_option("--format", *format, "csv or jsonl")
      ->capture_default_str()
      ->check(CLI::IsMember({"csv", "jsonl"}));
  ex->add_option("-o,--output", *output, "file to write (default: standard output)");
  ex->callback([=, &exit_code] {
    run::ResultStore store(StoreIn(*dir), run::ResultStore::Mode::kReadOnly);
    std::ofstream file;
    if (!output->empty()) {
      file.open(*output, std::ios::binary);
      if (!file) throw std::runtime_error(*output + ": cannot write");
    }
    std::ostream& out = output->empty() ? std::cout : file;
    const auto records = store.Records();
    if (*format == "csv") {
      reports::CsvReporter csv(out, reports::CsvOptions{false});
      csv.Begin(ContextOf(store));
      csv.AddRecords(records);
      csv.End();
    } else {
      for (const auto& r : records) out << reports::ToJson(r).dump() << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace solobench::cli
