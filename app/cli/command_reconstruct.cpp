#include <cstdio>
#include <sstream>

#include "commands.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/mesh_io.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/io/result_file.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg reconstruct RESULT.h5 -o POSE.obj [--frame F] [--weights K=W,K=W,...]\n"
    "\n"
    "Writes one pose as OBJ, in the input's units, reference placement.\n"
    "  --frame F        start from the weights of frame F (0-based, sorted order); default: all 0\n"
    "  --weights LIST   set component weights, e.g. 0=0.8,3=-0.5 (0-based component indices)\n";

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

int runReconstruct(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help"}, {"--output", "--frame", "--weights"},
                         {{"-o", "--output"}, {"-h", "--help"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1) throw ParameterError("expected one RESULT.h5 (see --help)");
    if (!args.has("--output")) throw ParameterError("the output file is missing: -o POSE.obj");
    const Decomposition d = loadDecomposition(args.positional()[0]);
    const Eigen::VectorXd w = startWeights(args, d);
    const PoseModel model(d);
    writeObj(args.text("--output"), model.pose(w), d.faces, d.surface, "pose reconstructed by sparsedg");
    std::printf("wrote %s (%d vertices, %d triangles)\n", args.text("--output").c_str(), static_cast<int>(d.reference.rows()),
                static_cast<int>(d.faces.rows()));
    return 0;
}

}  // namespace sdg::cli
