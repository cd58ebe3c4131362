// The reference page's text helpers: cells, pointer tokens, anchors and a node's bounds.
#include "harness/scenario/schema_text.h"

#include <gtest/gtest.h>

namespace solobench::scenario::schema_text {
namespace {

TEST(SchemaText, CellsTokensAndAnchors) {
  EXPECT_EQ(Cell("a|b\nc"), "a\\|b c");
  EXPECT_EQ(Token("a/b~c"), "a~1b~0c");
  EXPECT_EQ(Anchor("Shared types"), "shared-types");
  EXPECT_EQ(Anchor("/terrain/steps (x_m)"), "terrainsteps-x_m");
  EXPECT_EQ(Code("x"), "`x`");
}

TEST(SchemaText, BoundsAndSizesInWords) {
  EXPECT_EQ(Bounds(Json::parse(R"({"minimum": -1, "maximum": 1})")), "[-1, 1]");
  EXPECT_EQ(Bounds(Json::parse(R"({"exclusiveMinimum": 0, "maximum": 3600})")), "(0, 3600]");
  EXPECT_EQ(Bounds(Json::parse(R"({"minimum": 0})")), ">= 0");
  EXPECT_EQ(Bounds(Json::parse(R"({"exclusiveMaximum": 10})")), "< 10");
  EXPECT_EQ(Bounds(Json::parse(R"({"type": "number"})")), "");
  const Json items = Json::parse(R"({"minItems": 2, "maxItems": 2})");
  EXPECT_EQ(Sizes(items, "minItems", "maxItems", "item"), "exactly 2 items");
  EXPECT_EQ(Sizes(Json::parse(R"({"minItems": 1})"), "minItems", "maxItems", "item"),
            "at least 1 item");
}

TEST(SchemaText, ConditionalRequirementsAsASentence) {
  const Json j = Json::parse(R"({"if": {"required": ["uniform"]},
                                 "then": {"required": ["path"]},
                                 "else": {"required": ["choice"]}})");
  EXPECT_EQ(Conditional(j),
            "With `uniform`, also required: `path`. Without `uniform`, required: `choice`.");
  EXPECT_EQ(Conditional(Json::object()), "");
  EXPECT_EQ(CodeList(Required(Json::parse(R"({"required": ["a", "b"]})"))), "`a`, `b`");
}

}  // namespace
}  // namespace solobench::scenario::schema_text
