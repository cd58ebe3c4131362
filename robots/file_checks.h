// Text-level helpers of the robot.json loader: reading files, scanning a URDF's names without
// a URDF parser, and a JSON parse that reports duplicate keys (nlohmann merges them silently).
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace solobench::robots::detail {

// A JSON pointer (RFC 6901) for `key` under `parent`, escaping "~" and "/".
std::string Pointer(const std::string& parent, const std::string& key);

// The whole file; on failure returns "" and sets *error ("no such file", "a directory", ...).
std::string ReadText(const std::filesystem::path& path, std::string* error);

// Names in a URDF, from its <link> and <joint> tags (comments skipped): enough to catch a
// misspelt name without linking a URDF parser into this library.
struct UrdfNames {
  std::string file_name;
  std::set<std::string> links;
  std::map<std::string, std::string> joint_types;
};
UrdfNames ScanUrdf(const std::filesystem::path& path, const std::string& text);

// Parses `text` (throws nlohmann's parse_error), listing in `duplicates` the JSON pointers of
// object keys that appear twice.
nlohmann::ordered_json ParseListingDuplicates(const std::string& text,
                                              std::vector<std::string>* duplicates);

}  // namespace solobench::robots::detail
