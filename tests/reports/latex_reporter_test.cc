#include "reports/latex_reporter.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/reports/fixtures.h"
#include "tests/reports/golden.h"

namespace solobench::reports {
namespace {

metrics::EpisodeRecord Episode(const std::string& robot, const std::string& variant, int repeat,
                               int episode, bool survived) {
  metrics::EpisodeRecord r;
  r.robot = robot;
  r.variant = variant;
  r.repeat = repeat;
  r.episode = episode;
  r.status = survived ? core::EpisodeStatus::kSurvived : core::EpisodeStatus::kFell;
  return r;
}

// Terrain scenarios x gaits x robots, 2 repeats of 4 episodes; survivors per repeat vary with
// the cell so that every number differs. solo8 crawl on irregular steps did not run.
std::vector<AggregateRow> TerrainRows() {
  std::vector<metrics::EpisodeRecord> records;
  int cell = 0;
  for (const std::string terrain : {"uneven_ground", "irregular_steps"})
    for (const std::string gait : {"trot", "leap", "crawl"})
      for (const std::string robot : {"solo8", "solo9"}) {
        ++cell;
        if (terrain == "irregular_steps" && gait == "crawl" && robot == "solo8") continue;
        for (int rep = 0; rep < 2; ++rep)
          for (int e = 0; e < 4; ++e) {
            auto r = Episode(robot, "default", rep, e, e < 1 + (cell + rep) % 4);
            r.scenario = terrain;
            r.gait = gait;
            records.push_back(r);
          }
      }
  AggregateOptions options;
  options.group_by = {"scenario", "gait", "robot"};
  return GroupBy(records, options);
}

std::vector<AggregateRow> PushRows() {
  std::vector<metrics::EpisodeRecord> records;
  const std::pair<std::string, std::string> rows[] = {
      {"solo8", "default"}, {"solo9", "default"}, {"solo9", "fixed"}, {"solo9", "free"}};
  int cell = 0;
  for (const auto& [robot, variant] : rows)
    for (const std::string push : {"push=1.0", "push=0.5", "push=0.7"}) {
      ++cell;
      for (int rep = 0; rep < 2; ++rep)
        for (int e = 0; e < 4; ++e) {
          auto r = Episode(robot, variant, rep, e, variant != "free" && e < 1 + (cell + rep) % 4);
          r.condition_label = push;
          records.push_back(r);
        }
    }
  AggregateOptions options;
  options.group_by = {"robot", "variant", "condition_label"};
  return GroupBy(records, options);
}

TableIILayout TerrainLayout() {
  TableIILayout layout;
  layout.terrain_column = "scenario";
  layout.terrain_names = {{"uneven_ground", "uneven ground"},
                          {"irregular_steps", "irregular steps"}};
  layout.terrain_order = {"uneven ground", "irregular steps"};
  return layout;
}

TEST(LatexReporter, GenericTableMatchesGolden) {
  std::ostringstream out;
  LatexReporter reporter(out);
  reporter.Begin(fixtures::Context());
  reporter.Add(fixtures::ByRobotAndPush(), "Pushes: 50% & 100%");
  reporter.End();
  EXPECT_TRUE(golden::MatchesGolden(out.str(), "generic.tex"));
}

TEST(LatexReporter, PaperTablesWithPublishedMatchGolden) {
  std::ostringstream out;
  LatexReporter reporter(out);
  reporter.Begin(fixtures::Context());
  TableIILayout terrain = TerrainLayout();
  terrain.with_published = true;
  reporter.AddTableII(TerrainRows(), terrain);
  TableIIILayout push;
  push.with_published = true;
  reporter.AddTableIII(PushRows(), push);
  reporter.End();
  EXPECT_TRUE(golden::MatchesGolden(out.str(), "paper_tables.tex"));
}

TEST(LatexReporter, TableIIIWithoutPublished) {
  std::ostringstream out;
  LatexReporter reporter(out);
  reporter.Begin({});
  reporter.AddTableIII(PushRows(), {});
  reporter.End();
  const std::string text = out.str();
  EXPECT_NE(text.find("\\begin{tabular}{lccc}"), std::string::npos) << text;
  EXPECT_NE(text.find("robot & push 0.5 & push 0.7 & push 1.0 \\\\"), std::string::npos) << text;
  EXPECT_NE(text.find("solo9 free & $0.00 \\pm 0.00$"), std::string::npos) << text;
  EXPECT_EQ(text.find("paper"), std::string::npos);
}

TEST(LatexReporter, LayoutColumnsAreChecked) {
  std::ostringstream out;
  LatexReporter reporter(out);
  EXPECT_THROW(reporter.AddTableII(TerrainRows(), TerrainLayout()), std::logic_error);  // no Begin
  reporter.Begin({});
  TableIILayout wrong = TerrainLayout();
  wrong.terrain_column = "condition_label";  // not a group column of these rows
  EXPECT_THROW(reporter.AddTableII(TerrainRows(), wrong), std::invalid_argument);
  TableIILayout merged = TerrainLayout();
  merged.terrain_names = {{"uneven_ground", "ground"}, {"irregular_steps", "ground"}};
  EXPECT_THROW(reporter.AddTableII(TerrainRows(), merged), std::invalid_argument);  // duplicates
  TableIIILayout no_number;
  no_number.push_column = "variant";  // "default" holds no push magnitude
  EXPECT_THROW(reporter.AddTableIII(PushRows(), no_number), std::invalid_argument);
  TableIIILayout same_push;
  same_push.push_column = "robot";  // every solo9 row reads push 9: duplicates
  EXPECT_THROW(reporter.AddTableIII(PushRows(), same_push), std::invalid_argument);
}

TEST(LatexReporter, Escaping) {
  EXPECT_EQ(LatexEscape("solo9_fixed 50% R&D"), "solo9\\_fixed 50\\% R\\&D");
  EXPECT_EQ(LatexEscape("a\\b {x} #1 $ ~ ^"),
            "a\\textbackslash{}b \\{x\\} \\#1 \\$ \\textasciitilde{} \\textasciicircum{}");
  EXPECT_EQ(LatexEscape("90 ± 10"), "90 $\\pm$ 10");
  auto records = fixtures::Records();
  for (auto& r : records) r.variant = "solo9_fixed";
  AggregateOptions options;
  options.group_by = {"variant"};
  std::ostringstream out;
  LatexReporter reporter(out, /*metrics=*/false);
  reporter.Begin({});
  reporter.Add(GroupBy(records, options), "100% & more");
  reporter.End();
  EXPECT_NE(out.str().find("solo9\\_fixed & 24 &"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("\\caption{100\\% \\& more}"), std::string::npos) << out.str();
}

TEST(LatexReporter, LastNumber) {
  EXPECT_EQ(LastNumber("push=0.7"), 0.7);
  EXPECT_EQ(LastNumber("push 1 m/s"), 1.0);
  EXPECT_EQ(LastNumber("x2 y3.25"), 3.25);
  EXPECT_FALSE(LastNumber("none"));
}

}  // namespace
}  // namespace solobench::reports
