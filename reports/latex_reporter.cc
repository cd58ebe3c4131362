#include "reports/latex_reporter.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>
#include <string_view>
#include <tuple>

#include "reports/paper_tables.h"
#include "reports/text_table.h"

namespace solobench::reports {

namespace {

constexpr const char* kMissing = "--";

std::string Pm(double mean, double std, int decimals) {
  if (!std::isfinite(mean)) return kMissing;
  if (!std::isfinite(std)) return "$" + FormatFixed(mean, decimals) + "$";
  return "$" + FormatFixed(mean, decimals) + " \\pm " + FormatFixed(std, decimals) + "$";
}

// survival with two decimals, as the paper prints it
std::string Survival(const AggregateRow* row) {
  return row ? Pm(row->survival_mean_pct, row->survival_std_pct, 2) : kMissing;
}

std::string Published(const std::optional<PublishedSurvival>& p) {
  return p ? Pm(p->mean_pct, p->std_pct, 2) : kMissing;
}

// a difference of means in percentage points; no ± since repeats are not paired across robots
std::string Increase(std::optional<double> base, std::optional<double> compared) {
  if (!base || !compared) return kMissing;
  char buf[32];
  std::snprintf(buf, sizeof buf, "$%+.2f$", *compared - *base);
  return buf;
}

std::optional<double> MeanOf(const AggregateRow* row) {
  if (row == nullptr) return std::nullopt;
  return row->survival_mean_pct;
}
std::optional<double> MeanOf(const std::optional<PublishedSurvival>& p) {
  if (!p) return std::nullopt;
  return p->mean_pct;
}

// preferred values that occur, in the preferred order, then the rest in the order seen
std::vector<std::string> Ordered(const std::vector<std::string>& seen,
                                 const std::vector<std::string>& preferred) {
  std::vector<std::string> out;
  for (const auto& p : preferred)
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) out.push_back(p);
  for (const auto& s : seen)
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  return out;
}

void Note(std::vector<std::string>& seen, const std::string& value) {
  if (std::find(seen.begin(), seen.end(), value) == seen.end()) seen.push_back(value);
}

std::string Mapped(const std::map<std::string, std::string>& names, const std::string& label) {
  const auto it = names.find(label);
  return it == names.end() ? label : it->second;
}

void Line(std::ostream& out, const std::vector<std::string>& cells) {
  out << "    ";
  for (size_t i = 0; i < cells.size(); ++i) out << (i ? " & " : "") << cells[i];
  out << " \\\\\n";
}

// "& & \multicolumn{2}{c}{solo8} ..." and its \cmidrules, for the "ours | paper" pairs
void PairedHeader(std::ostream& out, size_t leading, const std::vector<std::string>& groups) {
  std::vector<std::string> cells(leading);
  for (const auto& g : groups) cells.push_back("\\multicolumn{2}{c}{" + g + "}");
  Line(out, cells);
  out << "    ";
  for (size_t i = 0; i < groups.size(); ++i) {
    const size_t first = leading + 1 + 2 * i;
    out << (i ? " " : "") << "\\cmidrule(lr){" << first << "-" << first + 1 << "}";
  }
  out << "\n";
}

}  // namespace

std::string LatexEscape(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (text.compare(i, 2, "±") == 0) {
      out += "$\\pm$";
      ++i;  // "±" is two bytes in UTF-8
    } else if (c == '\\') {
      out += "\\textbackslash{}";
    } else if (c == '~') {
      out += "\\textasciitilde{}";
    } else if (c == '^') {
      out += "\\textasciicircum{}";
    } else if (std::string_view("&%$#_{}").find(c) != std::string_view::npos) {
      out += std::string("\\") + c;
    } else {
      out += c;
    }
  }
  return out;
}

std::optional<double> LastNumber(const std::string& label) {
  std::optional<double> last;
  for (size_t i = 0; i < label.size();) {
    if (!std::isdigit(static_cast<unsigned char>(label[i]))) {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < label.size() && (std::isdigit(static_cast<unsigned char>(label[i])) ||
                                (label[i] == '.' && i + 1 < label.size() &&
                                 std::isdigit(static_cast<unsigned char>(label[i + 1])))))
      ++i;
    double value = 0;
    std::from_chars(label.data() + start, label.data() + i, value);
    last = value;
  }
  return last;
}

