#pragma once
#include <filesystem>
#include <string>

namespace gridnbv::cli {

// Coverage plots of a benchmark folder (its curves.csv) with python3-matplotlib: one PNG per world,
// floor and wall coverage against mission time and against depth images, one curve per planner
// (median over the seeds, min-max band). Returns Markdown for the report: the plots, or why
// there are none.
std::string make_benchmark_plots(const std::filesystem::path& out);

}  // namespace gridnbv::cli
