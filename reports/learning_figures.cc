#include "reports/plots_internal.h"

#include <cmath>

namespace solobench::reports::detail {

Figure LearningFigure(const std::vector<LearningCurve>& curves, const std::string& title) {
  Figure f;
  f.title = title.empty() ? "learning curves" : title;
  std::vector<std::string> items;
  std::vector<double> xs, ys;
  for (const auto& c : curves) {
    const auto* it = Column(c.table, "iteration");
    const auto* mean = Column(c.table, "mean_reward");
    const auto* best = Column(c.table, "best_reward");
    if (!it || !mean || it->empty()) {
      f.skipped.push_back(c.label + ": no iteration, mean_reward samples");
      continue;
    }
    const int i = BeginBlock(f, c.label + " (iteration mean_reward best_reward)");
    for (size_t k = 0; k < it->size(); ++k) {
      f.data << Num((*it)[k]) << " " << Num((*mean)[k]) << " " << Num(best ? (*best)[k] : NAN)
             << "\n";
      xs.push_back((*it)[k]);
      ys.push_back((*mean)[k]);
      if (best) ys.push_back((*best)[k]);
    }
    const std::string colour = std::to_string(f.series.size() + 1);
    const std::string src = "data index " + std::to_string(i);
    items.push_back(src + " using 1:2 with lines lw 1.5 lc " + colour + " title " +
                    Quote(c.label + " mean reward"));
    if (best)
      items.push_back(src + " using 1:3 with lines lw 1 dt 2 lc " + colour + " title " +
                      Quote(c.label + " best reward"));
    f.series.push_back(c.label);
  }
  f.body.push_back("set xlabel \"iteration\"");
  f.body.push_back("set ylabel \"reward\"");
  f.body.push_back("set key outside right top");
  FixDegenerateRange(f, "x", xs);
  FixDegenerateRange(f, "y", ys);
  f.body.push_back(JoinPlot(items));
  return f;
}

}  // namespace solobench::reports::detail
