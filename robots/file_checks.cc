#include "robots/file_checks.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

namespace solobench::robots::detail {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

std::string Pointer(const std::string& parent, const std::string& key) {
  std::string escaped;
  for (char c : key) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return parent + "/" + escaped;
}

std::string ReadText(const fs::path& path, std::string* error) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return *error = "no such file", "";
  if (fs::is_directory(path, ec)) return *error = "a directory", "";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (!(in && text << in.rdbuf())) return *error = std::strerror(errno), "";
  return text.str();
}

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

// Parses `text`, listing in `duplicates` the object keys that nlohmann would silently merge.
Json ParseListingDuplicates(const std::string& text, Names* duplicates) {
  struct Frame {
    std::string ptr;
    bool object;
    int index = -1;   // arrays: the element being read
    std::string key;  // objects: the member being read
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto element_ptr = [&stack] {  // where the next value of the innermost container goes
    if (stack.empty()) return std::string();
    Frame& f = stack.back();
    return Pointer(f.ptr, f.object ? f.key : std::to_string(++f.index));
  };
  using Event = Json::parse_event_t;
  return Json::parse(text, [&](int, Event event, Json& parsed) {
    if (event == Event::object_start || event == Event::array_start) {
      stack.push_back({element_ptr(), event == Event::object_start, -1, "", {}});
    } else if (event == Event::object_end || event == Event::array_end) {
      stack.pop_back();
    } else if (event == Event::value) {
      element_ptr();
    } else if (event == Event::key) {
      Frame& f = stack.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second) duplicates->push_back(Pointer(f.ptr, f.key));
    }
    return true;
  });
}

}  // namespace solobench::robots::detail
