#include <cmath>
#include <cstdio>

#include "commands.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/model/pose_model.h"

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
    std::printf("  components    K = %d, d_min %g, d_max %g, lambda %g, rho %g\n", d.componentCount(), p.dMin, p.dMax,
                p.lambda, p.rho);
    const bool referenceSchedule = usesReferenceSchedule(p);
    std::printf("  iterations    %d run of %d (component step %s, ADMM %d, tolerance %g)%s\n", d.solution.iterationsRun,
                p.iterations, referenceSchedule ? "admm (reference schedule)" : "fast", p.admmIterations, p.tolerance,
                d.settings.solver.compat ? ", compat mode" : "");
    std::printf("  weights       %s\n", p.constraint == WeightConstraint::Signed ? "signed, max |w| = 1" : "0 <= w <= 1");
    std::printf("  preprocessing %s; normalisation scale %g, offset (%g, %g, %g)\n",
                d.frameMotions.empty() ? "no alignment" : "rigidly aligned", d.normalization.scale,
                d.normalization.offset(0), d.normalization.offset(1), d.normalization.offset(2));
    if (!d.solution.objective.empty())
        std::printf("  objective     %.6f (first iteration %.6f)\n", d.solution.objective.back(), d.solution.objective.front());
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
