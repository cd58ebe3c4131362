#include "harness/core/status.h"

namespace solobench::core {

namespace {
constexpr EpisodeStatus kAll[] = {EpisodeStatus::kRunning, EpisodeStatus::kSurvived,
                                  EpisodeStatus::kFell, EpisodeStatus::kDiverged,
                                  EpisodeStatus::kError};
}  // namespace

const char* ToString(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kRunning:
      return "running";
    case EpisodeStatus::kSurvived:
      return "survived";
    case EpisodeStatus::kFell:
      return "fell";
    case EpisodeStatus::kDiverged:
      return "diverged";
    case EpisodeStatus::kError:
      return "error";
  }
  return "unknown";
}

std::optional<EpisodeStatus> ParseStatus(std::string_view name) {
  for (EpisodeStatus s : kAll)
    if (name == ToString(s)) return s;
  return std::nullopt;
}

}  // namespace solobench::core
