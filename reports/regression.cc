#include "reports/regression.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "reports/junit_reporter.h"
#include "reports/text_table.h"

namespace solobench::reports {

namespace {

std::string Pct(double fraction) { return Fmt("%.0f %%", 100 * fraction); }
std::string Value(double x) { return std::isnan(x) ? "n/a" : Fmt("%.4g", x); }
std::string PText(double p) {
  if (std::isnan(p)) return "no test";
  return p < 0.001 ? Fmt("p = %.1e", p) : Fmt("p = %.3f", p);
}

metrics::Direction DirectionOf(const std::string& metric) {
  if (metric == "survival" || metric == "gait_match") return metrics::Direction::kHigherIsBetter;
  for (const auto& info : metrics::MetricCatalog())
    if (info.name == metric) return info.direction;
  return metrics::Direction::kNeither;
}

// The sign of a change that counts as worse: +1 when higher is worse, -1 when lower is, 0 when
// either way is (a metric with no better direction).
int WorseSign(const std::string& metric) {
  switch (DirectionOf(metric)) {
    case metrics::Direction::kHigherIsBetter:
      return -1;
    case metrics::Direction::kLowerIsBetter:
      return 1;
    default:
      return 0;
  }
}

// The test of a rate, its verdict left to Decide.
CheckResult CompareRate(const std::string& group, const std::string& metric, long k_base,
                        long n_base, long k, long n, const MetricCheck& check, double confidence) {
  CheckResult r;
  r.group = group;
  r.metric = metric;
  r.rate = true;
  r.n_baseline = n_base;
  r.n = n;
  if (n_base == 0 || n == 0) return r;
  const metrics::ProportionTest t = metrics::TwoProportionTest(k, n, k_base, n_base, confidence);
  r.baseline = t.p2;
  r.value = t.p1;
  r.low = t.ci1.low;
  r.high = t.ci1.high;
  r.baseline_low = t.ci2.low;
  r.baseline_high = t.ci2.high;
  r.p_value = t.p_value;
  const double drop = t.p2 - t.p1;
  r.beyond = std::fabs(drop) > check.abs;
  r.worse = drop > 0 ? 1 : drop < 0 ? -1 : 0;
  return r;
}

// The test of a continuous metric, its verdict left to Decide.
CheckResult CompareMean(const std::string& group, const std::string& metric,
                        const metrics::SampleSummary& base, const metrics::SampleSummary& run,
                        const MetricCheck& check, double confidence) {
  CheckResult r;
  r.group = group;
  r.metric = metric;
  r.n_baseline = base.n;
  r.n = run.n;
  r.baseline = base.mean;
  r.value = run.mean;
  // too few values to tell a change from the episodes' spread: not judged
  if (base.n < kMinValues || run.n < kMinValues || std::isnan(base.mean) || std::isnan(run.mean))
    return r;
  const metrics::MeanTest t = metrics::WelchTestFromSummary(run, base, confidence);
  r.p_value = t.p_value;
  r.low = r.value + (t.diff_low - t.diff);
  r.high = r.value + (t.diff_high - t.diff);
  const double change = run.mean - base.mean;
  r.beyond = std::fabs(change) > std::max(check.abs, check.rel * std::fabs(base.mean));
  const int worse_sign = WorseSign(metric);
  r.worse = worse_sign == 0 ? (change != 0 ? 1 : 0)
                            : (change * worse_sign > 0 ? 1
                               : change != 0           ? -1
                                                       : 0);
  return r;
}

std::string Message(const CheckResult& r, const MetricCheck& check) {
  const std::string head = r.group + " " + r.metric + " ";
  if (std::isnan(r.p_value))
    return head + "not judged: " + std::to_string(r.n) + " values against " +
           std::to_string(r.n_baseline) + " (at least " + std::to_string(kMinValues) + " a side)";
  const char* rel = r.value < r.baseline ? " < " : r.value > r.baseline ? " > " : " = ";
  // a rate with its interval: "80 % [71, 87]"
  auto rate = [](double x, double lo, double hi) {
    return Pct(x) + " [" + Fmt("%.0f", 100 * lo) + ", " + Fmt("%.0f", 100 * hi) + "]";
  };
  std::string text =
      head + (r.rate ? rate(r.value, r.low, r.high) : Value(r.value)) + rel + "baseline " +
      (r.rate ? rate(r.baseline, r.baseline_low, r.baseline_high) : Value(r.baseline)) + " (";
  if (!r.rate)
    text += "allowed ±" + Value(std::max(check.abs, check.rel * std::fabs(r.baseline))) + ", ";
  text += PText(r.p_value);
  if (r.p_adjusted != r.p_value) text += ", adjusted " + Fmt("%.3g", r.p_adjusted);
  if (r.rate)
    text += ", " + std::to_string(r.n) + " vs " + std::to_string(r.n_baseline) + " episodes";
  return text + "; " + ToString(r.verdict) + ")";
}

// Benjamini and Hochberg's adjustment of the tests' p-values (the step-up rule for a false
// discovery rate): the k-th smallest of m is multiplied by m / k, and the adjusted values are
// made non-decreasing from the largest down. When nothing changed every discovery is false, so
// the chance of any false alarm is then the rate itself.
void AdjustForMultipleTests(std::vector<CheckResult>& results) {
  std::vector<CheckResult*> tested;
  for (auto& r : results)
    if (!std::isnan(r.p_value)) tested.push_back(&r);
  std::sort(tested.begin(), tested.end(),
            [](const CheckResult* a, const CheckResult* b) { return a->p_value < b->p_value; });
  const double m = static_cast<double>(tested.size());
  double running = 1.0;
  for (size_t k = tested.size(); k-- > 0;) {
    running = std::min(running, m / static_cast<double>(k + 1) * tested[k]->p_value);
    tested[k]->p_adjusted = running;
  }
}

// Worst first: regressions, improvements, the rest.
int Rank(Verdict v) {
  switch (v) {
    case Verdict::kRegressed:
      return 0;
    case Verdict::kImproved:
      return 1;
    case Verdict::kWithin:
      return 2;
    default:
      return 3;
  }
}

}  // namespace

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kRegressed:
      return "regressed";
    case Verdict::kImproved:
      return "improved";
    case Verdict::kWithin:
      return "within tolerance";
    default:
      return "skipped";
  }
}

