#include "harness/run/job.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "harness/core/hash.h"
#include "harness/core/rng.h"

namespace solobench::run {

namespace {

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

uint64_t EpisodeSeed(uint64_t scenario_seed, int repeat, int episode) {
  return core::DeriveSeed(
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
  job.job_hash = core::HashHex(key);
}

std::string ModelHash(const sim::RobotModel& model) {
  return core::HashHex(ReadFile(model.spec.dir / "robot.json") + '\x1f' +
                       ReadFile(model.spec.urdf));
}

}  // namespace solobench::run
