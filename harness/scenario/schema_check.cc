#include "harness/scenario/schema_check.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#define VALIJSON_USE_EXCEPTIONS 1
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "harness/core/json_reader.h"
#include "harness/scenario/scenario_json.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

using core::Join;

// valijson's context is {"<root>", "[key]", "[3]", ...}.
Names ContextTokens(const Names& context) {
  Names tokens;
  for (size_t i = 1; i < context.size(); ++i) {
    const std::string& c = context[i];
    tokens.push_back(c.size() >= 2 ? c.substr(1, c.size() - 2) : c);
  }
  return tokens;
}

const Json* ValueAt(const Json& doc, const Names& tokens) {
  const Json* v = &doc;
  for (const auto& t : tokens) {
    if (v->is_object() && v->contains(t)) {
      v = &(*v)[t];
    } else if (v->is_array() && IsArrayIndex(t) && std::stoul(t) < v->size()) {
      v = &(*v)[std::stoul(t)];
    } else {
      return nullptr;
    }
  }
  return v;
}

std::string Num(const Json& x) { return x.dump(); }

// "number >= 0", "integer in [1, 1000]", "number in (0, 3600]".
std::string Bounded(const std::string& type, const Json& node) {
  const bool lo = node.contains("minimum"), xlo = node.contains("exclusiveMinimum");
  const bool hi = node.contains("maximum"), xhi = node.contains("exclusiveMaximum");
  if ((lo || xlo) && (hi || xhi)) {
    return type + " in " +
           (xlo ? "(" + Num(node["exclusiveMinimum"]) : "[" + Num(node["minimum"])) + ", " +
           (xhi ? Num(node["exclusiveMaximum"]) + ")" : Num(node["maximum"]) + "]");
  }
  if (xlo) return type + " > " + Num(node["exclusiveMinimum"]);
  if (lo) return type + " >= " + Num(node["minimum"]);
  if (xhi) return type + " < " + Num(node["exclusiveMaximum"]);
  if (hi) return type + " <= " + Num(node["maximum"]);
  return type;
}

std::string ArrayText(const Json& node) {
  const int64_t min = node.value("minItems", int64_t{0});
  const int64_t max = node.value("maxItems", int64_t{-1});
  if (min == max) return "an array of " + std::to_string(min) + " items";
  if (min == 1 && max < 0) return "a non-empty array";
  if (min > 1) return "an array of at least " + std::to_string(min) + " items";
  if (max >= 0) return "an array of at most " + std::to_string(max) + " items";
  return "an array";
}

std::string TypeText(const std::string& type, const Json& node) {
  if (type == "number" || type == "integer") return Bounded(type, node);
  if (type == "string") return node.value("minLength", 0) > 0 ? "a non-empty string" : "string";
  if (type == "array") return ArrayText(node);
  if (type == "object") return "an object";
  return type;  // boolean, null
}

}  // namespace

