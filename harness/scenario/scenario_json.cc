#include "harness/scenario/scenario_json.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "harness/core/json_reader.h"
#include "harness/scenario/scenario_fields.h"

namespace solobench::scenario {
namespace {

using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

// ---- value types ---------------------------------------------------------------------------

struct AnyVisitor {
  static constexpr bool kReads = false;
  template <class T>
  void operator()(const char*, T&) {}
  void Paths(const char*, Names&) {}
};

template <class T>
concept Section = requires(T& t, AnyVisitor& v) {
  Visit(t, v);
};

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

const Names& NamesOf(sim::TerrainKind) { return sim::TerrainKindNames(); }
const Names& NamesOf(sim::PushKind) { return sim::PushKindNames(); }
const Names& NamesOf(episode::CommandKind) { return episode::CommandKindNames(); }
const Names& NamesOf(RandomizationPreset) { return RandomizationPresetNames(); }
const Names& NamesOf(GroupKey) { return GroupKeyNames(); }

[[noreturn]] void Fail(const std::string& ptr, const std::string& expected, const Json& got) {
  throw std::invalid_argument((ptr.empty() ? "" : ptr + ": ") + "expected " + expected + ", got " +
                              DescribeValue(got));
}

std::string Child(const std::string& ptr, const std::string& key) { return ptr + PointerOf({key}); }

// ---- writing ----

Json Write(double x) { return x; }
Json Write(int x) { return x; }
Json Write(uint64_t x) { return x; }
Json Write(bool x) { return x; }
Json Write(const std::string& x) { return x; }
Json Write(const Json& x) { return x; }
template <class E>
requires std::is_enum_v<E> Json Write(E e) { return NamesOf(e).at(static_cast<size_t>(e)); }
Json Write(const sim::Distribution& d) {
  if (d.kind == sim::Distribution::Kind::kConstant) return d.lo;
  return Json{{"uniform", {d.lo, d.hi}}};
}
Json Write(const Eigen::Vector2d& p) { return Json::array({p.x(), p.y()}); }
template <class T, size_t N>
Json Write(const std::array<T, N>& xs);
template <class T>
Json Write(const std::vector<T>& xs);
template <Section T>
Json Write(const T& s);

class Writer {
 public:
  static constexpr bool kReads = false;
  template <class T>
  void operator()(const char* key, const T& value) {
    if constexpr (IsOptional<T>::value) {
      if (value) out[key] = Write(*value);
    } else {
      out[key] = Write(value);
    }
  }
  void Paths(const char* key, const Names& paths) {
    out[key] = paths.size() == 1 ? Json(paths[0]) : Json(paths);
  }
  Json out = Json::object();
};

template <class T, size_t N>
Json Write(const std::array<T, N>& xs) {
  Json out = Json::array();
  for (const auto& x : xs) out.push_back(Write(x));
  return out;
}
template <class T>
Json Write(const std::vector<T>& xs) {
  Json out = Json::array();
  for (const auto& x : xs) out.push_back(Write(x));
  return out;
}
template <Section T>
Json Write(const T& s) {
  Writer w;
  Visit(const_cast<T&>(s), w);  // visitors only read through a Writer
  return w.out;
}

// ---- reading ----

void Read(const Json& j, const std::string& p, double& out) {
  if (!j.is_number()) Fail(p, "number", j);
  out = j.get<double>();
}
void Read(const Json& j, const std::string& p, int& out) {
  const bool ok = j.is_number_integer() && j.get<int64_t>() >= std::numeric_limits<int>::min() &&
                  j.get<int64_t>() <= std::numeric_limits<int>::max();
  if (!ok) Fail(p, "integer", j);
  out = j.get<int>();
}
void Read(const Json& j, const std::string& p, uint64_t& out) {
  if (!j.is_number_integer() || j.get<int64_t>() < 0) Fail(p, "integer >= 0", j);
  out = j.get<uint64_t>();
}
void Read(const Json& j, const std::string& p, bool& out) {
  if (!j.is_boolean()) Fail(p, "boolean", j);
  out = j.get<bool>();
}
void Read(const Json& j, const std::string& p, std::string& out) {
  if (!j.is_string()) Fail(p, "string", j);
  out = j.get<std::string>();
}
void Read(const Json& j, const std::string&, Json& out) { out = j; }
template <class E>
requires std::is_enum_v<E>
void Read(const Json& j, const std::string& p, E& out) {
  const Names& names = NamesOf(out);
  for (size_t i = 0; i < names.size(); ++i) {
    if (j == names[i]) return void(out = static_cast<E>(i));
  }
  Fail(p, "one of " + core::QuotedList(names), j);
}
void Read(const Json& j, const std::string& p, sim::Distribution& out) {
  const std::string expected =
      "a number, {\"constant\": v}, {\"uniform\": [lo, hi]} or "
      "{\"symmetric\": m}";
  if (j.is_number()) return void(out = sim::Distribution::Constant(j.get<double>()));
  if (!j.is_object() || j.size() != 1) Fail(p, expected, j);
  const std::string key = j.begin().key();
  const Json& v = j.begin().value();
  const std::string vp = Child(p, key);
  if (key == "constant") {
    if (!v.is_number()) Fail(vp, "number", v);
    out = sim::Distribution::Constant(v.get<double>());
  } else if (key == "uniform") {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() || v[0] > v[1])
      Fail(vp, "[lo, hi] with lo <= hi", v);
    out = sim::Distribution::Uniform(v[0].get<double>(), v[1].get<double>());
  } else if (key == "symmetric") {
    if (!v.is_number() || v.get<double>() < 0) Fail(vp, "number >= 0", v);
    out = sim::Distribution::Uniform(-v.get<double>(), v.get<double>());
  } else {
    Fail(p, expected, j);
  }
}
void Read(const Json& j, const std::string& p, Eigen::Vector2d& out) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    Fail(p, "[x, y]", j);
  out = {j[0].get<double>(), j[1].get<double>()};
}
template <class T, size_t N>
void Read(const Json& j, const std::string& p, std::array<T, N>& out);
template <class T>
void Read(const Json& j, const std::string& p, std::vector<T>& out);
template <Section T>
void Read(const Json& j, const std::string& p, T& out);

