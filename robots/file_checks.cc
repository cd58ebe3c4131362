#include "robots/file_checks.h"

#include <regex>

namespace solobench::robots::detail {

namespace fs = std::filesystem;

UrdfNames ScanUrdf(const fs::path& path, const std::string& text) {
  static const std::regex kAttribute(R"re((\w+)\s*=\s*"([^"]*)")re");
  UrdfNames names{path.filename().string(), {}, {}};
  for (size_t pos = text.find('<'); pos != std::string::npos; pos = text.find('<', pos + 1)) {
    if (text.compare(pos, 4, "<!--") == 0 && (pos = text.find("-->", pos)) == std::string::npos) {
      break;
    }
    const bool link = text.compare(pos, 6, "<link ") == 0;
    if (!link && text.compare(pos, 7, "<joint ") != 0) continue;
    const std::string tag = text.substr(pos, text.find('>', pos) - pos);
    std::map<std::string, std::string> attributes;
    for (std::sregex_iterator it(tag.begin(), tag.end(), kAttribute), end; it != end; ++it) {
      attributes[(*it)[1]] = (*it)[2];
    }
    if (link) names.links.insert(attributes["name"]);
    if (!link) names.joint_types[attributes["name"]] = attributes["type"];
  }
  return names;
}

}  // namespace solobench::robots::detail
