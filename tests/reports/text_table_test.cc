#include "reports/text_table.h"

#include <gtest/gtest.h>

#include <sstream>

namespace solobench::reports {
namespace {

TEST(TextTable, PlainAlignsColumns) {
  TextTable t({"robot", "steps/s"});
  t.AddRow({"solo9", "41902"});
  t.AddRow({"solo12", "7"});
  std::ostringstream out;
  t.Print(out);
  EXPECT_EQ(out.str(),
            "robot   steps/s\n"
            "------  -------\n"
            "solo9     41902\n"
            "solo12        7\n");
}

TEST(TextTable, MarkdownPipeTable) {
  TextTable t({"robot", "survival"});
  t.AddRow({"solo9", "93.0±1.4 %"});
  std::ostringstream out;
  t.Print(out, true);
  // "±" counts as one column, so the rule is as wide as the cell
  EXPECT_EQ(out.str(),
            "| robot |   survival |\n"
            "| ----- | ---------: |\n"
            "| solo9 | 93.0±1.4 % |\n");
}

TEST(TextTable, RowWidthMustMatchHeader) {
  TextTable t({"a", "b"});
  EXPECT_THROW(t.AddRow({"only one"}), std::invalid_argument);
}

TEST(TextTable, Fmt) { EXPECT_EQ(Fmt("%.3f", 0.5), "0.500"); }

}  // namespace
}  // namespace solobench::reports
