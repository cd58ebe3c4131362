// The text helpers of the scenario reference page (schema_doc.cc): Markdown cells and code,
// JSON pointer tokens and heading anchors, and the wording of a schema node's bounds, sizes and
// required keys. Internal to harness/scenario.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace solobench::scenario::schema_text {

using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

// `s` as inline code.
std::string Code(const std::string& s);
// A table cell: no line breaks, and a '|' that does not end the cell.
std::string Cell(const std::string& s);
// One JSON pointer token ("~" and "/" escaped).
std::string Token(const std::string& key);
// GitHub's heading anchor: lowercase, spaces to '-', other punctuation but '-' and '_' dropped.
std::string Anchor(const std::string& heading);
// The string at `key` of `node`, or "".
std::string Str(const Json& node, const char* key);
// "3 items", "1 item".
std::string Count(int64_t n, const std::string& what);
// "min" to "max" of something, from two optional keywords ("at least 1 item").
std::string Sizes(const Json& j, const char* min_key, const char* max_key, const std::string& what);
// "[-1, 1]", "(0, 3600]", ">= 0", "> 0", "<= 10"; "" without bounds.
std::string Bounds(const Json& j);
// The node's "required" keys.
Names Required(const Json& j);
// Names as inline code, comma-separated.
std::string CodeList(const Names& names);
// The keys an if / then / else over "required" makes required, as a sentence; "" for none.
std::string Conditional(const Json& j);

}  // namespace solobench::scenario::schema_text
