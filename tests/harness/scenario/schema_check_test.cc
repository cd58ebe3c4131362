// The published schema and the C++ side agree: enum lists, defaults, documentation.
#include "harness/scenario/schema_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "harness/scenario/scenario_json.h"

namespace solobench::scenario {
namespace {

using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

const ScenarioSchema& Schema() { return ScenarioSchema::Get(); }

Json Node(const Names& tokens) {
  const auto node = Schema().NodeAt(tokens);
  EXPECT_TRUE(node.has_value()) << PointerOf(tokens);
  return node.value_or(Json::object());
}

Names Enum(const Names& tokens) { return Node(tokens).at("enum").get<Names>(); }

TEST(SchemaTest, IsDraft7) {
  EXPECT_EQ(Schema().json()["$schema"], "http://json-schema.org/draft-07/schema#");
}

TEST(SchemaTest, EnumsEqualTheCodesNames) {
  EXPECT_EQ(Enum({"terrain", "kind"}), sim::TerrainKindNames());
  EXPECT_EQ(Enum({"commands", "kind"}), episode::CommandKindNames());
  EXPECT_EQ(Enum({"disturbances", "0", "kind"}), sim::PushKindNames());
  EXPECT_EQ(Enum({"randomization", "preset"}), RandomizationPresetNames());
  // outputs.formats: reports/formats.h's registry (tests/harness/run/outputs_test.cc)
  EXPECT_EQ(Enum({"outputs", "group_by", "0"}), GroupKeyNames());
}

// Keys that have neither a default nor are required, and why.
const std::set<std::string> kNoDefault = {
    "/$schema",                                // editor hint only
    "/extends",                                // absent: extends nothing
    "/robots",                                 // required unless the file extends another one
    "/sweep", "/sweep/grid", "/sweep/random",  // absent: no sweep
    "/sweep/random/params/0/uniform", "/sweep/random/params/0/choice",  // one of the two
    // policies entries inherit these from policy
    "/policies/0/backend", "/policies/0/file", "/policies/0/kp_Nm_per_rad",
    "/policies/0/kd_Nm_s_per_rad", "/policies/0/params", "/policies/0/ignore_trained_rates"};

// The default struct of each array's items and of sections a default scenario leaves out.
std::map<std::string, Json> DefaultItems() {
  return {{"/robots", ToJson(RobotEntry{})},
          {"/policies", ToJson(PolicyOverride{})},
          {"/commands/schedule", ToJson(episode::CommandSegment{})},
          {"/disturbances", ToJson(sim::PushSpec{})},
          {"/sweep", ToJson(SweepSpec{})},
          {"/sweep/grid", ToJson(GridAxis{})},
          {"/sweep/random", ToJson(RandomSweep{})},
          {"/sweep/random/params", ToJson(RandomParam{})}};
}

// Walks the schema's properties beside the JSON of the default struct at the same place.
void Walk(const Names& tokens, const Json& instance, int* checked) {
  const Json node = Node(tokens);
  const Json required = node.value("required", Json::array());
  const auto items = DefaultItems();
  for (const std::string& key : ScenarioSchema::Keys(node)) {
    Names child_tokens = tokens;
    child_tokens.push_back(key);
    const std::string ptr = PointerOf(child_tokens);
    const Json child = Node(child_tokens);
    EXPECT_TRUE(child.contains("description")) << ptr << " has no description";
    const bool is_section =
        !ScenarioSchema::Keys(child).empty() && child.value("type", Json()) == "object";
    if (child.contains("default")) {
      ++*checked;
      EXPECT_TRUE(instance.contains(key)) << ptr << " has a default but no field";
      if (instance.contains(key)) {
        EXPECT_EQ(child["default"], instance[key]) << ptr;
      }
    } else {
      const bool is_required = std::count(required.begin(), required.end(), key) > 0;
      EXPECT_TRUE(is_required || is_section || kNoDefault.count(ptr) > 0)
          << ptr << " has no default";
    }
    // into sections, and into the items of arrays of objects
    const Json sub = instance.contains(key) && instance[key].is_object() ? instance[key]
                     : items.count(ptr) > 0                              ? items.at(ptr)
                                                                         : Json();
    if (is_section && sub.is_object()) Walk(child_tokens, sub, checked);
    if (child.contains("items") && items.count(ptr) > 0) {
      Names item_tokens = child_tokens;
      item_tokens.push_back("0");
      Walk(item_tokens, items.at(ptr), checked);
    }
  }
}

TEST(SchemaTest, DefaultsEqualTheStructDefaults) {
  int checked = 0;
  Walk({}, ToJson(ScenarioSpec{}), &checked);
  EXPECT_GE(checked, 90);  // every leaf of every section and item
}

TEST(SchemaTest, DefinitionsAreDocumented) {
  for (const auto& [name, def] : Schema().json()["definitions"].items()) {
    EXPECT_TRUE(def.contains("description")) << name;
  }
}

TEST(SchemaTest, EveryStructKeyIsInTheSchema) {
  // the other direction of the walk: a field the visitor writes must be a schema key
  const std::function<void(const Json&, const Names&)> check = [&](const Json& v,
                                                                   const Names& tokens) {
    if (!v.is_object()) return;
    for (const auto& [key, child] : v.items()) {
      Names t = tokens;
      t.push_back(key);
      EXPECT_TRUE(Schema().NodeAt(t).has_value()) << PointerOf(t);
      if (key != "params") check(child, t);
    }
  };
  check(ToJson(ScenarioSpec{}), {});
  for (const auto& [ptr, item] : DefaultItems()) {
    Names t = PointerTokens(ptr);
    if (Schema().NodeAt(t)->contains("items")) t.push_back("0");
    check(item, t);
  }
}

TEST(SchemaTest, NodeAtFollowsRefsAndAllOf) {
  EXPECT_EQ(Node({"randomization", "friction", "uniform"})["title"], "[lo, hi]");
  EXPECT_EQ(Node({"policy", "params", "anything"}), Json::object());
  EXPECT_FALSE(Schema().NodeAt({"terrain", "nope"}).has_value());
  EXPECT_FALSE(Schema().NodeAt({"duration_s", "x"}).has_value());
  EXPECT_FALSE(Schema().NodeAt({"robots", "first"}).has_value());
}

TEST(SchemaTest, ExpectedTexts) {
  EXPECT_EQ(ScenarioSchema::Expected(Node({"duration_s"})), "number in (0, 3600]");
  EXPECT_EQ(ScenarioSchema::Expected(Node({"seed"})), "integer in [0, 9007199254740991]");
  EXPECT_EQ(ScenarioSchema::Expected(Node({"terrain", "steps", "quantize"})), "boolean");
  EXPECT_EQ(ScenarioSchema::Expected(Node({"commands", "kind"})),
            "one of \"constant\", \"schedule\", \"waypoints\", \"heading\"");
  EXPECT_EQ(ScenarioSchema::Expected(Node({"gaits"})), "a non-empty array");
}

TEST(SchemaTest, ValidDocumentHasNoIssues) {
  EXPECT_TRUE(
      Schema().Validate(Json::parse(R"({"name": "a", "robots": [{"robot": "x"}]})")).empty());
  // with extends, robots may come from the parent
  EXPECT_TRUE(Schema().Validate(Json::parse(R"({"name": "a", "extends": "b.json"})")).empty());
}

TEST(SchemaTest, EveryUnknownKeyOfAnObjectIsListed) {
  // valijson reports the first; the translation lists them all
  const std::vector<Issue> issues = Schema().Validate(
      Json::parse(R"({"name": "a", "robots": [{"robot": "x"}], "foo": 1, "bar": 2})"));
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].pointer, "/foo");
  EXPECT_EQ(issues[1].pointer, "/bar");
  EXPECT_EQ(issues[1].got, "unknown key \"bar\"");
}

}  // namespace
}  // namespace solobench::scenario