CheckSummary CompareWithBaseline(const std::vector<AggregateRow>& rows, const Baseline& baseline,
                                 double confidence) {
  std::map<std::string, const AggregateRow*> by_label;
  for (const auto& row : rows) by_label[GroupLabel(row)] = &row;
  std::vector<std::string> missing;
  for (const auto& g : baseline.groups)
    if (!by_label.count(g.key)) missing.push_back("\"" + g.key + "\"");
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw std::invalid_argument("the baseline's groups " + list +
                                " are not in this run (did the suite change? --update-baseline "
                                "writes a new baseline)");
  }
  CheckSummary s;
  std::vector<MetricCheck> used;  // the check of each result, for its message
  for (const auto& [label, row] : by_label) {
    const BaselineGroup* g = baseline.Find(label);
    if (!g) {
      CheckResult r;
      r.group = label;
      r.metric = "(group)";
      r.message = label + ": not in the baseline, not compared";
      s.results.push_back(r);
      used.emplace_back();
      continue;
    }
    std::map<std::string, MetricCheck> checks = baseline.checks;
    for (const auto& [m, c] : g->checks) checks[m] = c;
    for (const auto& [metric, check] : checks) {
      used.push_back(check);
      if (metric == "survival") {
        s.results.push_back(CompareRate(label, metric, g->survived, g->episodes,
                                        row->status.survived, row->episodes, check, confidence));
        continue;
      }
      const auto base = g->metrics.find(metric);
      const MetricSummary* now = row->FindMetric(metric);
      if (base == g->metrics.end() || !now) {
        used.pop_back();
        continue;
      }
      const metrics::SampleSummary run{now->mean, now->std, now->count};
      if (check.rate) {
        // a per-episode 0/1 metric: its mean over n values is k / n
        const auto k = [](const metrics::SampleSummary& x) {
          return std::isnan(x.mean) ? 0L : std::lround(x.mean * static_cast<double>(x.n));
        };
        s.results.push_back(CompareRate(label, metric, k(base->second), base->second.n, k(run),
                                        run.n, check, confidence));
      } else {
        s.results.push_back(CompareMean(label, metric, base->second, run, check, confidence));
      }
    }
  }
  AdjustForMultipleTests(s.results);
  for (size_t i = 0; i < s.results.size(); ++i) {
    CheckResult& r = s.results[i];
    if (r.metric == "(group)") continue;
    const bool found = !std::isnan(r.p_adjusted) && r.p_adjusted < baseline.significance;
    r.verdict = std::isnan(r.p_value)  ? Verdict::kSkipped
                : !(found && r.beyond) ? Verdict::kWithin
                : r.worse > 0          ? Verdict::kRegressed
                                       : Verdict::kImproved;
    r.message = Message(r, used[i]);
  }
  std::stable_sort(s.results.begin(), s.results.end(), [](const auto& a, const auto& b) {
    if (Rank(a.verdict) != Rank(b.verdict)) return Rank(a.verdict) < Rank(b.verdict);
    const double pa = std::isnan(a.p_value) ? 2 : a.p_value,
                 pb = std::isnan(b.p_value) ? 2 : b.p_value;
    return pa < pb;
  });
  for (const auto& r : s.results) {
    s.regressions += r.verdict == Verdict::kRegressed;
    s.improvements += r.verdict == Verdict::kImproved;
  }
  return s;
}