fs::path SchemaDir() {
  if (const char* env = std::getenv("SOLOBENCH_SCHEMA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
#ifdef SOLOBENCH_SCHEMA_DIR
  return SOLOBENCH_SCHEMA_DIR;
#else
  return "scenarios/schema";
#endif
}

const ScenarioSchema& ScenarioSchema::Get() {
  static const ScenarioSchema schema(SchemaDir() / "scenario.schema.json");
  return schema;
}

ScenarioSchema::ScenarioSchema(const fs::path& file) : schema_(new valijson::Schema) {
  std::ifstream in(file);
  std::stringstream text;
  if (!(in && text << in.rdbuf())) {
    throw std::runtime_error(file.string() +
                             ": expected the scenario schema, got no readable file");
  }
  try {
    json_ = Json::parse(text.str());
    plain_ = json_;
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(plain_);
    parser.populateSchema(adapter, *schema_);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": expected a JSON Schema, got " + e.what());
  }
}

ScenarioSchema::~ScenarioSchema() = default;

Json ScenarioSchema::Resolve(const Json& node) const {
  if (!node.is_object()) return Json::object();
  if (const auto ref = node.find("$ref"); ref != node.end()) {
    // only local references ("#/definitions/x") occur in the schema
    const std::string target = ref->get<std::string>().substr(1);
    return Resolve(json_.at(Json::json_pointer(target)));
  }
  Json merged = node;
  if (const auto all = node.find("allOf"); all != node.end()) {
    merged.erase("allOf");
    for (const auto& member : *all) {
      const Json resolved = Resolve(member);  // a range-for over a temporary's items() dangles
      for (const auto& [key, value] : resolved.items()) {
        if (!merged.contains(key)) merged[key] = value;
      }
    }
  }
  return merged;
}

std::optional<Json> ScenarioSchema::NodeAt(const Names& tokens) const {
  Json node = Resolve(json_);
  for (const auto& token : tokens) {
    const auto props = node.find("properties");
    const auto extra = node.find("additionalProperties");
    if (props != node.end() && props->contains(token)) {
      node = Resolve((*props)[token]);
    } else if (node.contains("items")) {
      if (!IsArrayIndex(token)) return std::nullopt;
      node = Resolve(node["items"]);
    } else if (extra != node.end() && extra->is_boolean() && !extra->get<bool>()) {
      return std::nullopt;
    } else if (extra != node.end() && extra->is_object()) {
      node = Resolve(*extra);
    } else if (node.contains("type") && node["type"] != "object" && node["type"] != "array") {
      return std::nullopt;  // a scalar has no members
    } else {
      node = Json::object();  // unconstrained (backend params, sweep values)
    }
  }
  return node;
}

std::string ScenarioSchema::Expected(const Json& node) {
  if (node.contains("title")) return node["title"].get<std::string>();
  if (node.contains("enum")) {
    Names quoted;
    for (const auto& v : node["enum"]) quoted.push_back(v.dump());
    return "one of " + Join(quoted, ", ");
  }
  if (!node.contains("type")) return "a value";
  const Json types = node["type"].is_array() ? node["type"] : Json::array({node["type"]});
  Names parts;
  for (const auto& t : types) parts.push_back(TypeText(t.get<std::string>(), node));
  return Join(parts, " or ");
}

Names ScenarioSchema::Keys(const Json& node) {
  Names keys;
  if (node.contains("properties")) {
    for (const auto& [key, value] : node["properties"].items()) keys.push_back(key);
  }
  return keys;
}

std::vector<Issue> ScenarioSchema::Validate(const Json& document) const {
  const nlohmann::json plain = document;
  valijson::adapters::NlohmannJsonAdapter target(plain);
  valijson::Validator validator;  // strict types: 1.0 is not an integer, "1" not a number
  valijson::ValidationResults results;
  if (validator.validate(*schema_, target, &results)) return {};
  std::vector<Issue> issues, sizes;
  for (const auto& error : results) {
    Translate(error.description, ContextTokens(error.context), document, &issues, &sizes);
  }
  // an unknown key already says what is wrong with a distribution's one-key object
  for (const auto& size : sizes) {
    const bool unknown = std::any_of(issues.begin(), issues.end(), [&](const Issue& i) {
      return StartsWith(i.pointer, size.pointer + "/") && StartsWith(i.got, "unknown key");
    });
    if (!unknown) issues.push_back(size);
  }
  // one line per finding: several constraints can say the same thing (type and enum)
  std::vector<Issue> unique;
  for (const auto& issue : issues) {
    const bool seen = std::any_of(unique.begin(), unique.end(), [&](const Issue& u) {
      return u.pointer == issue.pointer && u.expected == issue.expected && u.got == issue.got;
    });
    if (!seen) unique.push_back(issue);
  }
  return unique;
}

void ScenarioSchema::Translate(const std::string& description, const Names& tokens,
                               const Json& document, std::vector<Issue>* issues,
                               std::vector<Issue>* sizes) const {
  // valijson also reports each failing parent ("... property name 'terrain'", "item #2", the
  // if/else and allOf wrappers): the leaf says it all
  for (const char* wrapper :
       {"Failed to validate against", "Failed to validate item #", "Cannot validate item #"}) {
    if (StartsWith(description, wrapper)) return;
  }
  const std::string ptr = PointerOf(tokens);
  const Json node = NodeAt(tokens).value_or(Json::object());
  const Json* value = ValueAt(document, tokens);
  const std::string got = value != nullptr ? DescribeValue(*value) : "nothing";

  if (StartsWith(description, "Missing required property '")) {
    const std::string key = description.substr(27, description.rfind('\'') - 27);
    Names child_tokens = tokens;
    child_tokens.push_back(key);
    const Names keys = Keys(node);
    const int order = static_cast<int>(std::find(keys.begin(), keys.end(), key) - keys.begin());
    issues->push_back({PointerOf(child_tokens),
                       Expected(NodeAt(child_tokens).value_or(Json::object())), "missing key",
                       order});
  } else if (StartsWith(description, "Object contains a property that could not be validated")) {
    const Names keys = Keys(node);
    if (value == nullptr || !value->is_object()) return;
    for (const auto& [key, v] : value->items()) {
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      issues->push_back({ptr + PointerOf({key}), "one of the keys " + Join(keys, ", "),
                         "unknown key " + Json(key).dump()});
    }
  } else if (StartsWith(description, "Elements at indexes #")) {
    issues->push_back({ptr, "an array without duplicates", got});
  } else if (StartsWith(description, "Object should have no")) {
    sizes->push_back({ptr, Expected(node), got});
  } else if (StartsWith(description, "Failed to match regex")) {
    const std::string pattern = node.value("pattern", "");
    issues->push_back(
        {ptr, node.contains("title") ? Expected(node) : "string matching " + pattern, got});
  } else if (StartsWith(description, "Value type not permitted") ||
             StartsWith(description, "Failed to match against any enum") ||
             StartsWith(description, "Expected number") ||
             StartsWith(description, "Array should contain no") ||
             StartsWith(description, "String should be no")) {
    issues->push_back({ptr, Expected(node), got});
  } else if (StartsWith(description, "Value should be a multiple of")) {
    const Json step = node.value("multipleOf", Json());
    issues->push_back({ptr, step == 2 ? "an even integer" : "a multiple of " + step.dump(), got});
  } else {
    // a constraint the schema may use one day: still an error, in valijson's words
    issues->push_back({ptr, "a value the schema allows (" + description + ")", got});
  }
}

}  // namespace solobench::scenario
