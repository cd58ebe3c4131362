// Internal to the plots: each figure is first built as a Figure (reports/trajectory_figures.cc,
// aggregate_figures.cc, learning_figures.cc), then drawn (reports/gnuplot_script.cc). The
// public functions (reports/plots.cc) pair the two; PlotResults builds the figures itself so
// that it can leave out an empty one instead of throwing as the Plot* functions do.
#pragma once

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reports/aggregate.h"
#include "reports/plots.h"
#include "reports/trajectory_csv.h"

namespace solobench::reports::detail {

// A figure before it is drawn: the script's body (inside the terminal loop) and its data.
struct Figure {
  std::string title;
  std::vector<std::string> body;  // gnuplot commands, the last one the plot command
  std::ostringstream data;        // BASE.dat
  int blocks = 0;                 // data blocks written so far (gnuplot's `index`)
  std::vector<std::string> series;
  std::vector<std::string> skipped;
};

// --- writing and drawing a figure (reports/gnuplot_script.cc) ---

// A gnuplot double-quoted string literal: backslash escapes are interpreted inside.
std::string Quote(const std::string& text);

std::string Num(double v);

// A data-file comment line: no newline may escape it.
std::string Comment(const std::string& text);

// Starts a data block; returns its gnuplot index.
int BeginBlock(Figure& f, const std::string& what);

// gnuplot warns ("empty x range") and pads by itself when every value is equal; an explicit
// range around the value says the same without the warning.
void FixDegenerateRange(Figure& f, const char* axis, const std::vector<double>& values);

std::string JoinPlot(const std::vector<std::string>& items);

const std::vector<double>* Column(const SeriesTable& t, const std::string& name);

PlotResult Draw(Figure& f, const std::filesystem::path& dir, const std::string& base,
                const PlotOptions& options);

PlotResult DrawOrThrow(Figure& f, const char* what, const std::filesystem::path& dir,
                       const std::string& base, const PlotOptions& options);

// --- the figures; an empty title gives each its default ---

// reports/trajectory_figures.cc
Figure YawRateFigure(const std::vector<TrajectorySeries>& series, const std::string& title);
Figure BasePathFigure(const std::vector<TrajectorySeries>& series, double steady_start_s,
                      const std::string& title);

// reports/aggregate_figures.cc
Figure SurvivalFigure(const std::vector<AggregateRow>& rows, const std::string& condition_column,
                      const std::string& title);
Figure SweepFigure(const std::vector<AggregateRow>& rows, const SweepSpec& spec,
                   const std::string& title);
std::optional<double> FirstNumber(const std::string& text);
// The KEY of every "KEY=number" word in the rows' `column` that takes two or more distinct
// numbers: the axes of a grid sweep's labels, the one with the most values first (first seen
// on ties).
std::vector<std::string> SweptAxes(const std::vector<AggregateRow>& rows,
                                   const std::string& column);

// reports/learning_figures.cc
Figure LearningFigure(const std::vector<LearningCurve>& curves, const std::string& title);

}  // namespace solobench::reports::detail
