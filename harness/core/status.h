// EpisodeStatus: how an episode ended, the one vocabulary of the simulation, the metrics, the
// result store and every report.
//
// An episode is `running` until a rule ends it: `survived` (it reached its duration), `fell`
// (a termination rule fired: a contact, the base height, the orientation), `diverged` (NaN or a
// blow-up in the physics or the policy) or `error` (an exception at the episode boundary). The
// store and the reports hold the names ToString gives; ParseStatus reads them back.
#pragma once

#include <optional>
#include <string_view>

namespace solobench::core {

enum class EpisodeStatus { kRunning, kSurvived, kFell, kDiverged, kError };

// "running", "survived", "fell", "diverged", "error".
const char* ToString(EpisodeStatus status);

// The status named `name` (as ToString writes it); nullopt for any other text.
std::optional<EpisodeStatus> ParseStatus(std::string_view name);

}  // namespace solobench::core
