// Golden-file matching for reporter tests (Catch2's approval tests, google/benchmark's
// reporter_output_test): the expected output lives in tests/reports/golden/, with placeholders
// where the text legitimately varies.
//
//   {{number}}   one number: -12, 3.5, 1e-07, nan, inf, -inf, null
//   {{anything}} any other name ({{commit}}, {{host}}, {{time}}): any text within one line,
//                as little as lets the rest of the line match
//
// Placeholders never span lines, so the match goes line by line and a failure names the line.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace solobench::reports::golden {

inline std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  if (!text.empty() && text.back() == '\n') lines.push_back("");  // a final newline counts
  return lines;
}

// Length of the number token at s[i], 0 when there is none.
inline size_t NumberLength(const std::string& s, size_t i) {
  for (const char* word : {"null", "-inf", "inf", "-nan", "nan"})
    if (s.compare(i, std::char_traits<char>::length(word), word) == 0)
      return std::char_traits<char>::length(word);
  size_t j = i;
  auto digits = [&] {
    const size_t start = j;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    return j > start;
  };
  if (j < s.size() && (s[j] == '-' || s[j] == '+')) ++j;
  if (!digits()) return 0;
  if (j < s.size() && s[j] == '.') {
    ++j;
    digits();
  }
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    const size_t mark = j++;
    if (j < s.size() && (s[j] == '-' || s[j] == '+')) ++j;
    if (!digits()) j = mark;  // "1e" is the number 1 followed by "e"
  }
  return j - i;
}

// Does one golden line match one actual line?
inline bool MatchLine(const std::string& golden, const std::string& actual) {
  std::function<bool(size_t, size_t)> match = [&](size_t g, size_t a) -> bool {
    if (g == golden.size()) return a == actual.size();
    if (golden.compare(g, 2, "{{") == 0) {
      const size_t close = golden.find("}}", g + 2);
      if (close != std::string::npos) {
        const std::string name = golden.substr(g + 2, close - g - 2);
        const size_t next = close + 2;
        if (name == "number") {
          const size_t n = NumberLength(actual, a);
          return n > 0 && match(next, a + n);
        }
        for (size_t end = a; end <= actual.size(); ++end)
          if (match(next, end)) return true;
        return false;
      }
    }
    return a < actual.size() && golden[g] == actual[a] && match(g + 1, a + 1);
  };
  return match(0, 0);
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Empty when actual matches the golden text, else where and how it differs.
inline std::string GoldenMismatch(const std::string& actual, const std::string& golden) {
  const auto want = SplitLines(golden), got = SplitLines(actual);
  for (size_t i = 0; i < std::max(want.size(), got.size()); ++i) {
    const std::string w = i < want.size() ? want[i] : "<end of golden>";
    const std::string a = i < got.size() ? got[i] : "<end of output>";
    if (i >= want.size() || i >= got.size() || !MatchLine(w, a))
      return "line " + std::to_string(i + 1) + "\n  golden: " + w + "\n  actual: " + a;
  }
  return "";
}

// Compares actual with tests/reports/golden/<name>; on a mismatch the actual output is written
// beside the test's temp files, so a changed format can be inspected and, when right, copied
// over the golden by hand with its placeholders restored.
inline ::testing::AssertionResult MatchesGolden(const std::string& actual,
                                                const std::string& name) {
  const std::string path = std::string(SOLOBENCH_SOURCE_DIR) + "/tests/reports/golden/" + name;
  const std::string golden = ReadText(path);
  const std::string mismatch =
      golden.empty() ? "missing golden file " + path : GoldenMismatch(actual, golden);
  if (mismatch.empty()) return ::testing::AssertionSuccess();
  const std::string out = ::testing::TempDir() + name + ".actual";
  std::ofstream(out, std::ios::binary) << actual;
  return ::testing::AssertionFailure() << name << ": " << mismatch << "\n  full output: " << out;
}

}  // namespace solobench::reports::golden
