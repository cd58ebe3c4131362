#include "harness/core/json_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace solobench::core {

namespace fs = std::filesystem;

std::string Join(const Names& items, const std::string& sep) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

std::string Quote(const std::string& s) { return Json(s).dump(); }

std::string QuotedList(const Names& names) {
  Names quoted;
  for (const auto& n : names) quoted.push_back(Quote(n));
  return Join(quoted, ", ");
}

std::string Describe(const Json& v) {
  if (v.is_string()) return "string " + v.dump();
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_boolean()) return "boolean " + v.dump();
  return v.dump();  // numbers and null
}

std::string Pointer(const std::string& parent, const std::string& key) {
  std::string escaped;
  for (char c : key) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return parent + "/" + escaped;
}

std::string Pointer(const std::string& parent, size_t index) {
  return parent + "/" + std::to_string(index);
}

bool IsFileSafeName(const std::string& name) {
  if (name.empty() || name.size() > 128 || name[0] == '.' || name[0] == '-') return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '.' || c == '-';
  });
}

std::string ReadText(const std::string& path, std::string* error, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return *error = "no such file", "";
  if (fs::is_directory(st)) return *error = "a directory", "";
  if (!fs::is_regular_file(st)) return *error = "not a regular file", "";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    return *error = "a file of " + std::to_string(size) + " bytes (at most " +
                    std::to_string(max_bytes) + " are read)",
           "";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return *error = std::strerror(errno), "";
  std::string text(static_cast<size_t>(ec ? 0 : size), '\0');
  if (!text.empty() && !in.read(text.data(), static_cast<std::streamsize>(text.size())))
    return *error = "a read error", "";
  return text;
}

namespace {

// Throws when `text` nests arrays and objects deeper than `max_depth`, naming where.
void CheckDepth(const std::string& text, int max_depth) {
  int depth = 0, line = 1, column = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    ++column;
    if (c == '\n') line += 1, column = 0;
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        throw JsonTextError("nesting deeper than " + std::to_string(max_depth) +
                            " levels at line " + std::to_string(line) + ", column " +
                            std::to_string(column));
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// nlohmann's message without its "[json.exception.parse_error.101] " tag.
std::string Untagged(const std::string& what) {
  const size_t close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

}  // namespace

Json ParseJson(const std::string& text, Names* duplicates, int max_depth) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw JsonTextError("an empty file");
  CheckDepth(text, max_depth);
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
    return f.object ? Pointer(f.ptr, f.key) : Pointer(f.ptr, static_cast<size_t>(++f.index));
  };
  using Event = Json::parse_event_t;
  auto callback = [&](int, Event event, Json& parsed) {
    if (duplicates == nullptr) return true;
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
  };
  try {
    return Json::parse(text, callback);
  } catch (const nlohmann::json::exception& e) {  // a parse error, or a number out of range
    throw JsonTextError(Untagged(e.what()));
  }
}

Json ReadJsonFile(const std::string& path) {
  std::string error;
  const std::string text = ReadText(path, &error);
  if (!error.empty()) throw std::runtime_error(path + ": expected a readable file, got " + error);
  try {
    return ParseJson(text);
  } catch (const JsonTextError& e) {
    throw std::runtime_error(path + ": expected valid JSON, got " + e.what());
  }
}

bool Range::Contains(double x) const {
  return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
}

namespace {

std::string Format(double x) {
  std::ostringstream out;
  out << x;  // 0.05, 1, -0.5: as a person writes a bound
  return out.str();
}

}  // namespace

std::string Range::Text(bool integer) const {
  const std::string kind = integer ? "integer" : "number";
  const bool low = std::isfinite(lo), high = std::isfinite(hi);
  if (!low && !high) return kind;
  if (!high) return kind + (lo_open ? " > " : " >= ") + Format(lo);
  if (!low) return kind + (hi_open ? " < " : " <= ") + Format(hi);
  return kind + " in " + (lo_open ? "(" : "[") + Format(lo) + ", " + Format(hi) +
         (hi_open ? ")" : "]");
}

void JsonReader::Error(const std::string& ptr, const std::string& expected,
                       const std::string& got) {
  errors_.push_back(file_ + ": " + (ptr.empty() ? "" : ptr + ": ") + "expected " + expected +
                    ", got " + got);
}

bool JsonReader::Is(const Json& v, const std::string& ptr, bool ok, const std::string& expected) {
  if (!ok) Error(ptr, expected, Describe(v));
  return ok;
}

std::optional<double> JsonReader::Number(const Json& v, const std::string& ptr, Range range) {
  if (!Is(v, ptr, v.is_number() && range.Contains(v.get<double>()), range.Text(false)))
    return std::nullopt;
  return v.get<double>();
}

std::optional<int64_t> JsonReader::Integer(const Json& v, const std::string& ptr, Range range) {
  int64_t out = 0;
  const size_t before = errors_.size();
  ReadValue(*this, v, ptr, out, range);
  return errors_.size() == before ? std::optional<int64_t>(out) : std::nullopt;
}

std::optional<std::string> JsonReader::String(const Json& v, const std::string& ptr,
                                              bool non_empty) {
  const bool ok = v.is_string() && !(non_empty && v.get<std::string>().empty());
  if (!Is(v, ptr, ok, non_empty ? "a non-empty string" : "string")) return std::nullopt;
  return v.get<std::string>();
}

std::optional<bool> JsonReader::Boolean(const Json& v, const std::string& ptr) {
  if (!Is(v, ptr, v.is_boolean(), "boolean")) return std::nullopt;
  return v.get<bool>();
}

std::optional<size_t> JsonReader::OneOf(const Json& v, const std::string& ptr, const Names& names) {
  const auto it =
      v.is_string() ? std::find(names.begin(), names.end(), v.get<std::string>()) : names.end();
  if (!Is(v, ptr, it != names.end(), "one of " + QuotedList(names))) return std::nullopt;
  return static_cast<size_t>(it - names.begin());
}

bool JsonReader::Object(const Json& v, const std::string& ptr, const std::vector<Field>& fields) {
  if (!Is(v, ptr, v.is_object(), "an object")) return false;
  Names keys;
  for (const auto& f : fields) keys.push_back(f.key);
  for (const auto& [key, value] : v.items()) {
    // named in the capture: clang before 16 cannot capture a structured binding
    auto f = std::find_if(fields.begin(), fields.end(),
                          [&name = key](auto& f) { return f.key == name; });
    if (f == fields.end()) {
      Error(Pointer(ptr, key), "one of the keys " + Join(keys, ", "), "unknown key " + Quote(key));
    } else {
      f->read(value, Pointer(ptr, key));
    }
  }
  for (const auto& f : fields) {
    if (f.required && !v.contains(f.key)) Error(Pointer(ptr, f.key), f.expected, "missing key");
  }
  return true;
}

void JsonReader::Map(
    const Json& v, const std::string& ptr,
    const std::function<void(const std::string&, const Json&, const std::string&)>& read) {
  if (!Is(v, ptr, v.is_object(), "an object")) return;
  for (const auto& [key, value] : v.items()) read(key, value, Pointer(ptr, key));
}

void JsonReader::Array(const Json& v, const std::string& ptr, const ReadFn& read) {
  if (!Is(v, ptr, v.is_array(), "an array")) return;
  for (size_t i = 0; i < v.size(); ++i) read(v[i], Pointer(ptr, i));
}

}  // namespace solobench::core
