// Golden digests: a small run of every shipped scenario gives the rows it gave when the digests
// were recorded, bit for bit. Refactors must keep them; a change that means to move numbers
// (physics, metrics) updates tests/e2e/data/golden_digests.txt in the same commit and says why:
//   SOLOBENCH_UPDATE_GOLDEN=1 build/tests/e2e_tests --gtest_filter='Golden*'
// The run is shortened (one repeat, one episode per group, 2 s, metrics from 1 s) by --set and
// --episodes, which keeps every robot, variant, gait, policy and sweep condition of the file.
// The scenario test writes the file anew and the training test appends to it, so update with
// both (the filter above), scenarios first.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/core/hash.h"
#include "harness/run/result_store.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
const fs::path kSource = SOLOBENCH_SOURCE_DIR;
const fs::path kGolden = kSource / "tests/e2e/data/golden_digests.txt";

// Every field of every stored row except wall time, doubles to 17 significant digits (which
// round-trips them exactly), one line per row in store order.
std::string RowsText(const fs::path& store_file) {
  solobench::run::ResultStore store(store_file, solobench::run::ResultStore::Mode::kReadOnly);
  std::ostringstream s;
  auto real = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  for (const auto& r : store.Records()) {
    s << r.job_hash << '|' << r.scenario << '|' << r.robot << '|' << r.variant << '|' << r.gait
      << '|' << r.policy << '|' << r.condition << '|' << r.condition_label << '|' << r.repeat << '|'
      << r.episode << '|' << r.seed << '|' << solobench::core::ToString(r.status) << '|' << r.reason
      << '|' << real(r.end_time_s);
    for (const auto& [name, value] : r.metrics) s << '|' << name << '=' << real(value);
    s << '\n';
  }
  return s.str();
}

// Characters on a line as a terminal shows them (UTF-8 continuation bytes take no column).
size_t Columns(const std::string& line) {
  return static_cast<size_t>(std::count_if(line.begin(), line.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

struct Golden {
  std::string digest;
  size_t rows = 0;
};

// "DIGEST ROWS FILE" lines, FILE relative to the source tree.
std::map<std::string, Golden> ReadGolden() {
  std::map<std::string, Golden> out;
  std::ifstream in(kGolden);
  std::string digest, file;
  size_t rows;
  while (in >> digest >> rows >> file) out[file] = {digest, rows};
  return out;
}

std::vector<std::string> ShippedScenarios() {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(kSource / "scenarios")) {
    if (e.path().extension() != ".json" || e.path().parent_path().filename() == "schema" ||
        e.path().string().ends_with(".baseline.json"))  // a check baseline, not a scenario
      continue;
    files.push_back(fs::relative(e.path(), kSource).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Golden, EveryShippedScenarioGivesItsRecordedRows) {
  const bool update = std::getenv("SOLOBENCH_UPDATE_GOLDEN") != nullptr;
  const auto golden = ReadGolden();
  const fs::path tmp = solobench::testing::ProcessTempDir("solobench_golden_");
  std::ostringstream updated;
  const auto files = ShippedScenarios();
  ASSERT_GE(files.size(), 15u) << "the shipped scenarios were not found under " << kSource;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const fs::path out = tmp / fs::path(file).replace_extension("");
    const std::string cmd =
        std::string(SOLOBENCH_BINARY) + " run " + (kSource / file).string() + " --out " +
        out.string() +
        " --episodes 1 --set repeats=1 --set duration_s=2 --set metrics.steady_start_s=1 -j 2 > " +
        (tmp / "log").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    // the table printed after the run fits a 120-column terminal
    std::ifstream log(tmp / "log");
    for (std::string line; std::getline(log, line);)
      if (line.rfind("|", 0) == 0) {
        EXPECT_LE(Columns(line), 120u) << line;
      }
    const std::string rows = RowsText(out / "results.sqlite");
    const size_t n = std::count(rows.begin(), rows.end(), '\n');
    const std::string digest = solobench::core::HashHex(rows);
    updated << digest << ' ' << n << ' ' << file << '\n';
    if (update) continue;
    const auto it = golden.find(file);
    ASSERT_NE(it, golden.end()) << "no golden digest recorded for " << file;
    EXPECT_EQ(n, it->second.rows);
    EXPECT_EQ(digest, it->second.digest) << "rows of " << file << " changed";
  }
  if (update) {
    std::ofstream(kGolden) << updated.str();
    std::printf("wrote %s\n", kGolden.c_str());
  } else {
    size_t scenarios = 0;
    for (const auto& [file, g] : golden) scenarios += file.rfind("train:", 0) != 0;
    EXPECT_EQ(scenarios, files.size()) << "a recorded scenario no longer exists";
  }
}

// A few ARS iterations of two shipped training configs (one per foot space), shortened so that
// they take seconds: the trained numbers are the learning code's golden output.
TEST(Golden, ShortTrainingRunsGiveTheirRecordedNumbers) {
  const bool update = std::getenv("SOLOBENCH_UPDATE_GOLDEN") != nullptr;
  const auto golden = ReadGolden();
  const fs::path tmp = solobench::testing::ProcessTempDir("solobench_golden_train_");
  for (const std::string file :
       {"robots/solo9/policies/trot/config.json", "robots/solo8/policies/crawl/config.json"}) {
    SCOPED_TRACE(file);
    std::ifstream in(kSource / file);
    nlohmann::ordered_json config = nlohmann::ordered_json::parse(in);
    config.erase("init_from");  // the parent chain is the shipped policies' history, not needed
    config["iterations"] = 2;
    config["threads"] = 2;
    config["ars"]["num_directions"] = 2;
    config["ars"]["top_directions"] = 2;
    config["rollout_s"] = 1.0;
    config["eval_s"] = 1.0;
    config["eval_every"] = 1;
    config["eval_episodes"] = 2;
    const fs::path dir = tmp / fs::path(file).parent_path().filename();
    fs::create_directories(dir);
    std::ofstream(dir / "config.json") << config.dump(2);
    const std::string cmd = std::string(SOLOBENCH_BINARY) + " train --config " +
                            (dir / "config.json").string() + " --out " + (dir / "out").string() +
                            " > " + (dir / "log").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream ck_in(dir / "out/checkpoint.json");
    const auto ck = nlohmann::ordered_json::parse(ck_in);
    nlohmann::ordered_json numbers = {
        {"theta", ck["theta"]}, {"normalizer", ck["normalizer"]}, {"best", ck["best"]}};
    for (const auto& row : ck["curve"])  // wall time and throughput left out
      numbers["curve"].push_back({row[0], row[1], row[2], row[3], row[4], row[5]});
    const std::string digest = solobench::core::HashHex(numbers.dump());
    const std::string key = "train:" + file;
    if (update) {
      std::ofstream(kGolden, std::ios::app) << digest << " 1 " << key << '\n';
      continue;
    }
    const auto it = golden.find(key);
    ASSERT_NE(it, golden.end()) << "no golden digest recorded for " << key;
    EXPECT_EQ(digest, it->second.digest) << "training numbers of " << file << " changed";
  }
}

}  // namespace
