#include "reports/formats.h"

#include <sstream>
#include <stdexcept>

namespace solobench::reports {

const std::vector<FormatInfo>& Formats() {
  static const std::vector<FormatInfo> formats = {
      {"md", "", "report.md"},         {"csv", "", "report.csv"},
      {"json", "", "report.json"},     {"tex", "latex", "report.tex, paper_tables.tex"},
      {"html", "", "html/index.html"}, {"junit", "", "junit.xml"},
  };
  return formats;
}

std::string CanonicalFormat(const std::string& name) {
  std::string allowed;
  for (const FormatInfo& f : Formats()) {
    if (name == f.name || (!f.alias.empty() && name == f.alias)) return f.name;
    allowed += (allowed.empty() ? "" : ", ") + f.name;
  }
  throw std::invalid_argument("unknown format \"" + name + "\" (allowed: " + allowed +
                              "; latex is tex)");
}

std::vector<std::string> ParseFormats(const std::string& comma_separated) {
  std::vector<std::string> out;
  std::stringstream in(comma_separated);
  for (std::string f; std::getline(in, f, ',');)
    if (!f.empty()) out.push_back(CanonicalFormat(f));
  return out;
}

}  // namespace solobench::reports
