// Text-level helpers of the robot.json loader: scanning a URDF's names without a URDF parser.
// (Reading files and JSON, duplicate keys included, is core's: harness/core/json_reader.h.)
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace solobench::robots::detail {

// Names in a URDF, from its <link> and <joint> tags (comments skipped): enough to catch a
// misspelt name without linking a URDF parser into this library.
struct UrdfNames {
  std::string file_name;
  std::set<std::string> links;
  std::map<std::string, std::string> joint_types;
};
UrdfNames ScanUrdf(const std::filesystem::path& path, const std::string& text);

}  // namespace solobench::robots::detail
