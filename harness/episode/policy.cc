#include "harness/episode/policy.h"

#include <map>
#include <mutex>
#include <stdexcept>

namespace solobench::episode {

namespace {

std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, PolicyFactory>& Registry() {
  static std::map<std::string, PolicyFactory> r;
  return r;
}

}  // namespace

void RegisterPolicyBackend(const std::string& name, PolicyFactory factory) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  Registry()[name] = std::move(factory);
}

std::vector<std::string> PolicyBackendNames() {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  std::vector<std::string> names;
  for (const auto& [n, f] : Registry()) names.push_back(n);
  return names;
}

std::unique_ptr<Policy> MakePolicy(const PolicySpec& spec, const sim::RobotModel& model) {
  PolicyFactory factory;
  {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    auto it = Registry().find(spec.backend);
    if (it != Registry().end()) factory = it->second;
  }
  if (!factory) {
    std::string allowed;
    for (const auto& n : PolicyBackendNames()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown policy backend \"" + spec.backend +
                                "\" (allowed: " + allowed + ")");
  }
  return factory(spec, model);
}

}  // namespace solobench::episode
