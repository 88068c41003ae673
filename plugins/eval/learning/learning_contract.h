#pragma once

// eval.learning's ports, resources and parameters, and the rules across parameters.

#include <string>
#include <vector>

#include "pnlidar/contract.h"
#include "pnlidar/stage.h"

namespace pnlidar::plugins {

inline bool contains(const std::vector<std::string>& list, const std::string& s) {
  for (const auto& x : list)
    if (x == s) return true;
  return false;
}

void declare_learning_evaluator(Contract& c);
void validate_learning_evaluator(const Params& p, std::vector<ParamIssue>& issues);

}  // namespace pnlidar::plugins
