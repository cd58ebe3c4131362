// TextTable: aligned plain-text or Markdown tables for terminal output.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace solobench::reports {

class TextTable {
 public:
  enum class Align { kLeft, kRight };
  explicit TextTable(std::vector<std::string> header);
  // Per-column alignment; default: left for the first column, right for the rest.
  void SetAlign(size_t column, Align align);
  void AddRow(std::vector<std::string> cells);  // throws if the cell count differs
  // Plain: columns padded, a dashed rule under the header. Markdown: a GitHub pipe table.
  void Print(std::ostream& out, bool markdown = false) const;
  size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::vector<Align> align_;
  std::vector<std::vector<std::string>> rows_;
};

// printf-style formatting of one number, for table cells.
std::string Fmt(const char* format, double value);

}  // namespace solobench::reports
