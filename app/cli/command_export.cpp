#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/animation_export.h"
#include "sparsedg/io/mesh_io.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/model/pose_model.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg export RESULT.h5 -o OUT (--animation | --components [--weight W] | --splocs)\n"
    "\n"
    "  --animation      the reconstructed animation, one OBJ per frame: OUT/frame_0000.obj, ...\n"
    "  --components     each component applied at weight W (default 1) to the reference:\n"
    "                   OUT/component_0000.obj, ...\n"
    "  --splocs         a components file in the reference SPLOCS tool's layout (OUT is a .h5 file;\n"
    "                   vertex-method results only)\n"
    "All meshes are in the input's units; --animation frames also in the input's placement when the\n"
    "result stored frame motions (--align or global motion).\n";

std::string numbered(const std::string& folder, const char* stem, int i, int count) {
    return (std::filesystem::u8path(folder) / numberedObjName(stem, i, count)).string();
}

}  // namespace

int runExport(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help", "--animation", "--components", "--splocs"}, {"--output", "--weight"},
                         {{"-o", "--output"}, {"-h", "--help"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1) throw ParameterError("expected one RESULT.h5 (see --help)");
    if (!args.has("--output")) throw ParameterError("the output is missing: -o OUT");
    const int modes = args.has("--animation") + args.has("--components") + args.has("--splocs");
    if (modes != 1) throw ParameterError("choose exactly one of --animation, --components, --splocs");
    const Decomposition d = loadDecomposition(args.positional()[0]);
    const std::string out = args.text("--output");
    if (args.has("--splocs")) {
        saveSplocsComponents(out, d);
        std::printf("wrote %s (%d components)\n", out.c_str(), d.componentCount());
        return 0;
    }
    const PoseModel model(d);
    if (args.has("--animation")) {
        // The frame rule of model/frame_reproduction.h: input units and placement.
        exportAnimation(out, model);
        std::printf("wrote %d frames to %s\n", d.frameCount(), out.c_str());
    } else {
        std::filesystem::create_directories(std::filesystem::u8path(out));
        const double weight = args.number("--weight", 1.0);
        for (int k = 0; k < d.componentCount(); ++k) {
            Eigen::VectorXd w = Eigen::VectorXd::Zero(d.componentCount());
            w(k) = weight;
            writeObj(numbered(out, "component", k, d.componentCount()), model.pose(w), d.faces,
                     "component " + std::to_string(k) + " at weight " + std::to_string(weight));
        }
        std::printf("wrote %d components to %s\n", d.componentCount(), out.c_str());
    }
    return 0;
}

}  // namespace sdg::cli
