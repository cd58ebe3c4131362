// `solobench report DIR` regenerates a results folder's reports from its store;
// `solobench export DIR` writes its episode rows as CSV or JSONL.
#include <fstream>
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/run/outputs.h"
#include "harness/run/result_store.h"
#include "reports/csv_reporter.h"
#include "reports/json_reporter.h"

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

}  // namespace

void AddReportCommand(CLI::App& app, const GlobalOptions&, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto formats = std::make_shared<std::string>("md,csv,json");
  auto group_by = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("report", "Regenerate the reports of a results folder");
  cmd->add_option("dir", *dir, "results folder (holds results.sqlite)")->required();
  cmd->add_option("--format", *formats, "comma-separated: md,csv,json,tex")->capture_default_str();
  cmd->add_option("--group-by", *group_by,
                  "record columns (scenario, robot, variant, gait, policy, condition_label, "
                  "condition.KEY, ...)");
  cmd->callback([=, &exit_code] {
    run::ResultStore store(StoreIn(*dir), run::ResultStore::Mode::kReadOnly);
    run::OutputRequest req;
    req.dir = *dir;
    req.formats = run::ParseFormats(*formats);
    req.group_by = *group_by;
    run::WriteOutputs(store.Records(), ContextOf(store), req, std::cout);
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
