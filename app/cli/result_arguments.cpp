#include "result_arguments.h"

#include <sstream>

#include "sparsedg/core/errors.h"

namespace sdg::cli {

namespace {

// "0=0.8,3=-0.5" applied onto w (0-based component indices; ParameterError names a bad pair).
void applyWeights(const std::string& list, Eigen::VectorXd& w) {
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos) throw ParameterError("--weights expects K=W pairs, got '" + item + "'");
        const int k = parseInteger("--weights", item.substr(0, eq));
        const double v = parseNumber("--weights", item.substr(eq + 1));
        if (k < 0 || k >= w.size())
            throw ParameterError("--weights: component " + std::to_string(k) + " does not exist (0.." +
                                 std::to_string(w.size() - 1) + ")");
        w(k) = v;
    }
}

}  // namespace

ResultArguments resultArguments(const Arguments& args, const std::string& outputForm) {
    if (args.positional().size() != 1) throw ParameterError("expected one RESULT.h5 (see --help)");
    if (!args.has("--output")) throw ParameterError("the output is missing: -o " + outputForm);
    return {args.positional()[0], args.text("--output")};
}

Eigen::VectorXd startWeights(const Arguments& args, const Decomposition& d) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(d.componentCount());
    if (args.has("--frame")) {
        const int f = args.integer("--frame", 0);
        if (f < 0 || f >= d.frameCount())
            throw ParameterError("--frame " + std::to_string(f) + " is out of range (0.." + std::to_string(d.frameCount() - 1) + ")");
        w = d.solution.weights.row(f).transpose();
    }
    if (args.has("--weights")) applyWeights(args.text("--weights"), w);
    return w;
}

}  // namespace sdg::cli
