#include "harness/scenario/scenario_load.h"

#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

#include "harness/core/json_reader.h"
#include "harness/scenario/scenario_checks.h"
#include "harness/scenario/scenario_json.h"
#include "harness/scenario/schema_check.h"
#include "harness/scenario/sweep.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

using core::Join;

bool Under(const std::string& ptr, const std::string& prefix) {
  return ptr == prefix || ptr.rfind(prefix + "/", 0) == 0;
}

// Something that wrote part of the document: a file of the chain, or one --set override.
struct Source {
  std::string name;  // how lines name it: the file's path, or "--set PATH=VALUE"
  fs::path dir;      // relative policy files resolve against it
  Json doc;          // a file's document, or the override's value
  std::string at;    // --set only: the pointer it sets
  bool is_set = false;
  bool applied = false;  // --set only: its path was valid and it was written
  std::map<std::string, std::pair<int, int>> spans;  // pointer -> preorder (first, last)

  // Preorder positions of every value, in file order (ordered_json keeps it).
  void Index(const Json& v, const std::string& ptr, int* next) {
    const int first = (*next)++;
    if (v.is_object()) {
      for (const auto& [key, child] : v.items()) Index(child, ptr + PointerOf({key}), next);
    } else if (v.is_array()) {
      for (size_t i = 0; i < v.size(); ++i) Index(v[i], ptr + "/" + std::to_string(i), next);
    }
    spans[ptr] = {first, *next - 1};
  }
  void Index() {
    int next = 0;
    Index(doc, at, &next);
  }
};

// An issue with the source it is charged to, when known before attribution.
struct Found {
  Issue issue;
  int source = -1;  // -1: find it from the document
};

class Loader {
 public:
  Loader(const fs::path& file, const LoadOptions& options) : file_(file), options_(options) {}

  std::vector<std::string> Run(std::optional<LoadedScenario>* out) {
    if (!ReadChain()) return Lines();
    Merge();
    ApplySets();
    ResolvePolicyFiles();
    std::vector<Issue> issues;
    std::optional<ScenarioSpec> spec = CheckDocument(doc_, options_.robots_dir, &issues);
    CheckSweep(doc_, options_.robots_dir, &issues);
    for (auto& issue : issues) found_.push_back({issue, -1});
    if (!found_.empty()) return Lines();
    *out = LoadedScenario{file_, {}, doc_, options_.robots_dir, *spec};
    for (const auto& s : sources_) {
      if (!s.is_set) (*out)->chain.push_back(s.name);
    }
    return {};
  }

 private:
  // The file and each file it extends; false when one cannot be used.
  bool ReadChain() {
    fs::path path = file_;
    std::vector<fs::path> seen;
    while (true) {
      Source s{path.string(), fs::absolute(path).parent_path(), {}, "", false, false, {}};
      const int index = static_cast<int>(sources_.size());
      std::string error;
      // scenarios are a few kilobytes; a 1 MiB bound keeps a hostile file's parse, its schema
      // check and its copies (about 25 bytes of memory per byte of file) small
      constexpr std::uintmax_t kMaxScenarioBytes = 1u << 20;
      const std::string text = core::ReadText(path.string(), &error, kMaxScenarioBytes);
      if (!error.empty()) return Report(index, s, "", "a readable scenario file", error);
      Names duplicates;
      try {
        s.doc = core::ParseJson(text, &duplicates);
      } catch (const core::JsonTextError& e) {
        return Report(index, s, "", "valid JSON", e.what());
      }
      for (const auto& ptr : duplicates) {
        found_.push_back({{ptr, "each key once per object", "a duplicate key"}, index});
      }
      if (!s.doc.is_object()) {
        return Report(index, s, "", "an object at the top level", DescribeValue(s.doc));
      }
      seen.push_back(fs::weakly_canonical(path));
      s.Index();
      const auto extends = s.doc.find("extends");
      sources_.push_back(s);
      if (extends == s.doc.end()) return true;
      if (!extends->is_string() || extends->get<std::string>().empty()) {
        return Report(index, "/extends", "a path of a scenario file, relative to this one",
                      DescribeValue(*extends));
      }
      const fs::path next = (path.parent_path() / extends->get<std::string>()).lexically_normal();
      if (std::count(seen.begin(), seen.end(), fs::weakly_canonical(next)) > 0) {
        Names cycle;
        for (const auto& src : sources_) cycle.push_back(src.name);
        cycle.push_back(next.string());
        return Report(index, "/extends", "a file not already in the extends chain",
                      extends->dump() + " (" + Join(cycle, " -> ") + ")");
      }
      std::error_code ec;
      if (!fs::is_regular_file(next, ec)) {
        return Report(index, "/extends", "a readable scenario file",
                      extends->dump() + " (no file " + next.string() + ")");
      }
      path = next;
    }
  }