class Reader {
 public:
  static constexpr bool kReads = true;
  Reader(const Json& in, std::string ptr) : in_(in), ptr_(std::move(ptr)) {}

  template <class T>
  void operator()(const char* key, T& field) {
    const Json* v = Take(key);
    if (v == nullptr) return;
    if constexpr (IsOptional<T>::value) {
      field.emplace();
      Read(*v, Child(ptr_, key), *field);
    } else {
      Read(*v, Child(ptr_, key), field);
    }
  }

  void Paths(const char* key, Names& out) {
    const Json* v = Take(key);
    if (v == nullptr) return;
    const std::string p = Child(ptr_, key);
    const Json list = v->is_array() ? *v : Json::array({*v});
    out.clear();
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string ptr = list[i].is_string() ? NormalizePointer(list[i]) : "";
      if (ptr.empty()) Fail(v->is_array() ? Child(p, std::to_string(i)) : p, "a path", list[i]);
      out.push_back(ptr);
    }
  }

  // Every key of the object must have been asked for.
  void Finish() const {
    std::string list;
    for (const auto& k : keys_) list += (list.empty() ? "" : ", ") + k;
    for (const auto& [key, value] : in_.items()) {
      if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
        throw std::invalid_argument(Child(ptr_, key) + ": expected one of the keys " + list +
                                    ", got unknown key " + Json(key).dump());
      }
    }
  }

 private:
  const Json* Take(const char* key) {
    keys_.push_back(key);
    const auto it = in_.find(key);
    return it == in_.end() ? nullptr : &*it;
  }

  const Json& in_;
  std::string ptr_;
  Names keys_;
};

template <class T, size_t N>
void Read(const Json& j, const std::string& p, std::array<T, N>& out) {
  if (!j.is_array() || j.size() != N) Fail(p, "an array of " + std::to_string(N) + " items", j);
  for (size_t i = 0; i < N; ++i) Read(j[i], Child(p, std::to_string(i)), out[i]);
}
template <class T>
void Read(const Json& j, const std::string& p, std::vector<T>& out) {
  if (!j.is_array()) Fail(p, "an array", j);
  out.assign(j.size(), T{});
  for (size_t i = 0; i < j.size(); ++i) Read(j[i], Child(p, std::to_string(i)), out[i]);
}
template <Section T>
void Read(const Json& j, const std::string& p, T& out) {
  if (!j.is_object()) Fail(p, "an object", j);
  Reader r(j, p);
  Visit(out, r);
  r.Finish();
}

}  // namespace

const Names& RandomizationPresetNames() {
  static const Names names = {"none", "paper_table_i"};
  return names;
}

const Names& GroupKeyNames() {
  static const Names names = {"robot", "variant", "gait", "condition"};
  return names;
}

sim::RandomizationSpec PresetValues(RandomizationPreset preset) {
  return preset == RandomizationPreset::kPaperTableI ? sim::RandomizationSpec::PaperTableI()
                                                     : sim::RandomizationSpec{};
}

