#include "commands.h"
#include "sparsedg/core/errors.h"

namespace sdg::cli {

std::set<std::string> settingsFlags() { return {"--signed-weights", "--align", "--compat", "--paper"}; }

std::set<std::string> settingsOptions() {
    return {"--dmin", "--dmax", "--lambda", "--iterations", "--admm-iterations",
            "--rho", "--tolerance", "--heat-m", "--threads", "--global-motion", "--rotation-lifting",
            "--stretch", "--lambda-scaling", "--component-solver"};
}

DecompositionSettings parseSettings(const Arguments& args) {
    DecompositionSettings s;
    SplocsParams& p = s.solver;
    // --paper first, so that explicit options can still override single choices.
    if (args.has("--paper") || args.has("--compat")) s.setPaperMode();
    p.dMin = args.number("--dmin", p.dMin);
    p.dMax = args.number("--dmax", p.dMax);
    p.lambda = args.number("--lambda", p.lambda);
    p.iterations = args.integer("--iterations", p.iterations);
    p.admmIterations = args.integer("--admm-iterations", p.admmIterations);
    p.rho = args.number("--rho", p.rho);
    p.tolerance = args.number("--tolerance", p.tolerance);
    if (args.has("--signed-weights")) p.constraint = WeightConstraint::Signed;
    s.align = args.has("--align");
    s.solver.compat = args.has("--compat");
    if (args.has("--component-solver")) {
        const std::string v = args.text("--component-solver");
        if (v != "admm" && v != "fast") throw ParameterError("--component-solver expects admm or fast, got '" + v + "'");
        p.componentSolver = v == "admm" ? ComponentSolver::Admm : ComponentSolver::Fast;
    }
    s.heatTimeFactor = args.number("--heat-m", s.solver.compat ? 10.0 : 1.0);
    s.threads = args.integer("--threads", 0);
    if (args.has("--global-motion")) s.globalMotion = parseToggle(args.text("--global-motion"), "--global-motion");
    if (args.has("--rotation-lifting"))
        s.rotationLifting = parseToggle(args.text("--rotation-lifting"), "--rotation-lifting");
    if (args.has("--stretch")) {
        const std::string v = args.text("--stretch");
        if (v != "linear" && v != "log") throw ParameterError("--stretch expects linear or log, got '" + v + "'");
        s.stretch = v == "log" ? StretchRepresentation::Log : StretchRepresentation::Linear;
    }
    if (args.has("--lambda-scaling")) {
        s.lambdaScaling = parseLambdaScaling(args.text("--lambda-scaling"));
    }
    if (s.threads < 0) throw ParameterError("--threads must be 0 (all cores) or more, got " + std::to_string(s.threads));
    if (s.solver.compat && s.align) throw ParameterError("--compat and --align exclude each other: compat mode expects aligned data");
    return s;
}

}  // namespace sdg::cli