  // Records an issue charged to source `index`; false, so that callers can stop with it.
  bool Report(int index, const Source& s, const std::string& ptr, const std::string& expected,
              const std::string& got) {
    sources_.push_back(s);
    return Report(index, ptr, expected, got);
  }
  bool Report(int index, const std::string& ptr, const std::string& expected,
              const std::string& got) {
    found_.push_back({{ptr, expected, got}, index});
    return false;
  }

  // Objects merge key by key, the nearer file winning; anything else replaces.
  static void MergeInto(Json& base, const Json& over) {
    if (!base.is_object() || !over.is_object()) {
      base = over;
      return;
    }
    for (const auto& [key, value] : over.items()) {
      if (base.contains(key)) {
        MergeInto(base[key], value);
      } else {
        base[key] = value;
      }
    }
  }

  void Merge() {
    doc_ = Json::object();
    for (auto s = sources_.rbegin(); s != sources_.rend(); ++s) MergeInto(doc_, s->doc);
    doc_.erase("extends");
  }

  // Overrides whose path is bad are reported and skipped; the document is checked anyway.
  void ApplySets() {
    for (const std::string& arg : options_.sets) {
      const int index = static_cast<int>(sources_.size());
      sources_.push_back({"--set " + arg, fs::current_path(), {}, "", true, false, {}});
      const size_t eq = arg.find('=');
      const std::string path = arg.substr(0, eq);
      const std::string at = NormalizePointer(path);
      if (eq == std::string::npos) {
        Report(index, "", "PATH=VALUE", Json(arg).dump());
        continue;
      }
      if (at.empty()) {
        Report(index, "", "a JSON pointer or dotted path before '='", Json(path).dump());
        continue;
      }
      // JSON when it parses, else the text itself: terrain.kind=steps
      const std::string text = arg.substr(eq + 1);
      Json value = Json::parse(text, nullptr, false);
      if (value.is_discarded()) value = text;
      if (!CanSet(index, PointerTokens(at))) continue;
      SetAtPointer(&doc_, at, value);
      Source& s = sources_.back();
      s.doc = value;
      s.at = at;
      s.applied = true;
      s.Index();
    }
  }

  // Whether `tokens` names a key the schema allows, through arrays that exist.
  bool CanSet(int index, const Names& tokens) {
    const ScenarioSchema& schema = ScenarioSchema::Get();
    if (tokens[0] == "extends") {
      return Report(index, "/extends", "a key other than extends (resolved before --set)",
                    "\"extends\"");
    }
    const Json* cur = &doc_;  // null once the path leaves the document (objects get created)
    for (size_t i = 0; i < tokens.size(); ++i) {
      const Names prefix(tokens.begin(), tokens.begin() + i + 1);
      const Names parent(tokens.begin(), tokens.begin() + i);
      const std::string& token = tokens[i];
      const Json parent_node = schema.NodeAt(parent).value_or(Json::object());
      if (parent_node.contains("items")) {
        if (cur == nullptr || !cur->is_array()) {
          return Report(index, PointerOf(parent), "an array to index into",
                        cur == nullptr ? "missing key" : DescribeValue(*cur));
        }
        if (!IsArrayIndex(token) || std::stoul(token) >= cur->size()) {
          return Report(index, PointerOf(prefix),
                        "an index below " + std::to_string(cur->size()) + " (the array's length)",
                        Json(token).dump());
        }
        cur = &(*cur)[std::stoul(token)];
      } else if (!schema.NodeAt(prefix)) {
        const Names keys = ScenarioSchema::Keys(parent_node);
        return Report(index, PointerOf(prefix),
                      keys.empty()
                          ? "no member here (" + ScenarioSchema::Expected(parent_node) + ")"
                          : "one of the keys " + Join(keys, ", "),
                      "unknown key " + Json(token).dump());
      } else {
        cur = cur != nullptr && cur->is_object() && cur->contains(token) ? &(*cur)[token] : nullptr;
      }
    }
    return true;
  }

  // Which source wrote `ptr` last: the latest override under which it lies, else the nearest
  // file that has it.
  int SourceOf(const std::string& ptr) const {
    for (int i = static_cast<int>(sources_.size()) - 1; i >= 0; --i) {
      if (sources_[i].applied && Under(ptr, sources_[i].at)) return i;
    }
    for (size_t i = 0; i < sources_.size(); ++i) {
      if (!sources_[i].is_set && sources_[i].spans.count(ptr) > 0) return static_cast<int>(i);
    }
    return 0;
  }

