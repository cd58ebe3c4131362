// `solobench check SUITE… --baseline FILE`: CI regression runs. Runs the suite (or reads a
// results folder with --results), compares each group with the baseline under each metric's
// tolerance and test (reports/regression.h), prints the comparison worst first and writes
// JUnit XML and a Markdown summary on request. Exit 0 when everything holds, 1 on a regression
// (or on episodes that ended in error), 2 on bad input: no baseline, a scenario whose protocol
// changed, a baseline group the suite no longer has. --update-baseline writes the baseline.
#include <chrono>
#include <ctime>
#include <iostream>
#include <set>

#include "harness/cli/cli.h"
#include "harness/cli/run_scenarios.h"
#include "harness/core/output_file.h"
#include "harness/run/expand.h"
#include "harness/run/plan.h"
#include "harness/run/result_store.h"
#include "reports/provenance.h"
#include "reports/regression.h"

namespace solobench::cli {

namespace {

namespace fs = std::filesystem;

struct CheckOptions {
  RunCliOptions run;
  std::string baseline, junit, md, results;
  bool update = false;
};

// A scenario's protocol: everything that decides its episodes but the seed, so that a rerun
// with `--set seed=N` is the same protocol drawn again, and any other change is not.
std::string ProtocolHash(scenario::ScenarioSpec spec) {
  spec.seed = 0;
  return run::ScenarioHash(spec);
}

std::string Today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&now));
  return buf;
}

std::vector<metrics::MetricInfo> CheckedMetrics(
    const std::map<std::string, reports::MetricCheck>& c) {
  std::vector<metrics::MetricInfo> out;
  for (const auto& info : metrics::MetricCatalog())
    if (c.count(info.name)) out.push_back(info);
  return out;
}

int Check(const CheckOptions& o, const GlobalOptions& global,
          const std::vector<std::string>& argv) {
  run::PlanOptions plan_options;
  plan_options.sets = o.run.sets;
  plan_options.robots_dir = global.robots_dir;
  plan_options.expand.episodes_override = o.run.episodes;
  const run::Plan plan = run::MakePlan({o.run.files.begin(), o.run.files.end()}, plan_options);
  run::ThrowIfProblems(plan);
  std::map<std::string, std::string> protocols;
  for (const auto& s : plan.scenarios) protocols[s.loaded.spec.name] = ProtocolHash(s.loaded.spec);

  reports::Baseline baseline;
  const bool have_baseline = fs::exists(o.baseline);
  if (!o.update || have_baseline) baseline = reports::LoadBaseline(o.baseline);
  if (!o.update) {
    std::vector<std::string> problems;
    for (const auto& [name, hash] : protocols) {
      const auto it = baseline.scenarios.find(name);
      if (it == baseline.scenarios.end()) {
        problems.push_back(o.baseline + ": /scenarios: expected scenario \"" + name +
                           "\" of the suite, got none");
      } else if (it->second != hash) {
        problems.push_back(o.baseline + ": /scenarios/" + name +
                           ": expected the suite's protocol " + hash + ", got " + it->second +
                           " (the scenario changed since the baseline: --update-baseline)");
      }
    }
    for (const auto& [name, hash] : baseline.scenarios)
      if (!protocols.count(name))
        problems.push_back(o.baseline + ": /scenarios/" + name +
                           ": expected a scenario of the suite, got one the suite no longer has");
    if (!problems.empty()) {
      std::string all;
      for (const auto& p : problems) all += (all.empty() ? "" : "\n") + p;
      throw std::invalid_argument(all);
    }
  }

  // the records: a fresh run, or a folder already run
  std::vector<metrics::EpisodeRecord> records;
  int run_code = kExitOk;
  if (!o.results.empty()) {
    const fs::path db = fs::path(o.results) / "results.sqlite";
    if (!fs::exists(db))
      throw std::invalid_argument(o.results + ": expected a results folder, got no results.sqlite");
    run::ResultStore store(db);
    for (auto& r : store.Records())
      if (protocols.count(r.scenario)) records.push_back(std::move(r));
  } else {
    RunCliOptions ro = o.run;
    if (ro.out.empty()) ro.out = "results/check";
    ro.quiet_tables = true;
    RunOutcome outcome;
    run_code = RunScenarios(ro, global, argv, &outcome);
    records = std::move(outcome.records);
    if (run_code == kExitInterrupted) return run_code;
  }

  reports::AggregateOptions ao;
  ao.group_by = {"scenario", "robot", "variant", "gait", "condition_label"};
  const auto& checks = o.update && !have_baseline ? reports::DefaultChecks() : baseline.checks;
  ao.metrics = CheckedMetrics(checks);
  const std::vector<reports::AggregateRow> rows = reports::GroupBy(records, ao);

  if (o.update) {
    reports::Baseline fresh = reports::BaselineFromRows(rows, checks);
    for (const auto& g : baseline.groups) {  // per-group tolerances stay
      for (auto& f : fresh.groups)
        if (f.key == g.key) f.checks = g.checks;
    }
    const reports::RunContext ctx = reports::CollectProvenance(SOLOBENCH_SOURCE_DIR, argv);
    fresh.commit = ctx.git_commit + (ctx.git_dirty ? "-dirty" : "");
    fresh.date = Today();
    fresh.command = ctx.command_line;
    fresh.scenarios = protocols;
    core::OutputFile out(o.baseline);
    out.stream() << reports::BaselineText(fresh);
    out.Commit();
    std::cout << "wrote " << o.baseline << ": " << fresh.groups.size() << " groups, "
              << fresh.episodes_per_group << " episodes per group\n";
    return run_code;
  }

  const reports::CheckSummary summary = reports::CompareWithBaseline(rows, baseline);
  reports::WriteCheckMarkdown(summary, baseline, std::cout);
  if (!o.md.empty()) {
    core::OutputFile md(o.md);
    reports::WriteCheckMarkdown(summary, baseline, md.stream());
    md.Commit();
  }
  if (!o.junit.empty()) {
    core::OutputFile junit(o.junit);
    std::string suite;
    for (const auto& [name, hash] : protocols) suite += (suite.empty() ? "" : " ") + name;
    reports::WriteCheckJUnit(summary, suite, junit.stream());
    junit.Commit();
  }
  for (const auto& r : summary.results)
    if (r.verdict == reports::Verdict::kRegressed) std::cerr << "regression: " << r.message << "\n";
  if (summary.regressions > 0) {
    std::cerr << "solobench check: " << summary.regressions << " regression"
              << (summary.regressions > 1 ? "s" : "") << " against " << o.baseline << "\n";
    return kExitFailed;
  }
  return run_code;
}

}  // namespace

void AddCheckCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand(
      "check", "Compare a suite's results with a baseline: exit 1 on a regression (CI)");
  cmd->add_option("files", o->run.files, "scenario files of the suite")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", o->baseline, "the baseline file (written by --update-baseline)")
      ->required();
  cmd->add_option("--junit", o->junit, "write JUnit XML: one test case per group and metric");
  cmd->add_option("--md", o->md, "write a Markdown summary, worst first");
  cmd->add_option("--results", o->results, "compare this results folder instead of running");
  cmd->add_flag("--update-baseline", o->update, "write the baseline from this run instead");
  cmd->add_option("-o,--out", o->run.out, "results folder of the run (default: results/check)");
  cmd->add_option("-j,--jobs", o->run.threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", o->run.sets, "override a field: PATH=VALUE (e.g. seed=2)");
  cmd->add_option("--episodes", o->run.episodes, "episodes per repeat instead of the suite's")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", o->run.resume, "continue the run in --out");
  cmd->callback([o, &global, &exit_code, cmd] {
    std::vector<std::string> argv = {"solobench", "check"};
    for (const auto& a : cmd->remaining()) argv.push_back(a);
    for (const auto& f : o->run.files) argv.push_back(f);
    for (const auto& s : o->run.sets) argv.push_back("--set=" + s);
    argv.push_back("--baseline=" + o->baseline);
    if (!o->results.empty()) argv.push_back("--results=" + o->results);
    if (!o->run.out.empty()) argv.push_back("--out=" + o->run.out);
    if (o->run.episodes) argv.push_back("--episodes=" + std::to_string(o->run.episodes));
    if (o->update) argv.push_back("--update-baseline");
    exit_code = Check(*o, global, argv);
  });
}

}  // namespace solobench::cli
