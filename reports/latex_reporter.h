// LatexReporter: booktabs tables to \input into a paper (needs \usepackage{booktabs}).
//
// Add() writes a generic table: group columns, episodes, survival mean ± std over repeats, and
// each metric's mean ± std. AddTableII / AddTableIII write the paper's own layouts, optionally
// with the published numbers beside ours. Which group column holds the terrain, the gait, the
// robot or the push is part of the layout, not read from scenario names, because scenarios are
// named by whoever writes them.
#pragma once

#include <map>
#include <optional>
#include <ostream>

#include "reports/reporter.h"

namespace solobench::reports {

// Table II: rows terrain × gait; columns the base robot, the compared robot, and the increase
// (compared − base) in percentage points.
struct TableIILayout {
  std::string terrain_column = "scenario";  // group column holding the terrain label
  std::string gait_column = "gait";
  std::string robot_column = "robot";
  std::string base_robot = "solo8";
  std::string compared_robot = "solo9";
  // Terrain label -> the name to print and to look the paper up by ("uneven ground",
  // "irregular steps"). Several labels may map to one terrain; unlisted labels stay as they are.
  std::map<std::string, std::string> terrain_names;
  std::vector<std::string> terrain_order;                           // first, in this order
  std::vector<std::string> gait_order = {"leap", "crawl", "trot"};  // the paper's order
  bool with_published = false;  // an "ours | paper" pair under each column
  std::string caption = "Survival after 15 s (%) on rough terrain, mean ± std over repeats";
  std::string label = "tab:survival-terrain";
};

// Table III: rows robot/variant; columns one per push magnitude, ascending.
struct TableIIILayout {
  std::vector<std::string> row_columns = {"robot", "variant"};  // joined by spaces
  std::vector<std::string> omit_values = {"default"};           // "solo9 default" prints as "solo9"
  // Group column holding the push; its last number is the magnitude in m/s ("push=0.7").
  std::string push_column = "condition_label";
  std::map<std::string, std::string> row_names;  // row label -> printed / paper name
  bool with_published = false;
  std::string caption = "Survival after 15 s (%) under pushes, mean ± std over repeats";
  std::string label = "tab:survival-push";
};

class LatexReporter : public Reporter {
 public:
  explicit LatexReporter(std::ostream& out, bool metrics = true) : out_(out), metrics_(metrics) {}

  // Rows from a GroupBy whose group_by includes the layout's columns; each (terrain, gait,
  // robot) may appear once. Throws std::invalid_argument naming a missing column or duplicate.
  void AddTableII(const std::vector<AggregateRow>& rows, const TableIILayout& layout);
  void AddTableIII(const std::vector<AggregateRow>& rows, const TableIIILayout& layout);

 protected:
  void OnBegin(const RunContext& context) override;
  void OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) override;

 private:
  void Open(const std::string& columns, const std::string& caption, const std::string& label);
  void Close();

  std::ostream& out_;
  bool metrics_;
};

// Text safe in LaTeX: \ & % $ # _ { } ~ ^ escaped; "±" becomes $\pm$.
std::string LatexEscape(const std::string& text);
// The last decimal number in a label: "push=0.7" -> 0.7, "push 1 m/s" -> 1; nullopt if none.
std::optional<double> LastNumber(const std::string& label);

}  // namespace solobench::reports