  // Relative policy files resolve against the folder of the file that wrote them.
  void ResolvePolicyFiles() {
    Names ptrs = {"/policy/file"};
    if (doc_.contains("policies") && doc_["policies"].is_array()) {
      for (size_t i = 0; i < doc_["policies"].size(); ++i)
        ptrs.push_back("/policies/" + std::to_string(i) + "/file");
    }
    for (const auto& ptr : ptrs) {
      const Json::json_pointer jp(ptr);
      if (!doc_.contains(jp) || !doc_[jp].is_string()) continue;
      const fs::path file = doc_[jp].get<std::string>();
      if (file.empty() || file.is_absolute()) continue;
      doc_[jp] = (sources_[SourceOf(ptr)].dir / file).lexically_normal().string();
    }
  }

  // Sort key: source, position in it, missing keys after their object's members.
  std::tuple<int, int, int, int> Place(Found& f) const {
    std::string ptr = f.issue.pointer;
    int missing = 0;
    if (f.source < 0) {
      // the nearest value that exists in the document stands for a missing key
      while (!ptr.empty() && !doc_.contains(Json::json_pointer(ptr))) {
        ptr = ptr.substr(0, ptr.rfind('/'));
        missing = 1;
      }
      f.source = SourceOf(ptr);
    }
    const auto& spans = sources_[f.source].spans;
    const auto it = spans.find(ptr);
    const int pos = it == spans.end() ? 0 : missing ? it->second.second : it->second.first;
    return {f.source, pos, missing, f.issue.order};
  }

  std::vector<std::string> Lines() {
    std::vector<std::pair<std::tuple<int, int, int, int>, size_t>> order;
    for (size_t i = 0; i < found_.size(); ++i) order.push_back({Place(found_[i]), i});
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> lines;
    for (const auto& [key, i] : order) {
      const Found& f = found_[i];
      lines.push_back(sources_[f.source].name + ": " +
                      (f.issue.pointer.empty() ? "" : f.issue.pointer + ": ") + "expected " +
                      f.issue.expected + ", got " + f.issue.got);
    }
    return lines;
  }

  fs::path file_;
  const LoadOptions& options_;
  std::vector<Source> sources_;
  std::vector<Found> found_;
  Json doc_;
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> lines)
    : std::runtime_error(Join(lines, "\n")), lines_(std::move(lines)) {}

LoadedScenario LoadScenario(const fs::path& file, const LoadOptions& options) {
  std::optional<LoadedScenario> loaded;
  std::vector<std::string> lines = Loader(file, options).Run(&loaded);
  if (!lines.empty()) throw ScenarioError(std::move(lines));
  return std::move(*loaded);
}

std::vector<std::string> CheckScenarioFile(const fs::path& file, const LoadOptions& options) {
  std::optional<LoadedScenario> loaded;
  return Loader(file, options).Run(&loaded);
}

sim::SimulationSpec SimulationSpecFor(const ScenarioSpec& spec, const std::string& variant) {
  sim::SimulationSpec sim;
  sim.physics_dt_s = 1.0 / spec.physics_hz;
  sim.decimation = spec.physics_hz / spec.control_hz;
  sim.variant = variant;
  sim.terrain = spec.terrain;
  sim.randomization = spec.randomization.values;
  sim.pushes = spec.disturbances;
  sim.termination = spec.termination;
  sim.spawn_clearance_m = spec.spawn_clearance_m;
  sim.solver_iterations = spec.solver_iterations;
  return sim;
}

namespace {

// The `policies` entry for `robot` and `gait`: the first that matches; -1 for `policy`.
int PolicyEntry(const ScenarioSpec& spec, const std::string& robot, const std::string& gait) {
  for (size_t i = 0; i < spec.policies.size(); ++i) {
    const auto& o = spec.policies[i];
    if ((o.robot.empty() || o.robot == robot) && (o.gait.empty() || o.gait == gait))
      return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

episode::PolicySpec PolicyFor(const ScenarioSpec& spec, const std::string& robot,
                              const std::string& gait) {
  const int entry = PolicyEntry(spec, robot, gait);
  episode::PolicySpec policy = entry < 0 ? spec.policy : spec.policies[entry].policy;
  policy.file = Replace(Replace(policy.file, "{robot}", robot), "{gait}", gait);
  return policy;
}

std::string PolicyPointer(const ScenarioSpec& spec, const std::string& robot,
                          const std::string& gait) {
  const int entry = PolicyEntry(spec, robot, gait);
  return entry < 0 ? "/policy" : "/policies/" + std::to_string(entry);
}

}  // namespace solobench::scenario
