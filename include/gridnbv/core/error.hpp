#pragma once
#include <stdexcept>
#include <string>

namespace gridnbv {

// Thrown at input boundaries (files, configs, CLI arguments). The message always names the input
// first, then the problem, on one line: "lab.yaml: walls[2].points: needs at least 2 points".
class Error : public std::runtime_error {
 public:
  Error(const std::string& input, const std::string& problem)
      : std::runtime_error(input.empty() ? problem : input + ": " + problem) {}
};

}  // namespace gridnbv
