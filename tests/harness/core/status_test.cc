#include "harness/core/status.h"

#include <gtest/gtest.h>

namespace solobench::core {
namespace {

TEST(EpisodeStatus, NamesAreTheStoredVocabulary) {
  EXPECT_STREQ(ToString(EpisodeStatus::kRunning), "running");
  EXPECT_STREQ(ToString(EpisodeStatus::kSurvived), "survived");
  EXPECT_STREQ(ToString(EpisodeStatus::kFell), "fell");
  EXPECT_STREQ(ToString(EpisodeStatus::kDiverged), "diverged");
  EXPECT_STREQ(ToString(EpisodeStatus::kError), "error");
}

TEST(EpisodeStatus, ParseReadsBackEveryNameAndRefusesOthers) {
  for (auto s : {EpisodeStatus::kRunning, EpisodeStatus::kSurvived, EpisodeStatus::kFell,
                 EpisodeStatus::kDiverged, EpisodeStatus::kError})
    EXPECT_EQ(ParseStatus(ToString(s)), s);
  EXPECT_EQ(ParseStatus("Survived"), std::nullopt);
  EXPECT_EQ(ParseStatus(""), std::nullopt);
  EXPECT_EQ(ParseStatus("survived "), std::nullopt);
}

}  // namespace
}  // namespace solobench::core
