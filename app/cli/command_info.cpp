#include <cmath>
#include <cstdio>

#include "commands.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/model/pose_model.h"
#include "sparsedg/model/settings_schema.h"

namespace sdg::cli {

namespace {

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

}  // namespace

int runInfo(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help"}, {}, {{"-h", "--help"}});
    if (args.has("--help") || args.positional().size() != 1) {
        std::fputs("usage: sparsedg info RESULT.h5\n\nPrints the parameters and components of a saved decomposition.\n",
                   args.has("--help") ? stdout : stderr);
        return args.has("--help") ? 0 : 2;
    }
    const Decomposition d = loadDecomposition(args.positional()[0]);
    const SplocsParams& p = d.settings.solver;
    std::printf("%s\n", args.positional()[0].c_str());
    std::printf("  method        %s\n", d.method() == Method::Vertex ? "vertex (SPLOCS on vertex displacements)"
                                                                     : "dg (deformation gradients)");
    std::printf("  mesh          %d vertices, %d triangles; %d frames\n", static_cast<int>(d.reference.rows()),
                static_cast<int>(d.faces.rows()), d.frameCount());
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
