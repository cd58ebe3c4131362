// `solobench report DIR` regenerates a results folder's reports from its store;
// `solobench export DIR` writes its episode rows as CSV or JSONL.
// `report DIR --plots` also draws DIR/plots/ (gnuplot); `--html` writes DIR/html/index.html with
// its plots, renders and failed-episode gallery.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>

#include "harness/cli/cli.h"
#include "harness/core/output_file.h"
#include "harness/run/outputs.h"
#include "harness/run/result_store.h"
#include "reports/csv_reporter.h"
#include "reports/formats.h"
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
  const auto runs = store.RunProvenance();
  if (runs.empty()) return {};
  return reports::ContextFromJson(nlohmann::json::parse(runs.back(), nullptr, false));
}

}  // namespace

void AddReportCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto formats = std::make_shared<std::string>("md,csv,json");
  auto group_by = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("report", "Regenerate the reports of a results folder");
  cmd->add_option("dir", *dir, "results folder (holds results.sqlite)")->required();
  cmd->add_option("--format", *formats, "comma-separated: md,csv,json,tex,html,junit")
      ->capture_default_str();
  cmd->add_option("--group-by", *group_by,
                  "record columns (scenario, robot, variant, gait, policy, condition_label, "
                  "condition.KEY, ...)");
  auto html = std::make_shared<bool>(false);
  auto plots = std::make_shared<bool>(false);
  cmd->add_flag("--html", *html,
                "also write DIR/html/index.html with its plots and renders (as --format html)");
  cmd->add_flag("--plots", *plots, "also draw the plots into DIR/plots/ (needs gnuplot)");
  cmd->callback([=, &global, &exit_code] {
    run::ResultStore store(StoreIn(*dir), run::ResultStore::Mode::kReadOnly);
    const auto records = store.Records();
    const auto context = ContextOf(store);
    run::OutputRequest req;
    req.dir = *dir;
    req.formats = reports::ParseFormats(*formats);
    if (*html && std::find(req.formats.begin(), req.formats.end(), "html") == req.formats.end())
      req.formats.push_back("html");
    req.group_by = *group_by;
    req.run_provenance = store.RunProvenance();
    req.robots_dir = global.robots_dir;
    req.planned_episodes = store.PlannedJobs();
    const auto written = run::WriteOutputs(records, context, req, std::cout);
    if (*plots) {
      reports::ResultPlotsRequest plot_request;
      plot_request.trajectories_dir = std::filesystem::path(*dir) / "trajectories";
      plot_request.learning_curves = run::LearningCurves(records, global.robots_dir);
      const auto drawn =
          reports::PlotResults(records, plot_request, std::filesystem::path(*dir) / "plots");
      std::cout << "drew " << drawn.size() << " plots in " << *dir << "/plots\n";
    }
    std::cout << "wrote";
    for (const auto& p : written) std::cout << " " << p.lexically_relative(*dir).string();
    std::cout << " in " << *dir << "\n";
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
    // a file is written whole or not at all; standard output streams
    std::optional<core::OutputFile> file;
    if (!output->empty()) file.emplace(*output);
    std::ostream& out = file ? file->stream() : std::cout;
    const auto records = store.Records();
    if (*format == "csv") {
      reports::CsvReporter csv(out, reports::CsvOptions{false});
      csv.Begin(ContextOf(store));
      csv.AddRecords(records);
      csv.End();
    } else {
      for (const auto& r : records) out << reports::ToJson(r).dump() << "\n";
    }
    if (file) file->Commit();
    exit_code = 0;
  });
}

}  // namespace solobench::cli
