#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.h"
#include "result_arguments.h"
#include "progress_printer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/gltf/gltf_export.h"
#include "sparsedg/io/animation_export.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"
#include "sparsedg/io/blend_shape_animation.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg export RESULT.h5 -o OUT (--animation | --components [--weight W] | --splocs)\n"
    "       sparsedg export RESULT.h5 -o OUT.glb|OUT.gltf (--animation | --components) [--fps N]\n"
    "\n"
    "  --animation      the reconstructed animation, one OBJ per frame: OUT/frame_0000.obj, ...\n"
    "  --components     each component applied at weight W (default 1) to the reference:\n"
    "                   OUT/component_0000.obj, ...\n"
    "  --splocs         a components file in the reference SPLOCS tool's layout (OUT is a .h5 file;\n"
    "                   vertex-method results only)\n"
    "All meshes are in the input's units; --animation frames also in the input's placement when the\n"
    "result stored frame motions (--align or global motion). OBJ files keep the input's surface: its vt\n"
    "lines and face corners (v/vt/vn, the input's polygons and vertex order), usemtl groups and mtllib\n"
    "(the .mtl, when it was beside the input, written beside OUT), vn recomputed from each pose.\n"
    "\n"
    "glTF 2.0 (OUT ending in .glb: one binary file; .gltf: JSON and OUT's stem .bin beside it):\n"
    "  --components     the rest mesh with one morph target per component (names in\n"
    "                   mesh.extras.targetNames: Blender's shape keys) and the frames' weights as\n"
    "                   an animation. Vertex method: the components, exact. Deformation gradients:\n"
    "                   target = the component's pose at weight 1 minus the rest, a linearisation\n"
    "                   of the reconstruction; its E_rms against the true frames is printed and\n"
    "                   stored in asset.extras.sparsedg. A frame's rigid motion (--align or global\n"
    "                   motion) is the node's translation and rotation animation. A component\n"
    "                   whose weights go below 0 (signed weights) is two targets: \"<name>\" with\n"
    "                   weights max(w, 0) and \"<name> (negative)\", its negation, with max(-w, 0):\n"
    "                   the same blend (the E_rms unchanged) with every weight >= 0, since\n"
    "                   importers such as Blender 3.4's clamp shape keys at 0; which targets are\n"
    "                   negations of which is in asset.extras.sparsedg.negative_targets.\n"
    "  --animation      the reconstructed frames, exact: one morph target per frame, stepped weights.\n"
    "  --fps N          the animation's frame rate (default 24: OBJ frames carry none)\n"
    "Kept: normals recomputed from each pose (rest and targets), the input's first UV channel\n"
    "(TEXCOORD_0; vertices split where UVs or normals are) and one material per material group by name.\n"
    "Not kept: skeletons, skin weights, cameras and texture images are not exported.\n";

std::string numbered(const std::string& folder, const char* stem, int i, int count) {
    return (std::filesystem::u8path(folder) / numberedObjName(stem, i, count)).string();
}

// The options of a glTF export (-o OUT.glb|.gltf), checked before any work; returns the frame rate.
double checkGltfOptions(const Arguments& args) {
    if (args.has("--splocs")) throw ParameterError("--splocs writes an HDF5 file, not glTF: -o OUT.h5");
    if (args.has("--weight")) throw ParameterError("--weight is for OBJ components; a glTF morph target has weight 1 built in");
    const double fps = args.number("--fps", kDefaultFramesPerSecond);
    if (!(fps > 0)) throw ParameterError("--fps must be positive");
    return fps;
}

// The glTF export of --components or --animation (gltf/gltf_export.h).
// `fps` was checked before the result was loaded (checkGltfOptions).
int exportGltf(const Arguments& args, const Decomposition& d, const std::string& out, double fps) {
    const PoseModel model(d);
    ProgressPrinter printer;
    const BlendShapeAnimation animation = args.has("--animation") ? frameBlendShapes(model, fps, printer.callback())
                                                                  : componentBlendShapes(model, fps, printer.callback());
    printer.finishLine();
    writeGltf(out, animation);
    const char* node = animation.rotates() ? ", node translation and rotation animated"
                       : animation.translates() ? ", node translation animated" : "";
    std::printf("wrote %s: %d vertices, %d morph targets, %d frames at %g fps%s\n", out.c_str(),
                static_cast<int>(animation.rest.rows()), animation.targetCount(), animation.frameCount(), fps, node);
    if (const int negatives = animation.negativeTargetCount(); negatives > 0)
        std::printf("negative weights: %d of the %d components also have their negation as a target "
                    "(\"<name> (negative)\", weights max(-w, 0)): the same blend, every weight >= 0\n",
                    negatives, animation.targetCount() - negatives);
    if (args.has("--components") && d.method() == Method::DeformationGradient)
        std::printf("linearisation: E_rms %.6f (normalised units) of the morph-target blend against the deformation-"
                    "gradient reconstruction over %d frames\n",
                    animation.linearisationErms, animation.frameCount());
    return 0;
}

}  // namespace

int runExport(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help", "--animation", "--components", "--splocs"}, {"--output", "--weight", "--fps"},
                         {{"-o", "--output"}, {"-h", "--help"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const ResultArguments files = resultArguments(args, "OUT");
    const int modes = args.has("--animation") + args.has("--components") + args.has("--splocs");
    if (modes != 1) throw ParameterError("choose exactly one of --animation, --components, --splocs");
    const std::string& out = files.output;
    if (isGltfPath(out)) {
        const double fps = checkGltfOptions(args);
        return exportGltf(args, loadDecomposition(files.result), out, fps);
    }
    if (args.has("--fps")) throw ParameterError("--fps is for glTF output (-o OUT.glb or OUT.gltf)");
    const Decomposition d = loadDecomposition(files.result);
    if (args.has("--splocs")) {
        saveSplocsComponents(out, d);
        std::printf("wrote %s (%d components)\n", out.c_str(), d.componentCount());
        return 0;
    }
    const PoseModel model(d);
    if (args.has("--animation")) {
        // The frame rule of pose/frame_reproduction.h: input units and placement.
        exportAnimation(out, model);
        std::printf("wrote %d frames to %s\n", d.frameCount(), out.c_str());
    } else {
        std::filesystem::create_directories(std::filesystem::u8path(out));
        const double weight = args.number("--weight", 1.0);
        for (int k = 0; k < d.componentCount(); ++k) {
            Eigen::VectorXd w = Eigen::VectorXd::Zero(d.componentCount());
            w(k) = weight;
            writeObj(numbered(out, "component", k, d.componentCount()), model.pose(w), d.faces, d.surface,
                     "component " + std::to_string(k) + " at weight " + std::to_string(weight));
        }
        std::printf("wrote %d components to %s\n", d.componentCount(), out.c_str());
    }
    return 0;
}

}  // namespace sdg::cli
