// The published JSON Schema (scenarios/schema/scenario.schema.json) as the loader uses it:
// valijson validates a document against it, and its nodes (titles, enums, bounds, property
// lists) phrase the messages, so the schema an editor shows and the errors solobench prints
// come from one file.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace valijson {
class Schema;
}

namespace solobench::scenario {

// One problem in a scenario document, before it is attributed to a file and line up.
struct Issue {
  std::string pointer;   // JSON pointer of the offending value ("" = the document itself)
  std::string expected;  // "number >= 0", "one of \"flat\", \"uneven\", ..."
  std::string got;       // "-1", "\"3cm\"", "missing key", "unknown key \"x\""
  int order = 0;         // tie-break between issues at one place (missing keys: schema order)
};

// The folder holding scenario.schema.json: $SOLOBENCH_SCHEMA_DIR when set, else the source
// tree's scenarios/schema.
std::filesystem::path SchemaDir();

class ScenarioSchema {
 public:
  // Parsed once from SchemaDir(); throws std::runtime_error when missing or malformed.
  static const ScenarioSchema& Get();

  explicit ScenarioSchema(const std::filesystem::path& file);
  ~ScenarioSchema();
  ScenarioSchema(const ScenarioSchema&) = delete;
  ScenarioSchema& operator=(const ScenarioSchema&) = delete;

  const nlohmann::ordered_json& json() const { return json_; }

  // Every problem valijson finds, as issues in no particular order. valijson names only the
  // first unknown key of an object; every unknown key is listed here.
  std::vector<Issue> Validate(const nlohmann::ordered_json& document) const;

  // The schema for the value at `tokens` with $ref and allOf merged in; {} where anything
  // goes (policy params); nullopt where the schema allows no such key or index.
  std::optional<nlohmann::ordered_json> NodeAt(const std::vector<std::string>& tokens) const;

  // What a node expects, for messages: its title, else its enum, else its type with bounds
  // ("number in (0, 3600]", "integer >= 1", "a non-empty array").
  static std::string Expected(const nlohmann::ordered_json& node);
  // The node's "properties" keys in schema order.
  static std::vector<std::string> Keys(const nlohmann::ordered_json& node);

 private:
  nlohmann::ordered_json Resolve(const nlohmann::ordered_json& node) const;
  void Translate(const std::string& description, const std::vector<std::string>& tokens,
                 const nlohmann::ordered_json& document, std::vector<Issue>* issues,
                 std::vector<Issue>* sizes) const;

  nlohmann::ordered_json json_;  // for messages and navigation, keys in file order
  nlohmann::json plain_;         // what valijson was built from (the adapter wants this type)
  std::unique_ptr<valijson::Schema> schema_;
};

}  // namespace solobench::scenario
