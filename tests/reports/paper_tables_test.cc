#include "reports/paper_tables.h"

#include <gtest/gtest.h>

#include <cmath>

namespace solobench::reports {
namespace {

TEST(PaperTables, TableIIHasEveryCell) {
  EXPECT_EQ(PaperTableII().size(), 12u);  // 2 terrains x 3 gaits x 2 robots
  const auto cell = FindPaperTableII("irregular steps", "trot", "solo9");
  ASSERT_TRUE(cell);
  EXPECT_DOUBLE_EQ(cell->mean_pct, 93.04);
  EXPECT_DOUBLE_EQ(cell->std_pct, 1.58);
  EXPECT_DOUBLE_EQ(FindPaperTableII("uneven ground", "leap", "solo8")->mean_pct, 86.24);
  EXPECT_FALSE(FindPaperTableII("uneven ground", "leap", "solo12"));
}

TEST(PaperTables, TableIIIMatchesPushesNumerically) {
  EXPECT_EQ(PaperTableIII().size(), 12u);                         // 4 rows x 3 pushes
  const auto cell = FindPaperTableIII("solo9 fixed", 0.5 + 0.2);  // 0.7 by arithmetic
  ASSERT_TRUE(cell);
  EXPECT_DOUBLE_EQ(cell->mean_pct, 75.38);
  EXPECT_DOUBLE_EQ(FindPaperTableIII("solo8", 1.0)->std_pct, 6.84);
  const auto free = FindPaperTableIII("solo9 free", 0.5);
  ASSERT_TRUE(free);
  EXPECT_EQ(free->mean_pct, 0);
  EXPECT_TRUE(std::isnan(free->std_pct));  // the paper gives no spread
  EXPECT_FALSE(FindPaperTableIII("solo9", 0.6));
}

}  // namespace
}  // namespace solobench::reports
