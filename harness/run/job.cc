#include "harness/run/job.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "harness/sim/rng.h"

namespace solobench::run {

namespace {

uint64_t Fnv1a(const std::string& s, uint64_t basis) {
  uint64_t h = basis;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Results version: bump when the meaning of stored numbers changes (physics, metrics), so old
// rows are not mistaken for current ones on --resume.
constexpr const char* kResultsVersion = "solobench-results-1";

}  // namespace

std::string HashHex(const std::string& bytes) {
  const uint64_t a = Fnv1a(bytes, 14695981039346656037ULL);
  uint64_t mix = Fnv1a(bytes, 0x84222325cbf29ce4ULL) ^ bytes.size();
  const uint64_t b = sim::SplitMix64(mix);
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return hex;
}

uint64_t EpisodeSeed(uint64_t scenario_seed, int repeat, int episode) {
  return sim::DeriveSeed(
             {scenario_seed, static_cast<uint64_t>(repeat), static_cast<uint64_t>(episode)}) >>
         1;
}

void FinalizeJob(EpisodeJob& job) {
  std::string key = kResultsVersion;
  for (const std::string* part : {&job.scenario_hash, &job.model_hash, &job.robot, &job.variant,
                                  &job.gait, &job.policy_json, &job.condition}) {
    key += '\x1f';
    key += *part;
  }
  key += '\x1f' + std::to_string(job.repeat) + '\x1f' + std::to_string(job.episode) + '\x1f' +
         std::to_string(job.seed);
  job.hash = HashHex(key);
}

std::string ModelHash(const sim::RobotModel& model) {
  return HashHex(ReadFile(model.spec.dir / "robot.json") + '\x1f' + ReadFile(model.spec.urdf));
}

}  // namespace solobench::run