std::string DescribeValue(const Json& value) {
  const std::string text = value.dump();
  if (value.is_primitive() || text.size() <= 40) return text;
  const std::string n = std::to_string(value.size());
  return value.is_array() ? "an array of " + n + " items" : "an object with " + n + " keys";
}

std::string NormalizePointer(const std::string& path) {
  if (path.empty()) return "";
  if (path[0] == '/') {
    for (size_t i = 0; i < path.size(); ++i) {
      if (path[i] == '~' && (i + 1 == path.size() || (path[i + 1] != '0' && path[i + 1] != '1')))
        return "";
    }
    return path;
  }
  Names tokens;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    tokens.push_back(path.substr(start, dot - start));
    if (tokens.back().empty()) return "";
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return PointerOf(tokens);
}

Names PointerTokens(const std::string& pointer) {
  Names tokens;
  for (size_t i = 0; i < pointer.size(); ++i) {
    if (pointer[i] == '/') {
      tokens.emplace_back();
    } else if (pointer[i] == '~' && i + 1 < pointer.size()) {
      tokens.back() += pointer[++i] == '1' ? '/' : '~';
    } else {
      tokens.back() += pointer[i];
    }
  }
  return tokens;
}

std::string PointerOf(const Names& tokens) {
  std::string out;
  for (const auto& t : tokens) {
    out += '/';
    for (char c : t) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  }
  return out;
}

bool IsArrayIndex(const std::string& token) {
  return !token.empty() && token.size() <= 9 &&
         token.find_first_not_of("0123456789") == std::string::npos &&
         (token == "0" || token[0] != '0');
}

void SetAtPointer(Json* doc, const std::string& pointer, const Json& value) {
  const Json::json_pointer target(pointer);
  for (auto p = target.parent_pointer(); !p.empty(); p = p.parent_pointer()) {
    if (doc->contains(p) && !(*doc)[p].is_structured()) (*doc)[p] = Json::object();
  }
  (*doc)[target] = value;
}

template <class S>
Json ToJson(const S& section) {
  return Write(section);
}

template <class S>
S FromJson(const Json& json) {
  S section;
  Read(json, "", section);
  return section;
}

template <>
ScenarioSpec FromJson<ScenarioSpec>(const Json& json) {
  if (!json.is_object()) Fail("", "an object", json);
  Json doc = json;
  doc.erase("$schema");
  // policies inherit what they leave out from policy
  const auto policies = doc.find("policies");
  if (policies != doc.end() && policies->is_array()) {
    const Json base = doc.value("policy", Json::object());
    for (Json& entry : *policies) {
      if (!entry.is_object() || !base.is_object()) continue;
      Json merged = base;
      for (const auto& [key, value] : entry.items()) merged[key] = value;
      entry = merged;
    }
  }
  ScenarioSpec spec;
  Read(doc, "", spec);
  return spec;
}

// The sections and items the header promises.
#define SOLOBENCH_SECTION(T)         \
  template Json ToJson<T>(const T&); \
  template T FromJson<T>(const Json&);
SOLOBENCH_SECTION(RobotEntry)
SOLOBENCH_SECTION(PolicyOverride)
SOLOBENCH_SECTION(episode::PolicySpec)
SOLOBENCH_SECTION(sim::UnevenSpec)
SOLOBENCH_SECTION(sim::StepsSpec)
SOLOBENCH_SECTION(sim::RampSpec)
SOLOBENCH_SECTION(sim::StairsSpec)
SOLOBENCH_SECTION(sim::TerrainSpec)
SOLOBENCH_SECTION(episode::CommandSegment)
SOLOBENCH_SECTION(episode::WaypointSpec)
SOLOBENCH_SECTION(episode::CommandSpec)
SOLOBENCH_SECTION(sim::PushSpec)
SOLOBENCH_SECTION(sim::Distribution)
SOLOBENCH_SECTION(RandomizationSection)
SOLOBENCH_SECTION(sim::TerminationSpec)
SOLOBENCH_SECTION(metrics::MetricOptions)
SOLOBENCH_SECTION(OutputSpec)
SOLOBENCH_SECTION(RenderSection)
SOLOBENCH_SECTION(GridAxis)
SOLOBENCH_SECTION(RandomParam)
SOLOBENCH_SECTION(RandomSweep)
SOLOBENCH_SECTION(SweepSpec)
#undef SOLOBENCH_SECTION
template Json ToJson<ScenarioSpec>(const ScenarioSpec&);

}  // namespace solobench::scenario
