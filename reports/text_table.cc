#include "reports/text_table.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace solobench::reports {

namespace {

// Display width in code points, so that "±" or "µ" do not break the alignment.
size_t Width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string Pad(const std::string& s, size_t width, TextTable::Align align) {
  const std::string fill(width - std::min(width, Width(s)), ' ');
  return align == TextTable::Align::kLeft ? s + fill : fill + s;
}

}  // namespace

TextTable::TextTable(std::vector<std::string> header) : header_(std::move(header)) {
  align_.assign(header_.size(), Align::kRight);
  if (!align_.empty()) align_[0] = Align::kLeft;
}

void TextTable::SetAlign(size_t column, Align align) { align_.at(column) = align; }

void TextTable::AddRow(std::vector<std::string> cells) {
  if (cells.size() != header_.size())
    throw std::invalid_argument("TextTable: row has " + std::to_string(cells.size()) +
                                " cells, header has " + std::to_string(header_.size()));
  rows_.push_back(std::move(cells));
}

void TextTable::Print(std::ostream& out, bool markdown) const {
  std::vector<size_t> w(header_.size());
  for (size_t c = 0; c < header_.size(); ++c) {
    w[c] = Width(header_[c]);
    for (const auto& r : rows_) w[c] = std::max(w[c], Width(r[c]));
    if (markdown) w[c] = std::max<size_t>(w[c], 3);
  }
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t c = 0; c < cells.size(); ++c) {
      if (markdown)
        out << (c == 0 ? "| " : " | ");
      else if (c > 0)
        out << "  ";
      out << Pad(cells[c], w[c], align_[c]);
    }
    out << (markdown ? " |\n" : "\n");
  };
  line(header_);
  for (size_t c = 0; c < header_.size(); ++c) {
    if (markdown) {
      // a right-aligned column ends its rule with ':'
      out << "| " << std::string(w[c] - (align_[c] == Align::kRight), '-')
          << (align_[c] == Align::kRight ? ": " : " ");
    } else {
      out << (c > 0 ? "  " : "") << std::string(w[c], '-');
    }
  }
  out << (markdown ? "|\n" : "\n");
  for (const auto& r : rows_) line(r);
}

std::string Fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

}  // namespace solobench::reports
