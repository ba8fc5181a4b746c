#pragma once
#include <filesystem>
#include <string>

namespace gridnbv {

struct PlotResult {
  std::string markdown;  // the plots as Markdown for a report, or why there are none
  std::string error;     // why the plots were skipped; empty when they were made
};

// Coverage plots of a benchmark folder (its curves.csv) with python3-matplotlib: one PNG per world,
// floor and wall coverage against mission time and against depth images, one curve per planner
// (median over the seeds, min-max band).
PlotResult make_benchmark_plots(const std::filesystem::path& out);

}  // namespace gridnbv
