#include "reports/baseline.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "harness/core/json_reader.h"

namespace solobench::reports {

namespace {

using core::Json;
using core::Range;

// A number as JSON: NaN and infinities, which JSON lacks, as null.
Json Num(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json ChecksJson(const std::map<std::string, MetricCheck>& checks) {
  Json out = Json::object();
  for (const auto& [name, c] : checks) {
    Json one = {{"kind", c.rate ? "rate" : "continuous"}, {"abs", c.abs}};
    if (!c.rate) one["rel"] = c.rel;
    out[name] = one;
  }
  return out;
}

class BaselineReader {
 public:
  BaselineReader(const std::string& file, Baseline& b) : r_(file), b_(b) {}
  core::JsonReader& reader() { return r_; }

  void Root(const Json& v) {
    core::FieldCollector c(r_);
    std::string format;
    int version = 0;
    c.Required("format", format);
    c.Required("version", version, Range::Closed(1, 1));
    c.Custom("provenance", true, "an object", [this](auto& p, auto& pp) { Provenance(p, pp); });
    c.Custom("scenarios", true, "an object {name: protocol hash}", [this](auto& s, auto& sp) {
      r_.Map(s, sp, [this](const std::string& name, const Json& h, const std::string& hp) {
        if (auto hash = r_.String(h, hp, true)) b_.scenarios[name] = *hash;
      });
    });
    c("significance", b_.significance, Range{0, 1, true, true});
    c.Custom("checks", false, "an object {metric: check}",
             [this](auto& s, auto& sp) { Checks(s, sp, &b_.checks); });
    c.Custom("groups", true, "an array of groups", [this](auto& g, auto& gp) {
      if (!r_.Is(g, gp, g.is_array(), "an array of groups")) return;
      r_.Array(g, gp, [this](const Json& e, const std::string& ep) { Group(e, ep); });
    });
    if (!r_.Object(v, "", c.fields())) return;
    if (v.contains("format") && format != "solobench-baseline")
      r_.Error("/format", "\"solobench-baseline\"", core::Describe(v["format"]));
  }

 private:
  void Provenance(const Json& v, const std::string& p) {
    core::FieldCollector c(r_);
    c("commit", b_.commit);
    c("date", b_.date);
    c("command", b_.command);
    c("episodes_per_group", b_.episodes_per_group, Range::AtLeast(0));
    r_.Object(v, p, c.fields());
  }

  void Checks(const Json& v, const std::string& p, std::map<std::string, MetricCheck>* out) {
    r_.Map(v, p, [&](const std::string& name, const Json& e, const std::string& ep) {
      MetricCheck m;
      std::string kind = "continuous";
      core::FieldCollector c(r_);
      c.OneOf("kind", kind, {"rate", "continuous"});
      c("abs", m.abs, Range::AtLeast(0));
      c("rel", m.rel, Range::AtLeast(0));
      if (!r_.Object(e, ep, c.fields())) return;
      m.rate = kind == "rate";
      (*out)[name] = m;
    });
  }

  void Group(const Json& v, const std::string& p) {
    BaselineGroup g;
    core::FieldCollector c(r_);
    c.Required("group", g.key);
    c.Required("episodes", g.episodes, Range::AtLeast(0));
    c.Required("survived", g.survived, Range::AtLeast(0));
    c.Custom("metrics", true, "an object {metric: [mean, std, n]}", [&](auto& m, auto& mp) {
      r_.Map(m, mp, [&](const std::string& name, const Json& t, const std::string& tp) {
        if (auto s = Triple(t, tp)) g.metrics[name] = *s;
      });
    });
    c.Custom("checks", false, "an object {metric: check}",
             [&](auto& s, auto& sp) { Checks(s, sp, &g.checks); });
    if (!r_.Object(v, p, c.fields())) return;
    if (g.survived > g.episodes)
      r_.Error(Pointer(p, "survived"), "at most the group's episodes",
               std::to_string(g.survived) + " of " + std::to_string(g.episodes));
    for (const auto& other : b_.groups) {
      if (other.key == g.key)
        r_.Error(Pointer(p, "group"), "a group not listed before", "\"" + g.key + "\"");
    }
    b_.groups.push_back(std::move(g));
  }

  static std::string Pointer(const std::string& p, const std::string& key) {
    return core::Pointer(p, key);
  }

  std::optional<metrics::SampleSummary> Triple(const Json& t, const std::string& p) {
    const std::string expected = "[mean, std, n]: numbers or null, and a whole n >= 0";
    bool ok = t.is_array() && t.size() == 3 && (t[0].is_number() || t[0].is_null()) &&
              (t[1].is_number() || t[1].is_null()) && t[2].is_number_integer() &&
              t[2].get<long>() >= 0;
    if (!r_.Is(t, p, ok, expected)) return std::nullopt;
    metrics::SampleSummary s;
    s.mean = t[0].is_null() ? metrics::kNaN : t[0].get<double>();
    s.std = t[1].is_null() ? metrics::kNaN : t[1].get<double>();
    s.n = t[2].get<long>();
    return s;
  }

  core::JsonReader r_;
  Baseline& b_;
};

}  // namespace

const std::map<std::string, MetricCheck>& DefaultChecks() {
  // rates: a drop of more than 5 points (10 for the gait label, which flickers between walk and
  // unknown on a few strides); tracking errors: 2 cm/s and 0.02 rad/s, a fifth of the competence
  // bars; radius and CoT: 15 % of the baseline
  static const std::map<std::string, MetricCheck> checks = {
      {"survival", {true, 0.05, 0}},
      {"gait_match", {true, 0.10, 0}},
      {"forward_speed_error_m_s", {false, 0.02, 0}},
      {"yaw_rate_error_rad_s", {false, 0.02, 0}},
      {"turning_radius_m", {false, 0, 0.15}},
      {"cost_of_transport", {false, 0, 0.15}},
  };
  return checks;
}

const BaselineGroup* Baseline::Find(const std::string& key) const {
  for (const auto& g : groups)
    if (g.key == key) return &g;
  return nullptr;
}

const MetricCheck* Baseline::CheckFor(const BaselineGroup& group, const std::string& metric) const {
  if (const auto it = group.checks.find(metric); it != group.checks.end()) return &it->second;
  if (const auto it = checks.find(metric); it != checks.end()) return &it->second;
  return nullptr;
}

std::string GroupLabel(const AggregateRow& row) {
  std::string out;
  for (const auto& [column, value] : row.keys) out += (out.empty() ? "" : " ") + value;
  return out;
}

Baseline BaselineFromRows(const std::vector<AggregateRow>& rows,
                          const std::map<std::string, MetricCheck>& checks) {
  Baseline b;
  b.checks = checks;
  for (const AggregateRow& row : rows) {
    BaselineGroup g;
    g.key = GroupLabel(row);
    g.episodes = row.episodes;
    g.survived = row.status.survived;
    for (const auto& [name, check] : checks) {
      if (name == "survival") continue;
      if (const MetricSummary* m = row.FindMetric(name))
        g.metrics[name] = {m->mean, m->std, m->count};
    }
    b.episodes_per_group = std::max(b.episodes_per_group, row.episodes);
    b.groups.push_back(std::move(g));
  }
  return b;
}

Baseline ParseBaseline(const std::string& text, const std::string& file) {
  Baseline b;
  BaselineReader reader(file, b);
  core::Names duplicates;
  Json root;
  try {
    root = core::ParseJson(text, &duplicates);
  } catch (const core::JsonTextError& e) {
    throw std::runtime_error(file + ": expected valid JSON, got " + e.what());
  }
  for (const auto& d : duplicates) reader.reader().Error(d, "a key given once", "a duplicate");
  if (reader.reader().Is(root, "", root.is_object(), "a JSON object at the top level"))
    reader.Root(root);
  reader.reader().ThrowIfErrors();
  return b;
}

Baseline LoadBaseline(const std::filesystem::path& file) {
  std::string error;
  const std::string text = core::ReadText(file.string(), &error);
  if (!error.empty())
    throw std::runtime_error(file.string() + ": expected a readable baseline file, got " + error);
  return ParseBaseline(text, file.string());
}

std::string BaselineText(const Baseline& b) {
  Json head = Json::object();
  head["format"] = "solobench-baseline";
  head["version"] = 1;
  head["provenance"] = {{"commit", b.commit},
                        {"date", b.date},
                        {"command", b.command},
                        {"episodes_per_group", b.episodes_per_group}};
  head["scenarios"] = Json(b.scenarios);
  head["significance"] = b.significance;
  head["checks"] = ChecksJson(b.checks);
  std::ostringstream out;
  std::string text = head.dump(2);
  text.pop_back();  // the closing brace: the groups go before it
  while (!text.empty() && text.back() == '\n') text.pop_back();
  out << text << ",\n  \"groups\": [\n";
  for (size_t i = 0; i < b.groups.size(); ++i) {
    const BaselineGroup& g = b.groups[i];
    Json line = {{"group", g.key}, {"episodes", g.episodes}, {"survived", g.survived}};
    Json m = Json::object();
    for (const auto& [name, s] : g.metrics) m[name] = Json::array({Num(s.mean), Num(s.std), s.n});
    line["metrics"] = m;
    if (!g.checks.empty()) line["checks"] = ChecksJson(g.checks);
    out << "    " << line.dump() << (i + 1 < b.groups.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
  return out.str();
}

}  // namespace solobench::reports
