// The strict JSON reader of every file solobench reads (robot.json, policy manifests, training
// configs): one place for how a value is checked and how a problem is worded.
//
// A JsonReader belongs to one file. Reading never stops at the first problem: each one becomes a
// line "FILE: /json/pointer: expected ..., got ..." (no pointer for the document itself), and
// ThrowIfErrors throws them all at once, joined by newlines, in the order they were met. Objects
// are walked member by member as written, so that order is the file's.
//
// A struct's keys are named once, in a visitor found by argument-dependent lookup:
//
//   template <class V> void Visit(Shape& s, V& v) {
//     v.Required("duty_factor", s.duty_factor, core::Range::Closed(0.05, 0.95));
//     v("lags", s.lags, core::Range::HalfOpen(0, 1));  // optional: missing keeps the default
//   }
//
// ReadObject runs it with a FieldCollector and reads the object: unknown keys (naming the allowed
// ones), missing required keys, wrong types and numbers out of range are each reported. Fields
// may be numbers, booleans, strings, std::array, std::vector, std::optional or visited structs;
// a string of fixed names is OneOf; others are Custom; After runs a check across fields once the
// object is read.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace solobench::core {

using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

// ---- wording -------------------------------------------------------------------------------

std::string Join(const Names& items, const std::string& sep);
std::string Quote(const std::string& s);     // as a JSON string: "a \"b\""
std::string QuotedList(const Names& names);  // "a", "b"
// The "got" half of a message: strings and booleans tagged with their type, containers by kind
// ("an object", "an array"), numbers and null as written.
std::string Describe(const Json& v);
// A JSON pointer (RFC 6901) for `key` (or array `index`) under `parent`, escaping "~" and "/".
std::string Pointer(const std::string& parent, const std::string& key);
std::string Pointer(const std::string& parent, size_t index);

// Whether `name` can be part of a file name: letters, digits, '_', '.', '-', not starting with
// '.' or '-' (no "..", no hidden files, no option-like names), at most 128 characters.
bool IsFileSafeName(const std::string& name);

// ---- files ---------------------------------------------------------------------------------

// What solobench reads as JSON is bounded, so that no file, however broken or hostile, can
// exhaust the stack or the memory: legitimate files are at most 8 levels deep and 60 KB.
inline constexpr int kMaxJsonDepth = 64;                    // nested arrays and objects
inline constexpr std::uintmax_t kMaxTextBytes = 16u << 20;  // 16 MiB

// A file's whole text, or "" with *error set to why not: "no such file", "a directory", "not a
// regular file" (a device or a pipe would be read without end), "a file of 17300000 bytes (at
// most 16777216 are read)", or the system's reason. An empty file is read: it is "" with no error.
std::string ReadText(const std::string& path, std::string* error,
                     std::uintmax_t max_bytes = kMaxTextBytes);