void WriteCheckJUnit(const CheckSummary& s, const std::string& suite, std::ostream& out) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"solobench check\" tests=\"" << s.results.size() << "\" failures=\""
      << s.regressions << "\">\n"
      << "  <testsuite name=\"" << XmlEscape(suite) << "\" tests=\"" << s.results.size()
      << "\" failures=\"" << s.regressions << "\">\n";
  for (const auto& r : s.results) {
    out << "    <testcase classname=\"" << XmlEscape(r.group) << "\" name=\"" << XmlEscape(r.metric)
        << "\">";
    if (r.verdict == Verdict::kRegressed) {
      out << "<failure message=\"" << XmlEscape(r.message) << "\"/>";
    } else if (r.verdict == Verdict::kSkipped) {
      out << "<skipped message=\"" << XmlEscape(r.message) << "\"/>";
    } else {
      out << "<system-out>" << XmlEscape(r.message) << "</system-out>";
    }
    out << "</testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
}

void WriteCheckMarkdown(const CheckSummary& s, const Baseline& b, std::ostream& out) {
  out << "## solobench check: "
      << (s.regressions
              ? std::to_string(s.regressions) + " regression" + (s.regressions > 1 ? "s" : "")
              : std::string("no regression"))
      << (s.improvements ? ", " + std::to_string(s.improvements) + " improved" : "") << "\n\n"
      << "Against the baseline of commit "
      << (b.commit.empty() ? "unknown" : b.commit.substr(0, 12))
      << (b.date.empty() ? "" : " (" + b.date + ")") << ", " << b.groups.size()
      << " groups. Worst first; a regression needs both a change beyond the metric's tolerance "
         "and a test that finds it at a false discovery rate of "
      << b.significance << " over every test of the run (Benjamini-Hochberg).\n\n";
  TextTable t(
      {"verdict", "group", "metric", "run", "baseline", "p", "adjusted p", "n (run / baseline)"});
  t.SetAlign(1, TextTable::Align::kLeft);
  t.SetAlign(2, TextTable::Align::kLeft);
  for (const auto& r : s.results) {
    if (r.verdict == Verdict::kSkipped && r.metric != "(group)") continue;
    t.AddRow({ToString(r.verdict), r.group, r.metric, r.rate ? Pct(r.value) : Value(r.value),
              r.rate ? Pct(r.baseline) : Value(r.baseline),
              std::isnan(r.p_value) ? "–" : Fmt("%.3g", r.p_value),
              std::isnan(r.p_adjusted) ? "–" : Fmt("%.3g", r.p_adjusted),
              std::to_string(r.n) + " / " + std::to_string(r.n_baseline)});
  }
  t.Print(out, /*markdown=*/true);
}

}  // namespace solobench::reports
