#include "reports/html_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/reports/fixtures.h"

namespace solobench::reports {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

fs::path TestDir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / ("solobench_html_" + std::string(info->name()) +
                                                    "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A 2 x 2 RGB PNG, a stand-in for a rendered still.
const unsigned char kPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd,
    0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8,
    0xcf, 0xc0, 0x00, 0x44, 0x0c, 0x60, 0xf2, 0x3f, 0x00, 0x1b, 0xf2, 0x03, 0xfd, 0xf3, 0xe7,
    0x4b, 0xb1, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

void WritePng(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(kPng), sizeof kPng);
}

// The fixture's records with hex job hashes, one hostile reason, and a results folder with a
// kept trajectory and renders: a still of one failed episode, a general still, a video.
struct Results {
  fs::path dir;
  std::vector<metrics::EpisodeRecord> records;
  std::string failed_hash;
};

Results MakeResults() {
  Results r;
  r.dir = TestDir();
  r.records = fixtures::Records();
  for (size_t i = 0; i < r.records.size(); ++i) {
    char hash[40];
    std::snprintf(hash, sizeof hash, "%08x%024zx", static_cast<unsigned>(0x9e3779b1u * (i + 1)), i);
    r.records[i].job_hash = hash;
  }
  for (auto& rec : r.records)
    if (rec.status == core::EpisodeStatus::kFell && r.failed_hash.empty()) {
      r.failed_hash = rec.job_hash;
      rec.reason = "<script>alert('x')</script> & \"more\"";
    }
  const fs::path traj = r.dir / "trajectories";
  fs::create_directories(traj);
  std::ofstream index(traj / "index.csv");
  WriteTrajectoryIndexHeader(index);
  metrics::Trajectory t;
  for (int k = 0; k < 60; ++k) {
    metrics::TrajectorySample s;
    s.t_s = 0.02 * k;
    s.p_WR = Eigen::Vector3d(0.5 * std::sin(0.04 * k), 0.5 * (1 - std::cos(0.04 * k)), 0.24);
    s.w_WB_W.z() = 1.2;
    s.cmd_yaw_rate_rad_s = 1.2;
    t.samples.push_back(s);
  }
  std::ofstream csv(traj / (r.records[0].job_hash + ".csv"));
  WriteTrajectoryCsv(t, csv);
  WriteTrajectoryIndexLine(r.records[0], r.records[0].job_hash + ".csv", index);
  WritePng(r.dir / "renders" / ("solo8_push=1.0_" + r.failed_hash.substr(0, 8) + "_fell.png"));
  WritePng(r.dir / "renders" / "overview" / "solo9_trot_start.png");
  std::ofstream(r.dir / "renders" / "solo9_trot_circle.mp4") << "not really a video";
  std::ofstream(r.dir / "renders" / "notes.txt") << "not a render";
  return r;
}

RunContext Context() {
  RunContext c;
  c.solobench_version = "0.1.0";
  c.git_commit = "0123456789abcdef";
  c.git_dirty = true;
  c.host = "bench-host";
  c.command_line = "solobench run scenarios/ci/quick.json --out 'a b'";
  c.scenarios.emplace_back();
  c.scenarios.back().name = "push_sweep";
  c.scenarios.back().hash = "feedface";
  c.seeds = {7};
  return c;
}

HtmlReport Write(const Results& r, bool plots = true) {
  HtmlReportRequest request;
  request.results_dir = r.dir;
  request.plots = plots && GnuplotAvailable();
  request.run_provenance = {
      R"({"start_time_utc":"2024-05-01T12:00:00Z","git_commit":"0123456789abcdef0000","host":"h<1>","command_line":"solobench run x.json"})",
      "not json"};
  return WriteHtmlReport(r.records, Context(), request, r.dir / "html");
}

TEST(HtmlReport, EscapesAndCaptions) {
  EXPECT_EQ(HtmlEscape("<a href=\"x\">Tom & Jerry's</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; Jerry&#39;s&lt;/a&gt;");
  EXPECT_EQ(CaptionFromFileName("solo9_trot_push=0.5-ep3.png"), "solo9 trot push=0.5-ep3");
  EXPECT_EQ(CaptionFromFileName("fell/solo8_0.png"), "fell: solo8 0");
}

TEST(HtmlReport, HoldsTablesProvenanceRendersAndFailedEpisodes) {
  const Results r = MakeResults();
  const HtmlReport report = Write(r, /*plots=*/false);
  EXPECT_EQ(report.index, r.dir / "html" / "index.html");
  const std::string html = Slurp(report.index);

  // tables: survival mean ± std over repeats with its interval, counts, metrics
  EXPECT_TRUE(Contains(html, "<th>survival (%)</th><th>95 % CI</th>")) << html;
  EXPECT_TRUE(Contains(html,
                       "<td>push_sweep</td><td>solo8</td><td>default</td><td>trot</td>"
                       "<td>push=1.0</td><td class=\"num\">6</td><td class=\"num\">2</td>"
                       "<td class=\"num\">50.00 ± 23.57</td>"))
      << html;
  EXPECT_TRUE(Contains(html, "yaw_rate_mae_rad_s (rad/s, ↓)"));

  // provenance: the context and one line per run, with a broken run row kept as unknown
  EXPECT_TRUE(Contains(html, "0123456789abcdef (dirty)"));
  EXPECT_TRUE(Contains(html, "solobench run scenarios/ci/quick.json --out &#39;a b&#39;"));
  EXPECT_TRUE(Contains(html, "<td>h&lt;1&gt;</td>"));
  EXPECT_TRUE(Contains(html, "<td>2024-05-01T12:00:00Z</td>"));
  EXPECT_TRUE(Contains(html, "<td>unknown</td>"));

  // failed episodes: every one in the table, the hostile reason escaped, its still shown
  EXPECT_EQ(Count(html, "<tr class=\"failed\">"), 4u);
  EXPECT_TRUE(
      Contains(html, "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;more&quot;"));
  EXPECT_FALSE(Contains(html, "<script>alert"));
  EXPECT_TRUE(Contains(html, "Stills of failed episodes"));
  EXPECT_EQ(Count(html, r.failed_hash.substr(0, 8) + "_fell.png"), 2u) << "renders and gallery";

  // renders: copied, captioned from names, the video as <video>, other files left out
  EXPECT_EQ(report.renders.size(), 3u);
  for (const auto& f : report.renders) EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_TRUE(fs::exists(r.dir / "html" / "renders" / "overview" / "solo9_trot_start.png"));
  EXPECT_TRUE(Contains(html, "<figcaption>overview: solo9 trot start</figcaption>"));
  EXPECT_TRUE(Contains(
      html, "<video controls preload=\"metadata\" src=\"renders/solo9_trot_circle.mp4\">"));
  EXPECT_TRUE(Contains(html, "src=\"renders/solo8_push%3D1.0_"));
  EXPECT_FALSE(Contains(html, "notes.txt"));

  // self-contained: nothing fetched from anywhere
  EXPECT_FALSE(Contains(html, "http:"));
  EXPECT_FALSE(Contains(html, "https:"));
  EXPECT_FALSE(Contains(html, "<link"));
  EXPECT_FALSE(Contains(html, "<script src"));
  EXPECT_FALSE(Contains(html, "@import"));
}

TEST(HtmlReport, ShowsThePlotsAsSvgBesideTheirData) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (apt install gnuplot-nox)";
  const Results r = MakeResults();
  const HtmlReport report = Write(r);
  const std::string html = Slurp(report.index);
  ASSERT_FALSE(report.plots.empty());
  for (const auto& p : report.plots) {
    EXPECT_EQ(p.svg.parent_path(), r.dir / "html" / "plots");
    EXPECT_TRUE(Contains(html, "<img src=\"plots/" + p.svg.filename().string() + "\"")) << p.svg;
    for (const auto& f : p.Files()) EXPECT_TRUE(fs::exists(f)) << f;
  }
  EXPECT_TRUE(Contains(html, "plots/survival_push_sweep.svg"));
  EXPECT_TRUE(Contains(html, "plots/yaw_rate_push_sweep_trot_push_0.5.svg"));
  EXPECT_TRUE(Contains(html, "plots/base_path_push_sweep_trot_push_0.5.svg"));
}

// Chromium on PATH under one of its usual names; empty when there is none.
std::string FindChromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const ProcessResult r = RunProcess({"sh", "-c", std::string("command -v ") + name});
    if (r.exit_status == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
  }
  return "";
}

