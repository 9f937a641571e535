#pragma once
// The arguments of the commands that read a result file (reconstruct, fit, export): one RESULT.h5
// and an output (-o), checked once with one wording, and the start weights of reconstruct and fit
// (--frame, --weights).
#include <Eigen/Core>
#include <string>

#include "arguments.h"
#include "sparsedg/decompose/decomposition.h"

namespace sdg::cli {

struct ResultArguments {
    std::string result;  // the RESULT.h5 to read
    std::string output;  // -o
};

// Throws ParameterError "expected one RESULT.h5 (see --help)" unless there is exactly one
// positional argument, then "the output is missing: -o <outputForm>" without -o.
ResultArguments resultArguments(const Arguments& args, const std::string& outputForm);

// The weights of `reconstruct` and `fit`: all 0, frame F's with --frame, then --weights applied
// ("0=0.8,3=-0.5": 0-based components). ParameterError names a frame or component out of range,
// or a pair that is not K=W.
Eigen::VectorXd startWeights(const Arguments& args, const Decomposition& d);

}  // namespace sdg::cli
