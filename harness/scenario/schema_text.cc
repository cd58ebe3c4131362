#include "harness/scenario/schema_text.h"

#include <cctype>

#include "harness/core/json_reader.h"

namespace solobench::scenario::schema_text {

using core::Join;

std::string Code(const std::string& s) { return "`" + s + "`"; }

// A table cell: no line breaks, and a '|' that does not end the cell.
std::string Cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// One JSON pointer token ("~" and "/" escaped).
std::string Token(const std::string& key) {
  std::string out;
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

// GitHub's heading anchor: lowercase, spaces to '-', other punctuation but '-' and '_' dropped.
std::string Anchor(const std::string& heading) {
  std::string out;
  for (const char c : heading) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

std::string Str(const Json& node, const char* key) {
  const auto it = node.find(key);
  return it != node.end() && it->is_string() ? it->get<std::string>() : "";
}

std::string Count(int64_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// "min" to "max" of something, from two optional keywords.
std::string Sizes(const Json& j, const char* min_key, const char* max_key,
                  const std::string& what) {
  const bool has_min = j.contains(min_key), has_max = j.contains(max_key);
  const int64_t min = has_min ? j[min_key].get<int64_t>() : 0;
  const int64_t max = has_max ? j[max_key].get<int64_t>() : 0;
  if (has_min && has_max) {
    return min == max ? "exactly " + Count(min, what)
                      : std::to_string(min) + " to " + Count(max, what);
  }
  if (has_min && min > 0) return "at least " + Count(min, what);
  if (has_max) return "at most " + Count(max, what);
  return "";
}

// "[-1, 1]", "(0, 3600]", ">= 0", "> 0", "<= 10"; "draws in [-1, 10]" for a distribution.
std::string Bounds(const Json& j) {
  if (const auto range = j.find("x-range");
      range != j.end() && range->is_array() && range->size() == 2)  // a distribution's draws
    return "draws in [" + (*range)[0].dump() + ", " + (*range)[1].dump() + "]";
  const bool lo = j.contains("minimum"), xlo = j.contains("exclusiveMinimum");
  const bool hi = j.contains("maximum"), xhi = j.contains("exclusiveMaximum");
  if ((lo || xlo) && (hi || xhi)) {
    return (xlo ? "(" + j["exclusiveMinimum"].dump() : "[" + j["minimum"].dump()) + ", " +
           (xhi ? j["exclusiveMaximum"].dump() + ")" : j["maximum"].dump() + "]");
  }
  if (xlo) return "> " + j["exclusiveMinimum"].dump();
  if (lo) return ">= " + j["minimum"].dump();
  if (xhi) return "< " + j["exclusiveMaximum"].dump();
  if (hi) return "<= " + j["maximum"].dump();
  return "";
}

Names Required(const Json& j) {
  Names names;
  if (const auto r = j.find("required"); r != j.end() && r->is_array()) {
    for (const auto& name : *r) names.push_back(name.get<std::string>());
  }
  return names;
}

std::string CodeList(const Names& names) {
  Names coded;
  for (const auto& n : names) coded.push_back(Code(n));
  return Join(coded, ", ");
}

// The keys an if / then / else over "required" makes required.
std::string Conditional(const Json& j) {
  const auto cond = j.find("if");
  if (cond == j.end()) return "";
  const Names when = Required(*cond);
  if (when.empty()) return "";
  std::string out;
  if (const auto then = j.find("then"); then != j.end() && !Required(*then).empty()) {
    out += "With " + CodeList(when) + ", also required: " + CodeList(Required(*then)) + ". ";
  }
  if (const auto other = j.find("else"); other != j.end() && !Required(*other).empty()) {
    out += "Without " + CodeList(when) + ", required: " + CodeList(Required(*other)) + ". ";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace solobench::scenario::schema_text