ProcessResult Chromium(const std::string& chromium, const fs::path& profile,
                       const std::vector<std::string>& extra, const fs::path& page) {
  std::vector<std::string> argv = {"timeout",
                                   "120",
                                   chromium,
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--disable-quic",
                                   "--no-first-run",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--user-data-dir=" + profile.string(),
                                   "--enable-logging=stderr",
                                   "--v=0"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back("file://" + fs::absolute(page).string());
  return RunProcess(argv);
}

// Lines where the page spoke: console messages and uncaught exceptions.
std::string ConsoleLines(const std::string& log) {
  std::istringstream in(log);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (Contains(line, ":CONSOLE") || Contains(line, "Uncaught")) out += line + "\n";
  return out;
}

uint32_t BigEndian32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

TEST(HtmlReport, LoadsInHeadlessChromiumWithEveryImageAndNoConsoleErrors) {
  const std::string chromium = FindChromium();
  if (chromium.empty())
    GTEST_SKIP() << "Chromium is not installed (apt install chromium); the page was not opened";
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (apt install gnuplot-nox)";
  const Results r = MakeResults();
  const HtmlReport report = Write(r);
  const std::string html = Slurp(report.index);
  const size_t images = Count(html, "<img ");
  ASSERT_GE(images, 5u) << "plots and stills";
  const fs::path profile = r.dir / "chromium_profile";
  fs::create_directories(profile);

  // the page's own check: every <img> decoded (naturalWidth > 0) once the page loaded
  const ProcessResult dom = Chromium(chromium, profile, {"--dump-dom"}, report.index);
  ASSERT_EQ(dom.exit_status, 0) << dom.err;
  const std::string verdict = "ok " + std::to_string(images) + "/" + std::to_string(images);
  EXPECT_TRUE(Contains(dom.out, "data-image-check=\"" + verdict + "\""))
      << "expected " << verdict << "; dumped DOM starts:\n"
      << dom.out.substr(0, 400);
  EXPECT_TRUE(Contains(dom.out, "<title>solobench report [" + verdict + "]</title>"));
  EXPECT_EQ(ConsoleLines(dom.err), "");

  // a screenshot of the asked size
  const fs::path shot = r.dir / "screenshot.png";
  const ProcessResult s =
      Chromium(chromium, profile, {"--screenshot=" + shot.string(), "--window-size=1280,2000"},
               report.index);
  ASSERT_EQ(s.exit_status, 0) << s.err;
  EXPECT_EQ(ConsoleLines(s.err), "");
  ASSERT_TRUE(fs::exists(shot));
  const std::string png = Slurp(shot);
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian32(png, 16), 1280u);
  EXPECT_EQ(BigEndian32(png, 20), 2000u);
}

TEST(HtmlReport, ABrokenImageIsCaughtByThePageCheck) {
  const std::string chromium = FindChromium();
  if (chromium.empty())
    GTEST_SKIP() << "Chromium is not installed (apt install chromium); the page was not opened";
  const Results r = MakeResults();
  const HtmlReport report = Write(r, /*plots=*/false);
  // corrupt a copied still: the check must name it
  std::ofstream(r.dir / "html" / "renders" / "overview" / "solo9_trot_start.png") << "junk";
  const fs::path profile = r.dir / "chromium_profile";
  fs::create_directories(profile);
  const ProcessResult dom = Chromium(chromium, profile, {"--dump-dom"}, report.index);
  ASSERT_EQ(dom.exit_status, 0) << dom.err;
  EXPECT_TRUE(
      Contains(dom.out, "data-image-check=\"broken: renders/overview/solo9_trot_start.png\""))
      << dom.out.substr(0, 400);
}

}  // namespace
}  // namespace solobench::reports