void LatexReporter::OnBegin(const RunContext& c) {
  // provenance as comments: invisible in the paper, there for whoever opens the .tex
  auto flat = [](std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
  };
  out_ << "% solobench " << c.solobench_version << ", commit " << c.git_commit
       << (c.git_dirty ? " (dirty)" : "") << ", " << c.build_type << ", " << c.compiler << "\n"
       << "% host " << c.host << ", started " << c.start_time_utc << ", schema " << c.schema_version
       << "\n";
  if (!c.command_line.empty()) out_ << "% command: " << flat(c.command_line) << "\n";
  out_ << "% tables need \\usepackage{booktabs}\n\n";
}

void LatexReporter::Open(const std::string& columns, const std::string& caption,
                         const std::string& label) {
  out_ << "\\begin{table}[t]\n  \\centering\n  \\caption{" << LatexEscape(caption) << "}\n";
  if (!label.empty()) out_ << "  \\label{" << label << "}\n";
  out_ << "  \\begin{tabular}{" << columns << "}\n    \\toprule\n";
}

void LatexReporter::Close() { out_ << "    \\bottomrule\n  \\end{tabular}\n\\end{table}\n\n"; }

void LatexReporter::OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) {
  if (rows.empty()) {
    out_ << "% " << LatexEscape(title) << ": no episodes\n\n";
    return;
  }
  const auto columns = GroupColumns(rows);
  const size_t metrics = metrics_ ? rows.front().metrics.size() : 0;
  Open(std::string(columns.size(), 'l') + "r" + std::string(1 + metrics, 'c'), title, "");
  std::vector<std::string> header;
  for (const auto& c : columns) header.push_back(LatexEscape(c));
  header.push_back("episodes");
  header.push_back("survival (\\%)");
  for (size_t m = 0; m < metrics; ++m) {
    const auto& info = rows.front().metrics[m].info;
    header.push_back(
        LatexEscape(info.unit.empty() ? info.name : info.name + " (" + info.unit + ")"));
  }
  Line(out_, header);
  out_ << "    \\midrule\n";
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (const auto& key : row.keys) cells.push_back(LatexEscape(key.second));
    cells.push_back(std::to_string(row.episodes));
    cells.push_back(Survival(&row));
    for (size_t m = 0; m < metrics; ++m) {
      const auto& s = row.metrics[m];
      cells.push_back(s.count == 0 ? kMissing : Pm(s.mean, s.std, DisplayDecimals(s.mean, s.std)));
    }
    Line(out_, cells);
  }
  Close();
}

