// sparsedg fit: the weights whose pose best matches vertex targets (a whole unseen frame, or a
// few handles), fitted in vertex space by WeightFit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "commands.h"
#include "result_arguments.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/handles_file.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg fit RESULT.h5 (--target FRAME.obj | --handles FILE) -o POSE.obj [options]\n"
    "\n"
    "Fits the component weights to vertex targets in vertex space and writes the pose as OBJ.\n"
    "  --target FRAME       every vertex of an unseen frame (OBJ, OFF or PLY, the decomposition's\n"
    "                       connectivity); its rigid motion is removed as decompose removed it and\n"
    "                       re-applied to the output; prints E_rms against the frame (x1000,\n"
    "                       normalised units, each connected component centred: evaluate's measure)\n"
    "  --handles FILE       lines 'vertex x y z' (0-based vertex, input units, reference placement;\n"
    "                       '#' starts a comment); the output is in the reference placement; prints\n"
    "                       the worst handle distance in input units and as a share of the diagonal\n"    "                       By default mesh-based inverse kinematics (Sumner et al. 2005): the pose\n"
    "                       whose deformation gradients come closest to a blend of the components,\n"
    "                       the handles exactly on their targets, the weights under a prior from the\n"
    "                       training frames' weights, started from their mean and the training\n"
    "                       frames whose handles fit best; then mesh IK's weights held, their\n"
    "                       blend laid on the handles by a rigid motion, and what it leaves at the\n"
    "                       handles carried like a thin plate over the whole surface (no falloff;\n"
    "                       smooth at the handles, where mesh IK's own gradient-domain carry is\n"
    "                       pointed)\n"
    "  --frame F            start from the weights of frame F (0-based); default: the feature-space\n"
    "                       least-squares fit for --target, all 0 for --handles\n"
    "  --weights LIST       set start weights, e.g. 0=0.8,3=-0.5 (onto --frame's or all 0)\n"
    "  --mu M               --target, or --handles with --falloff 0 or --rigid: pull towards the\n"
    "                       start weights, mu |w - w0|^2 (default 0)\n"
    "  --rigid              --handles: the targets are in a placement of their own (motion-capture\n"
    "                       markers, a scan): also fit a rigid motion of the whole pose (together\n"
    "                       with the weights; 2 handles, or any on one line, turn that line the\n"
    "                       shortest way; 1 handle, a translation), print it and the rounds, and\n"
    "                       write the pose in the targets' placement\n"
    "  --stillness S        --handles with --falloff 0 or --rigid: how strongly the mesh away from the\n"
    "                       handles keeps its shape:\n"
    "                       S (w - w0)^T M (w - w0), M the deformation per weight change weighted by\n"
    "                       the fourth power of the distance from the handles (default 10, relaxed\n"
    "                       by quarters until the handles are within 0.1% of the longest side; 0: only\n"
    "                       the handles count, the smallest change of weights)\n"

    "  --prior P            --handles, mesh IK (also --falloff R > 0's weights): the weight of the\n"
    "                       prior (default 1e-4)\n"
    "  --falloff R|auto     --handles: mesh IK, with what its blend leaves carried near the handles\n"
    "                       like a thin plate instead of by the gradient-domain solve: mesh IK's\n"
    "                       weights held, their blend laid on the handles by a rigid motion, offsets\n"
    "                       taking the handles the rest of the way over the vertices within geodesic\n"
    "                       distance R (a share of the diagonal) of them, fading into the default\n"
    "                       fit's thin plate before its rotation rounds at R (printed); beyond R\n"
    "                       the pose is that plate's. A handles file\n"
    "                       poses the whole figure; the studio's drags are local edits of the pose\n"
    "                       they start on (the weights changed near the handles only) and move\n"
    "                       nothing beyond R.\n"
    "                       auto: R from the data, the largest reach of the moving handles (how\n"
    "                       far what the components that move them move; 0.2 where none does;\n"
    "                       printed); 0: the weights alone (no mesh IK: the weights fitted to the\n"
    "                       handles with --stillness), as --rigid always fits\n"
    "  --weights-out FILE   also write the weights as CSV (component,weight; K rows; with --falloff R\n"
    "                       mesh IK's: the pose also has the offsets, so the OBJ is the\n"
    "                       result)\n";

std::string weightsCsv(const Eigen::VectorXd& w) {
    std::ostringstream out;
    out << "component,weight\n";
    char line[64];
    for (int k = 0; k < w.size(); ++k) {
        std::snprintf(line, sizeof line, "%d,%.17g\n", k, w(k));
        out << line;
    }
    return out.str();
}

}  // namespace

