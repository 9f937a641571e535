#include <chrono>
#include <cstdio>

#include "commands.h"
#include "progress_printer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/result_file.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg decompose FOLDER -o RESULT.h5 [options]\n"
    "\n"
    "Decomposes a mesh animation (a folder of OBJ/OFF/PLY frames with one connectivity, sorted in\n"
    "natural order, frame 0 = reference; or a reference SPLOCS animation .h5) into K sparse, localized\n"
    "components and saves them (HDF5, written atomically).\n"
    "\n"
    "  -o, --output FILE        result file (required)\n"
    "  --method dg|vertex       deformation gradients (default) or vertex displacements (SPLOCS)\n"
    "  -K, --components N       number of components (default 50)\n"
    "  --dmin D, --dmax D       support radii in normalised units (longest bounding-box side = 1;\n"
    "                           default 0.1 and 0.7)\n"
    "  --lambda L               sparsity weight (default 2)\n"
    "  --iterations N           outer iterations at most (default 100)\n"
    "  --admm-iterations N      ADMM steps per component update (default 10)\n"
    "  --component-solver admm|fast  the component step: the reference schedule (admm: all ADMM\n"
    "                           steps in double precision; what --compat uses) or fast (the\n"
    "                           default: half the steps, over-relaxed, single-precision products;\n"
    "                           ends no higher than the reference schedule, see README)\n"
    "  --rho R                  ADMM penalty (default 10)\n"
    "  --tolerance T            stop when the objective falls by less than T (relative; default\n"
    "                           1e-3); 0 = run all iterations\n"
    "  --signed-weights         weights in [-1, 1] instead of [0, 1]\n"
    "  --heat-m M               heat-method time factor (default 1; 10 with --compat)\n"
    "  --align                  remove each frame's rigid motion (Kabsch onto frame 0) first\n"
    "  --compat                 reproduce the reference SPLOCS implementation exactly (no\n"
    "                           normalisation or alignment, its geodesics and its solver defects)\n"
    "  --threads N              threads (default: all cores)\n"
    "\n"
    "Beyond the paper (see README):\n"
    "  --global-motion on|off|auto  remove each frame's rigid motion, keep it and re-apply it to\n"
    "                           frames (auto: on for dg when a frame moves rigidly by more than\n"
    "                           5 degrees or 5% of the diagonal, off for vertex); precedence over\n"
    "                           --align\n"
    "  --rotation-lifting on|off|auto  consistent rotation vectors past pi (auto: when a rotation\n"
    "                           exceeds 0.9 pi)\n"
    "  --stretch linear|log     stretch features P - I (paper) or log P (default log)\n"
    "  --lambda-scaling none|sqrt|linear  sparsity weight per block of b numbers: lambda,\n"
    "                           lambda sqrt(b/3) or lambda b/3 (default linear)\n"
    "  --paper                  the paper's exact behaviour for all of the above, and its schedule\n"
    "                           (10 iterations, no tolerance); implied by --compat\n"
    "  -q, --quiet              no progress output\n";

}  // namespace

int runDecompose(int argc, char** argv) {
    auto flags = settingsFlags();
    flags.insert({"--help", "--quiet"});
    auto options = settingsOptions();
    options.insert({"--output", "--method", "--components"});
    const Arguments args(argc, argv, 2, flags, options,
                         {{"-o", "--output"}, {"-K", "--components"}, {"-h", "--help"}, {"-q", "--quiet"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1) throw ParameterError("expected one input FOLDER (see --help)");
    if (!args.has("--output")) throw ParameterError("the result file is missing: -o RESULT.h5");
    DecompositionSettings settings = parseSettings(args);
    if (args.has("--method")) settings.method = parseMethod(args.text("--method"));
    settings.solver.components = args.integer("--components", settings.solver.components);
    const std::string output = args.text("--output");

    ProgressPrinter printer(args.has("--quiet"));
    const auto start = std::chrono::steady_clock::now();
    const MeshSequence sequence = loadSequence(args.positional()[0], printer.callback());
    printer.finishLine();
    if (!args.has("--quiet"))
        std::fprintf(stderr, "loaded %d frames, %d vertices, %d triangles from %s\n", sequence.frameCount(),
                     sequence.vertexCount(), sequence.triangleCount(), args.positional()[0].c_str());
    const Decomposition d = decompose(sequence, settings, printer.callback());
    printer.finishLine();
    saveDecomposition(output, d);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    double support = 0;
    for (int k = 0; k < d.componentCount(); ++k) support += d.supportShare(k);
    std::printf("method %s, K = %d, d = %g..%g, lambda %g, %d iterations: objective %.6f\n", methodName(d.method()),
                d.componentCount(), settings.solver.dMin, settings.solver.dMax, settings.solver.lambda,
                d.solution.iterationsRun, d.solution.objective.empty() ? 0.0 : d.solution.objective.back());
    std::printf("mean support %.1f%% of the %s, %.2f s in all; saved %s\n", 100.0 * support / d.componentCount(),
                d.method() == Method::Vertex ? "vertices" : "triangles", seconds, output.c_str());
    return 0;
}

}  // namespace sdg::cli
