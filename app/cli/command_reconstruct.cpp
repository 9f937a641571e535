#include <cstdio>

#include "commands.h"
#include "result_arguments.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/obj_file.h"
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

}  // namespace

int runReconstruct(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help"}, {"--output", "--frame", "--weights"},
                         {{"-o", "--output"}, {"-h", "--help"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const ResultArguments files = resultArguments(args, "POSE.obj");
    const Decomposition d = loadDecomposition(files.result);
    const Eigen::VectorXd w = startWeights(args, d);
    const PoseModel model(d);
    writeObj(files.output, model.pose(w), d.faces, d.surface, "pose reconstructed by sparsedg");
    std::printf("wrote %s (%d vertices, %d triangles)\n", files.output.c_str(), static_cast<int>(d.reference.rows()),
                static_cast<int>(d.faces.rows()));
    return 0;
}

}  // namespace sdg::cli