int runFit(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help", "--rigid"},
                         {"--output", "--target", "--handles", "--frame", "--weights", "--weights-out", "--mu", "--stillness", "--falloff", "--prior"},
                         {{"-o", "--output"}, {"-h", "--help"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const ResultArguments files = resultArguments(args, "POSE.obj");
    if (args.has("--target") == args.has("--handles")) throw ParameterError("give either --target FRAME or --handles FILE");
    // A whole frame is every vertex: nothing else to keep still. Handles: the rest of the mesh.
    WeightFitOptions options = args.has("--handles") ? handleFitOptions() : WeightFitOptions{};
    options.mu = args.number("--mu", 0.0);
    if (!(options.mu >= 0)) throw ParameterError("--mu must be >= 0");
    if (args.has("--stillness")) {
        if (!args.has("--handles")) throw ParameterError("--stillness goes with --handles");
        options.stillness = args.number("--stillness", kHandleStillness);
        if (!(options.stillness >= 0) || !std::isfinite(options.stillness)) throw ParameterError("--stillness must be finite and >= 0");
    }

    // Markers or a scan (--rigid) cover the whole body: the weights alone fit them.
    const bool falloffFromData = args.text("--falloff") == "auto";
    const double falloff = falloffFromData ? kDataFalloff : args.number("--falloff", 0.0);
    if (!falloffFromData && (!(falloff >= 0) || !std::isfinite(falloff))) throw ParameterError("--falloff must be auto or finite and >= 0");
    if (args.has("--falloff") && !args.has("--handles")) throw ParameterError("--falloff goes with --handles");
    const bool local = falloff > 0 || falloffFromData;
    if (local && args.has("--rigid")) throw ParameterError("--rigid fits the weights alone: leave out --falloff");
    // Neither --falloff nor --rigid: mesh IK's weights and the thin plate (the default of
    // --handles); --falloff R > 0 starts from mesh IK's weights too. Only the weights alone (--falloff 0, --rigid) use --stillness and --mu.
    const bool meshIk = args.has("--handles") && !args.has("--falloff") && !args.has("--rigid");
    if ((meshIk || local) && (args.has("--stillness") || args.has("--mu")))
        throw ParameterError("--stillness and --mu go with --falloff 0 or --rigid (the weights alone); mesh IK, the default of "
                             "--handles and the start of --falloff R, has a prior: --prior");
    MeshIkOptions ikOptions;
    if (args.has("--prior")) {
        if (!meshIk && !local) throw ParameterError("--prior goes with mesh IK: --handles without --rigid, with --falloff R > 0 or none");
        ikOptions.prior = args.number("--prior", ikOptions.prior);
        if (!(ikOptions.prior >= 0) || !std::isfinite(ikOptions.prior)) throw ParameterError("--prior must be finite and >= 0");
    }

    const Decomposition d = loadDecomposition(files.result);
    const int V = static_cast<int>(d.reference.rows());
    const bool startGiven = args.has("--frame") || args.has("--weights");
    Eigen::VectorXd w = startWeights(args, d);
    const PoseModel model(d);
    Positions output;
    WeightFitResult result;
    std::string report, rigidReport;
    char buf[512];
    if (args.has("--rigid") && !args.has("--handles")) throw ParameterError("--rigid goes with --handles");
    if (args.has("--target")) {
        const std::string path = args.text("--target");
        const PolygonMesh mesh = readMeshFile(path);
        if (mesh.vertices.rows() != V)
            throw InputError(path, 0, "the frame has " + std::to_string(mesh.vertices.rows()) + " vertices, the decomposition " +
                                          std::to_string(V));
        if (triangulate(mesh.polygons) != d.faces)
            throw InputError(path, 0, "the frame's faces are not the decomposition's (same connectivity needed)");
        const FrameFit frameFit = fitFrame(model, mesh.vertices, startGiven ? &w : nullptr, options);
        result = frameFit.fit;
        std::snprintf(buf, sizeof buf, "E_rms %.4f against %s (start %.4f; normalised units x1000), %d Jacobians\n",
                      frameFit.erms, path.c_str(), frameFit.startErms, result.iterations);
        report = buf;
        output = frameFit.pose;
    } else {
        const std::string path = args.text("--handles");
        const VertexTargets handles = readHandlesFile(path, V);
        WeightFit fit(model);
        const bool rigid = args.has("--rigid");
        const HandleFit h = meshIk      ? fitHandlesThinPlate(model, handles, ikOptions, startGiven ? &w : nullptr)
                            : local     ? fitHandlesLocally(model, handles, falloff, ikOptions, startGiven ? &w : nullptr)
                            : rigid     ? fitHandlesRigidly(model, fit, handles, w, options)
                                        : fitHandles(model, fit, handles, w, options);
        result = h.fit;
        output = h.pose;
        if (rigid) {
            const double angle = std::acos(std::clamp((h.motion.rotation.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
            std::snprintf(buf, sizeof buf, "rigid motion: rotation %.4g degrees, translation (%.6g, %.6g, %.6g), %d rounds\n", angle,
                          h.motion.translation(0), h.motion.translation(1), h.motion.translation(2), h.rounds);
            rigidReport = buf;
        }
        std::snprintf(buf, sizeof buf, "worst handle distance %.6g (vertex %d), %.4f%% of the diagonal (%zu handle(s), %d Jacobians)\n",
                      h.worstDistance, h.worstVertex, 100 * h.worstShare, handles.vertices.size(), result.iterations);
        report = rigidReport + buf;
        if (meshIk) {
            const double angle = std::acos(std::clamp((h.motion.rotation.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
            std::snprintf(buf, sizeof buf, "mesh IK: the pose rotated %.4g degrees, objective %.6g, %d linearisations\n", angle,
                          h.fit.objective, h.fit.iterations);
            report += buf;
            std::snprintf(buf, sizeof buf,
                          "mesh IK's weights alone: worst handle %.4f%% of the diagonal; then the rest carried like a thin plate "
                          "over the surface\n",
                          100 * h.weightsWorstShare);
            report += buf;
        }
        if (local) {
            std::snprintf(buf, sizeof buf,
                          "mesh IK's weights alone: worst handle %.4f%% of the diagonal; then the rest carried over the surface, "
                          "falloff %.3g of the diagonal%s\n",
                          100 * h.weightsWorstShare, h.falloff, falloffFromData ? " (from the data)" : "");
            report += buf;
        }
    }
    writeObj(files.output, output, d.faces, d.surface, "pose fitted by sparsedg");
    if (args.has("--weights-out")) writeFileAtomically(args.text("--weights-out"), weightsCsv(result.weights));
    std::fputs(report.c_str(), stdout);
    std::printf("wrote %s%s%s\n", files.output.c_str(), args.has("--weights-out") ? " and " : "",
                args.has("--weights-out") ? args.text("--weights-out").c_str() : "");
    return 0;
}

}  // namespace sdg::cli