void LatexReporter::AddTableII(const std::vector<AggregateRow>& rows, const TableIILayout& l) {
  RequireOpen("AddTableII");
  // (terrain, gait, robot) -> row; robots other than the two compared are not in this table
  std::map<std::tuple<std::string, std::string, std::string>, const AggregateRow*> cells;
  std::vector<std::string> terrains, gaits;
  for (const auto& row : rows) {
    const std::string robot = row.Key(l.robot_column);
    if (robot != l.base_robot && robot != l.compared_robot) continue;
    const std::string terrain = Mapped(l.terrain_names, row.Key(l.terrain_column));
    const std::string gait = row.Key(l.gait_column);
    if (!cells.emplace(std::make_tuple(terrain, gait, robot), &row).second)
      throw std::invalid_argument("AddTableII: two rows for terrain '" + terrain + "', gait '" +
                                  gait + "', robot '" + robot +
                                  "'; group by exactly the layout's columns");
    Note(terrains, terrain);
    Note(gaits, gait);
  }
  auto find = [&](const std::string& t, const std::string& g, const std::string& r) {
    const auto it = cells.find({t, g, r});
    return it == cells.end() ? nullptr : it->second;
  };

  const std::vector<std::string> robots = {l.base_robot, l.compared_robot};
  Open(l.with_published ? "llcccccc" : "llccc", l.caption, l.label);
  if (l.with_published) {
    PairedHeader(out_, 2, {LatexEscape(robots[0]), LatexEscape(robots[1]), "increase (pp)"});
    Line(out_, {"terrain", "gait", "ours", "paper", "ours", "paper", "ours", "paper"});
  } else {
    Line(out_,
         {"terrain", "gait", LatexEscape(robots[0]), LatexEscape(robots[1]), "increase (pp)"});
  }
  const auto terrain_list = Ordered(terrains, l.terrain_order);
  const auto gait_list = Ordered(gaits, l.gait_order);
  for (const auto& terrain : terrain_list) {
    out_ << "    \\midrule\n";
    bool first = true;  // the terrain is named once, on the first line of its block
    for (const auto& gait : gait_list) {
      const AggregateRow* base = find(terrain, gait, robots[0]);
      const AggregateRow* compared = find(terrain, gait, robots[1]);
      if (!base && !compared) continue;
      std::vector<std::string> line = {first ? LatexEscape(terrain) : "", LatexEscape(gait)};
      first = false;
      const auto paper_base = FindPaperTableII(terrain, gait, robots[0]);
      const auto paper_compared = FindPaperTableII(terrain, gait, robots[1]);
      line.push_back(Survival(base));
      if (l.with_published) line.push_back(Published(paper_base));
      line.push_back(Survival(compared));
      if (l.with_published) line.push_back(Published(paper_compared));
      line.push_back(Increase(MeanOf(base), MeanOf(compared)));
      if (l.with_published) line.push_back(Increase(MeanOf(paper_base), MeanOf(paper_compared)));
      Line(out_, line);
    }
  }
  Close();
}

void LatexReporter::AddTableIII(const std::vector<AggregateRow>& rows, const TableIIILayout& l) {
  RequireOpen("AddTableIII");
  std::map<std::pair<std::string, double>, const AggregateRow*> cells;
  std::vector<std::string> labels;
  std::set<double> pushes;
  for (const auto& row : rows) {
    std::string label;
    for (const auto& column : l.row_columns) {
      const std::string& value = row.Key(column);
      if (value.empty() ||
          std::find(l.omit_values.begin(), l.omit_values.end(), value) != l.omit_values.end())
        continue;
      label += (label.empty() ? "" : " ") + value;
    }
    label = Mapped(l.row_names, label);
    const std::string& push_label = row.Key(l.push_column);
    const auto push = LastNumber(push_label);
    if (!push)
      throw std::invalid_argument("AddTableIII: no push magnitude in " + l.push_column + " '" +
                                  push_label + "'");
    if (!cells.emplace(std::make_pair(label, *push), &row).second)
      throw std::invalid_argument("AddTableIII: two rows for '" + label + "' at push " +
                                  push_label + "; group by exactly the layout's columns");
    Note(labels, label);
    pushes.insert(*push);
  }

  std::vector<std::string> push_names;
  // "push 1.0" as the paper writes it, "push 0.75" where more digits are needed
  for (double p : pushes)
    push_names.push_back("push " + Fmt(p == std::floor(p) ? "%.1f" : "%g", p));
  Open("l" + std::string(pushes.size() * (l.with_published ? 2 : 1), 'c'), l.caption, l.label);
  std::vector<std::string> header = {"robot"};
  if (l.with_published) {
    PairedHeader(out_, 1, push_names);
    for (size_t i = 0; i < pushes.size(); ++i) header.insert(header.end(), {"ours", "paper"});
  } else {
    header.insert(header.end(), push_names.begin(), push_names.end());
  }
  Line(out_, header);
  out_ << "    \\midrule\n";
  for (const auto& label : labels) {
    std::vector<std::string> line = {LatexEscape(label)};
    for (double p : pushes) {
      const auto it = cells.find({label, p});
      line.push_back(Survival(it == cells.end() ? nullptr : it->second));
      if (l.with_published) line.push_back(Published(FindPaperTableIII(label, p)));
    }
    Line(out_, line);
  }
  Close();
}

}  // namespace solobench::reports