// Thrown by ParseJson, its message the "got" half of a line: "an empty file", "nesting deeper
// than 64 levels at line 3, column 9", "a syntax error at line 1, column 2: ...", "a number
// too large for a double: 1e999".
class JsonTextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses `text`, first checking its depth in one linear pass (nlohmann's parser and every
// walk over its result recurse). When `duplicates` is given, lists the JSON pointers of object
// keys given twice, which nlohmann would otherwise merge without a word.
Json ParseJson(const std::string& text, Names* duplicates = nullptr, int max_depth = kMaxJsonDepth);

// ReadText, then ParseJson, for readers that stop at the first problem. Throws
// std::runtime_error "FILE: expected a readable file, got a directory" or "FILE: expected
// valid JSON, got an empty file".
Json ReadJsonFile(const std::string& path);

// ---- values --------------------------------------------------------------------------------

// The interval a number must lie in. Text names it as messages do: "number", "number > 0",
// "integer >= 1", "number in [0, 1)".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  static Range Any() { return {}; }
  static Range Positive() { return {0, Range{}.hi, true, false}; }
  static Range AtLeast(double lo) { return {lo, Range{}.hi, false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range HalfOpen(double lo, double hi) { return {lo, hi, false, true}; }

  bool Contains(double x) const;
  std::string Text(bool integer) const;
};

// How one key of a fixed-shape object is read: whether it must be there, what a missing key
// expects, and what to do with the value at its pointer.
using ReadFn = std::function<void(const Json& value, const std::string& ptr)>;
struct Field {
  std::string key;
  bool required;
  std::string expected;
  ReadFn read;
};

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  void Error(const std::string& ptr, const std::string& expected, const std::string& got);
  // Reports `expected` against `v` unless `ok`; returns ok.
  bool Is(const Json& v, const std::string& ptr, bool ok, const std::string& expected);

  // Each returns the value when it is what is expected, else reports it and returns nullopt.
  std::optional<double> Number(const Json& v, const std::string& ptr, Range range = {});
  std::optional<int64_t> Integer(const Json& v, const std::string& ptr, Range range = {});
  std::optional<std::string> String(const Json& v, const std::string& ptr, bool non_empty = false);
  std::optional<bool> Boolean(const Json& v, const std::string& ptr);
  // The index of the string `v` in `names`.
  std::optional<size_t> OneOf(const Json& v, const std::string& ptr, const Names& names);

  // A fixed-shape object: its members in file order (unknown keys reported with the allowed
  // ones), then its missing required keys in the order of `fields`. False when not an object.
  bool Object(const Json& v, const std::string& ptr, const std::vector<Field>& fields);
  // An object whose keys are names (joints, models): `read` for each member, in file order.
  void Map(const Json& v, const std::string& ptr,
           const std::function<void(const std::string&, const Json&, const std::string&)>& read);
  void Array(const Json& v, const std::string& ptr, const ReadFn& read);

  const std::string& file() const { return file_; }
  const Names& errors() const { return errors_; }
  template <class E = std::runtime_error>
  void ThrowIfErrors() const {
    if (!errors_.empty()) throw E(Join(errors_, "\n"));
  }

 private:
  std::string file_;
  Names errors_;
};

// ---- structs -------------------------------------------------------------------------------

class FieldCollector;

template <class T>
concept Visited = requires(T& t, FieldCollector& v) {
  Visit(t, v);
};

template <class T>
struct IsStdArray : std::false_type {};
template <class T, size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsStdVector : std::false_type {};
template <class T>
struct IsStdVector<std::vector<T>> : std::true_type {};

template <class T>
void ReadValue(JsonReader& r, const Json& v, const std::string& ptr, T& out, Range range);
template <Visited S>
void ReadObject(JsonReader& r, const Json& v, const std::string& ptr, S& s);

// What a field of type T expects, as a missing key's message says it.
template <class T>
std::string ExpectedOf(Range range) {
  if constexpr (std::is_same_v<T, bool>) {
    return "boolean";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else if constexpr (std::is_floating_point_v<T> || std::is_integral_v<T>) {
    return range.Text(std::is_integral_v<T>);
  } else if constexpr (IsOptional<T>::value) {
    return ExpectedOf<typename T::value_type>(range);
  } else if constexpr (IsStdArray<T>::value) {
    const std::string item = ExpectedOf<typename T::value_type>(range);
    const size_t n = std::tuple_size_v<T>;
    return "an array of " + std::to_string(n) + " " + item.substr(0, item.find(' ')) + "s" +
           (item.find(' ') == std::string::npos ? "" : item.substr(item.find(' ')));
  } else if constexpr (IsStdVector<T>::value) {
    return "an array";
  } else {
    return "an object";
  }
}

// The visitor a struct's Visit is run with to read it: each call adds one Field.
class FieldCollector {
 public:
  explicit FieldCollector(JsonReader& r) : r_(r) {}

  // An optional key: missing, the field keeps its value.
  template <class T>
  void operator()(const char* key, T& field, Range range = {}) {
    Add(key, false, field, range);
  }
  // A key the object must have.
  template <class T>
  void Required(const char* key, T& field, Range range = {}) {
    Add(key, true, field, range);
  }
  // An optional string key that must be one of `names`.
  void OneOf(const char* key, std::string& field, Names names) {
    const std::string expected = "one of " + QuotedList(names);
    Custom(key, false, expected, [this, &field, names](const Json& v, const std::string& p) {
      if (r_.OneOf(v, p, names)) field = v.get<std::string>();
    });
  }
  // A key read by `read`; a missing required one expects `expected`.
  void Custom(const char* key, bool required, std::string expected, ReadFn read) {
    fields_.push_back({key, required, std::move(expected), std::move(read)});
  }
  // A key that is allowed and not read (a description for the file's human reader).
  void Skip(const char* key) {
    fields_.push_back({key, false, "", [](const Json&, const std::string&) {}});
  }
  // A check across fields, run after the object's members are read, at the object's pointer.
  void After(std::function<void(JsonReader&, const std::string&)> check) {
    after_.push_back(std::move(check));
  }

  JsonReader& reader() { return r_; }
  const std::vector<Field>& fields() const { return fields_; }
  void Finish(const std::string& ptr) const {
    for (const auto& check : after_) check(r_, ptr);
  }

 private:
  template <class T>
  void Add(const char* key, bool required, T& field, Range range) {
    fields_.push_back({key, required, ExpectedOf<T>(range),
                       [this, &field, range](const Json& v, const std::string& p) {
                         ReadValue(r_, v, p, field, range);
                       }});
  }

  JsonReader& r_;
  std::vector<Field> fields_;
  std::vector<std::function<void(JsonReader&, const std::string&)>> after_;
};

// Reads `v` into `out` when it is a T within `range` (items of arrays each within it), reporting
// what is not. Arrays of a fixed size must have exactly that many items.
template <class T>
void ReadValue(JsonReader& r, const Json& v, const std::string& ptr, T& out, Range range) {
  if constexpr (std::is_same_v<T, bool>) {
    if (auto x = r.Boolean(v, ptr)) out = *x;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto x = r.String(v, ptr)) out = *x;
  } else if constexpr (std::is_floating_point_v<T>) {
    if (auto x = r.Number(v, ptr, range)) out = static_cast<T>(*x);
  } else if constexpr (std::is_integral_v<T>) {
    // the type's own limits too, so that the value fits
    Range fit = range;
    fit.lo = std::max(range.lo, static_cast<double>(std::numeric_limits<T>::min()));
    fit.hi = std::min(range.hi, static_cast<double>(std::numeric_limits<T>::max()));
    if (!r.Is(v, ptr, v.is_number_integer() && fit.Contains(v.get<double>()), range.Text(true)))
      return;
    out = v.get<T>();
  } else if constexpr (IsOptional<T>::value) {
    out.emplace();  // a key given sets the optional, whatever the value's problems
    ReadValue(r, v, ptr, *out, range);
  } else if constexpr (IsStdArray<T>::value) {
    if (!v.is_array()) return void(r.Is(v, ptr, false, ExpectedOf<T>(range)));
    if (v.size() != out.size()) {  // the count says more than "an array"
      const std::string n = std::to_string(v.size());
      return r.Error(ptr, ExpectedOf<T>(range),
                     "an array of " + n + (n == "1" ? " item" : " items"));
    }
    for (size_t i = 0; i < out.size(); ++i) ReadValue(r, v[i], Pointer(ptr, i), out[i], range);
  } else if constexpr (IsStdVector<T>::value) {
    if (!r.Is(v, ptr, v.is_array(), "an array")) return;
    out.assign(v.size(), typename T::value_type{});
    for (size_t i = 0; i < v.size(); ++i) ReadValue(r, v[i], Pointer(ptr, i), out[i], range);
  } else {
    static_assert(Visited<T>, "a field must be a number, boolean, string, array or visited struct");
    ReadObject(r, v, ptr, out);
  }
}

// Reads the object `v` into `s` by the fields s's Visit names.
template <Visited S>
void ReadObject(JsonReader& r, const Json& v, const std::string& ptr, S& s) {
  FieldCollector c(r);
  Visit(s, c);
  if (r.Object(v, ptr, c.fields())) c.Finish(ptr);
}

}  // namespace solobench::core
