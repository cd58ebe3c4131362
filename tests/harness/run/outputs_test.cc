// WriteOutputs: the files of a results folder, the paper tables a scenario declares, and the
// console table, narrow enough for a terminal.
#include "harness/run/outputs.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "reports/formats.h"
#include "tests/reports/fixtures.h"
#include "tests/temp_dir.h"

namespace solobench::run {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The widest line of `text`, in characters (UTF-8 continuation bytes do not count).
size_t WidestLine(const std::string& text) {
  size_t widest = 0, n = 0;
  for (unsigned char c : text) {
    if (c == '\n') {
      widest = std::max(widest, n);
      n = 0;
    } else if ((c & 0xC0) != 0x80) {
      ++n;
    }
  }
  return std::max(widest, n);
}

TEST(Formats, TheSchemaAllowsExactlyTheRegistryNames) {
  std::ifstream in(fs::path(SOLOBENCH_SOURCE_DIR) / "scenarios/schema/scenario.schema.json");
  const auto schema = nlohmann::json::parse(in);
  std::set<std::string> allowed;
  for (const auto& n : schema["properties"]["outputs"]["properties"]["formats"]["items"]["enum"])
    allowed.insert(n.get<std::string>());
  std::set<std::string> registry;
  for (const auto& f : reports::Formats()) {
    // each format is allowed by its name or its alias (the files spell tex "latex")
    EXPECT_TRUE(allowed.count(f.name) || allowed.count(f.alias)) << f.name;
    registry.insert(f.name);
    if (!f.alias.empty()) registry.insert(f.alias);
  }
  for (const auto& n : allowed) EXPECT_TRUE(registry.count(n)) << n << " is not a format";
}

TEST(Formats, AliasesAreCanonicalAndUnknownNamesListTheFormats) {
  EXPECT_EQ(reports::ParseFormats("md,,latex,junit"),
            (std::vector<std::string>{"md", "tex", "junit"}));
  try {
    reports::ParseFormats("md,pdf");
    FAIL() << "pdf was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "unknown format \"pdf\" (allowed: md, csv, json, tex, html, junit; latex is tex)");
  }
}

TEST(Outputs, WritesTheFilesAskedForAndAlwaysTheEpisodeRows) {
  const fs::path dir = solobench::testing::ProcessTempDir("solobench_outputs_") / "files";
  OutputRequest req;
  req.dir = dir;
  req.formats = {"md", "junit"};
  std::ostringstream console;
  const auto written =
      WriteOutputs(reports::fixtures::Records(), reports::fixtures::Context(), req, console);
  std::set<std::string> names;
  for (const auto& p : written) names.insert(p.filename().string());
  EXPECT_EQ(names,
            (std::set<std::string>{"report.md", "junit.xml", "episodes.csv", "episodes.jsonl"}));
  EXPECT_FALSE(fs::exists(dir / "report.csv"));
  // one JSON line per episode
  const std::string jsonl = Read(dir / "episodes.jsonl");
  EXPECT_EQ(std::count(jsonl.begin(), jsonl.end(), '\n'),
            static_cast<long>(reports::fixtures::Records().size()));
}

TEST(Outputs, PaperTablesComeFromTheScenariosThatDeclareThem) {
  const fs::path dir = solobench::testing::ProcessTempDir("solobench_outputs_") / "paper";
  OutputRequest req;
  req.dir = dir;
  req.formats = {"tex"};
  std::ostringstream console;
  reports::RunContext context = reports::fixtures::Context();
  WriteOutputs(reports::fixtures::Records(), context, req, console);
  EXPECT_FALSE(fs::exists(dir / "paper_tables.tex"));  // push_sweep declares no paper table
  context.scenarios[0].paper_table = "III";
  WriteOutputs(reports::fixtures::Records(), context, req, console);
  const std::string tex = Read(dir / "paper_tables.tex");
  EXPECT_NE(tex.find("0.5"), std::string::npos) << tex;
  EXPECT_NE(tex.find("solo9"), std::string::npos) << tex;
}

TEST(Outputs, TheConsoleTableFitsATerminalAndNamesTheSummaryMetrics) {
  const fs::path dir = solobench::testing::ProcessTempDir("solobench_outputs_") / "console";
  OutputRequest req;
  req.dir = dir;
  req.formats = {};
  reports::RunContext context = reports::fixtures::Context();
  context.scenarios[0].summary_metrics = {"forward_speed_error_m_s", "yaw_rate_error_rad_s"};
  std::vector<metrics::EpisodeRecord> records = reports::fixtures::Records();
  for (auto& r : records) {
    r.condition_label = r.condition_label + " friction=1.25 step=0.0275";  // a long sweep label
    r.metrics["forward_speed_error_m_s"] = 0.0123;
    r.metrics["yaw_rate_error_rad_s"] = 0.0456;
    r.metrics["turning_radius_m"] = 1.5;
  }
  std::ostringstream console;
  WriteOutputs(records, context, req, console);
  EXPECT_LE(WidestLine(console.str()), 120u) << console.str();
  EXPECT_NE(console.str().find("| forward_speed_error |"), std::string::npos);
  EXPECT_NE(console.str().find("forward_speed_error m/s (lower is better)"), std::string::npos);
  EXPECT_NE(console.str().find(" 0.0123 ± 0 |"), std::string::npos) << "three digits";
  EXPECT_EQ(console.str().find("turning_radius"), std::string::npos) << "not a summary metric";
  EXPECT_NE(console.str().find("95 % CI"), std::string::npos);
  // what every row shares is said once: the scenario, the variant and the gait
  EXPECT_NE(console.str().find("All rows: scenario push_sweep, variant default, gait trot, 6 "
                               "episodes."),
            std::string::npos);
}

TEST(Outputs, SummaryMetricsAreTheScenariosInOrderEachOnce) {
  reports::RunContext context;
  EXPECT_EQ(SummaryMetrics(context),
            (std::vector<std::string>{"forward_speed_error_m_s", "yaw_rate_error_rad_s"}));
  context.scenarios.resize(2);
  context.scenarios[0].summary_metrics = {"turning_radius_m", "survived"};
  context.scenarios[1].summary_metrics = {"survived", "cost_of_transport"};
  EXPECT_EQ(SummaryMetrics(context),
            (std::vector<std::string>{"turning_radius_m", "survived", "cost_of_transport"}));
}

}  // namespace
}  // namespace solobench::run
