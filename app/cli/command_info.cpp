#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>

#include "commands.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/pipeline/lambda_choice.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/decompose/settings_schema.h"

namespace sdg::cli {

namespace {

// "surface       130 texture coordinates, 180 normal slots, materials "Lower part", "Upper",
// 108 polygons, mtllib tube.mtl (kept)": what the exports write back (core/surface.h); nothing
// printed for an input without any.
void printSurface(const Surface& s, const char* where) {
    std::string parts;
    const auto add = [&](const std::string& part) { parts += (parts.empty() ? "" : ", ") + part; };
    if (s.hasTexcoords()) add(std::to_string(s.texcoords.rows()) + " texture coordinates");
    if (s.hasNormals()) add(std::to_string(s.normalCount) + " normal slots");
    if (s.hasMaterials()) {
        std::string names;
        for (const std::string& m : s.materials) names += (names.empty() ? "\"" : ", \"") + m + "\"";
        add(std::string(s.materials.size() == 1 ? "material " : "materials ") + names);
    }
    if (s.hasPolygons()) add(std::to_string(s.polygonSizes.size()) + " polygons");
    for (const MaterialLibrary& l : s.materialLibraries) add("mtllib " + l.name + (l.text.empty() ? " (not beside the input)" : " (kept)"));
    if (!parts.empty()) std::printf("  surface       %s%s\n", parts.c_str(), where);
}

// The locality measures of sparsedg/evaluation/locality.h, per component and as means.
void printLocality(const Decomposition& d) {
    const LocalityMeasures m = measureLocality(PoseModel(d));
    char moving[32] = "- (all dead)";
    if (!std::isnan(m.meanMovingShare)) std::snprintf(moving, sizeof moving, "%.1f%%", 100 * m.meanMovingShare);
    std::printf("\n  locality      support_1pct %.1f%%, moving share %s, dead %d of %d\n"
                "                (support_1pct: elements at >= 1%% of the component's peak; moving: vertices that the\n"
                "                component alone at weight 1 moves by > 1%% of the rest mesh's diagonal, mean over the\n"
                "                live components; dead: moves none that far; max move: largest displacement / diagonal)\n",
                100 * m.meanSupport1pct, moving, m.deadCount, d.componentCount());
    std::printf("  %4s %12s %8s %10s\n", "k", "support_1pct", "moving", "max move");
    for (int k = 0; k < d.componentCount(); ++k) {
        const size_t i = static_cast<size_t>(k);
        std::printf("  %4d %11.1f%% %7.1f%% %9.2f%%%s\n", k, 100 * m.support1pct[i], 100 * m.movingShare[i],
                    100 * m.peakDisplacement[i], m.dead[i] ? "  dead" : "");
    }
}

// `text` padded with spaces to `width` characters (UTF-8: continuation bytes take no room).
std::string padded(const std::string& text, size_t width) {
    size_t characters = 0;
    for (unsigned char c : text) characters += (c & 0xC0) != 0x80;
    return text + std::string(characters < width ? width - characters : 0, ' ');
}

const char* kHelp =
    "usage: sparsedg info RESULT.h5\n"
    "       sparsedg info INPUT [--fps N] [--mesh NAME] [--animation NAME]\n"
    "\n"
    "Prints the parameters and components of a saved decomposition (with its training frames' vertex\n"
    "noise level, when the result keeps it); for any other input (a folder of\n"
    "frames, a reference SPLOCS .h5, an FBX/glTF/Collada scene: told apart by content) what the\n"
    "commands read from it: frames, vertices, triangles, frame rate and extent, and its noise floor\n"
    "(the robust frame-to-frame jitter of its vertices and deformation gradients against their\n"
    "motion, evaluation/noise_floor.h) with whether that looks like a capture.\n";

// The sequence an input loads as (what decompose would read).
int printInput(const std::string& path, const ImportOptions& options) {
    const ImporterRegistry& registry = ImporterRegistry::global();
    const MeshSequence s = registry.loadSequence(path, {}, options);
    const std::optional<Importer> importer = registry.find(path);
    const Eigen::RowVector3d low = s.frames[0].colwise().minCoeff(), high = s.frames[0].colwise().maxCoeff();
    std::printf("%s\n", path.c_str());
    std::printf("  input         %s\n", importer ? importer->name.c_str() : "frames");
    std::printf("  frames        %d", s.frameCount());
    if (s.framesPerSecond > 0) std::printf(" at %g fps (%.3f s)\n", s.framesPerSecond, (s.frameCount() - 1) / s.framesPerSecond);
    else std::printf(", frame rate not stored\n");
    std::printf("  mesh          %d vertices, %d triangles\n", s.vertexCount(), s.triangleCount());
    std::printf("  extent        frame 0 from (%g, %g, %g) to (%g, %g, %g), diagonal %g (input units)\n", low(0), low(1), low(2),
                high(0), high(1), high(2), (high - low).norm());
    std::printf("  first frame   %s\n", s.frameNames.front().c_str());
    printSurface(s.surface, "");
    try {
        printNoiseSummary(s);
    } catch (const std::exception& e) {  // the floor needs frames decompose could read; info does not
        std::printf("  noise floor   - (%s)\n", e.what());
    }
    return 0;
}

}  // namespace

int runInfo(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help"}, importOptionNames(), {{"-h", "--help"}});
    if (args.has("--help") || args.positional().size() != 1) {
        std::fputs(kHelp, args.has("--help") ? stdout : stderr);
        return args.has("--help") ? 0 : 2;
    }
    const ImportOptions options = parseImportOptions(args);
    if (!isResultFile(args.positional()[0])) return printInput(args.positional()[0], options);
    if (!options.mesh.empty() || !options.animation.empty() || options.framesPerSecond > 0)
        throw ParameterError(args.positional()[0] + ": a result file; --fps, --mesh and --animation are for inputs");
    const Decomposition d = loadDecomposition(args.positional()[0]);
    const SplocsParams& p = d.settings.solver;
    std::printf("%s\n", args.positional()[0].c_str());
    std::printf("  method        %s\n", d.method() == Method::Vertex ? "vertex (SPLOCS on vertex displacements)"
                                                                     : "dg (deformation gradients)");
    std::printf("  mesh          %d vertices, %d triangles; %d frames\n", static_cast<int>(d.reference.rows()),
                static_cast<int>(d.faces.rows()), d.frameCount());
    for (const SequenceRange& r : d.sequences)
        std::printf("  sequence      %s: frames %d..%d from %s\n", r.name.c_str(), r.firstFrame,
                    r.firstFrame + r.frameCount - 1, r.origin.c_str());
    std::printf("  components    K = %d\n", d.componentCount());
    std::printf("  iterations    %d run of %d (component step %s)\n", d.solution.iterationsRun, p.iterations,
                usesReferenceSchedule(p) ? "admm, the reference schedule" : "fast");
    std::printf("  preprocessing %s%s%s; normalisation scale %g, offset (%g, %g, %g)\n",
                d.frameMotions.empty() ? "no alignment" : "rigidly aligned",
                d.globalMotionApplied ? ", global motion re-applied to frames" : "",
                d.rotationsLifted ? ", rotations lifted" : "", d.normalization.scale, d.normalization.offset(0),
                d.normalization.offset(1), d.normalization.offset(2));
    if (!d.solution.objective.empty())
        std::printf("  objective     %.6f (first iteration %.6f)\n", d.solution.objective.back(), d.solution.objective.front());
    printSurface(d.surface, " (/surface)");
    if (!d.lambdaChoice.empty()) std::printf("  sparsity      %s\n", lambdaChoiceText(d.lambdaChoice).c_str());
    if (d.noiseLevel.measured()) std::printf("  noise level   %s (/noise_level)\n", noiseLevelText(d.noiseLevel).c_str());
    if (!d.poses.empty()) {
        std::string names;
        for (const NamedPose& pose : d.poses.poses()) names += (names.empty() ? "\"" : ", \"") + pose.name + "\"";
        std::printf("  poses         %d saved (/poses): %s\n", d.poses.size(), names.c_str());
    }
    // Every parameter of the result, as `sparsedg decompose` takes it.
    std::printf("\n  %s %-12s %s\n", padded("setting", 28).c_str(), "value", "option");
    for (const Setting& s : settingsSchema()) {
        if (!s.isResultParameter()) continue;
        const std::string value = s.get(d.settings);
        // A flag is shown only where it was given: it cannot express the other value.
        const std::string option = !s.option || (s.flagValue && value != s.flagValue) ? "" : s.option;
        std::printf("  %s %-12s %s\n", padded(s.label, 28).c_str(), value.c_str(), option.c_str());
    }
    std::printf("\n  %4s %8s %10s %8s %10s\n", "k", "centre", "support", "peak", "max weight");
    for (int k = 0; k < d.componentCount(); ++k) {
        const Eigen::VectorXd m = d.componentMagnitude(k);
        std::printf("  %4d %8d %9.1f%% %8.4f %10.4f\n", k, d.solution.centres.empty() ? -1 : d.solution.centres[k],
                    100 * d.supportShare(k), m.size() ? m.maxCoeff() : 0.0, d.solution.weights.col(k).cwiseAbs().maxCoeff());
    }
    printLocality(d);
    return 0;
}

}  // namespace sdg::cli
