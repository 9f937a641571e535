#include <chrono>
#include <cstdio>

#include "commands.h"
#include "progress_printer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/training_set.h"
#include "sparsedg/pipeline/lambda_choice.h"
#include "sparsedg/pipeline/decompose.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg decompose INPUT [INPUT...] -o RESULT.h5 [options]\n"
    "\n"
    "Decomposes a mesh animation (a folder of OBJ/OFF/PLY frames with one connectivity, sorted in\n"
    "natural order, frame 0 = reference; a reference SPLOCS animation .h5; or an FBX, glTF or Collada\n"
    "scene) into K sparse, localized components and saves them (HDF5, written atomically). Several\n"
    "inputs with one connectivity are one training set: frame 0 of the first is the reference, each\n"
    "sequence's frame names and path are stored, rotation lifting restarts at each sequence's first frame.\n"
    "\n"
    "  -o, --output FILE        result file (required)\n"
    "  -q, --quiet              no progress output\n";

}  // namespace

int runDecompose(int argc, char** argv) {
    auto flags = settingsFlags();
    flags.insert({"--help", "--quiet"});
    auto options = settingsOptions();
    options.insert("--output");
    for (const std::string& o : importOptionNames()) options.insert(o);
    auto aliases = settingsAliases();
    aliases.insert({{"-o", "--output"}, {"-h", "--help"}, {"-q", "--quiet"}});
    const Arguments args(argc, argv, 2, flags, options, aliases);
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        std::fputs(importOptionsHelp(), stdout);
        std::fputs(settingsHelp().c_str(), stdout);
        return 0;
    }
    if (args.positional().empty()) throw ParameterError("expected an input FOLDER or animation file (see --help)");
    if (!args.has("--output")) throw ParameterError("the result file is missing: -o RESULT.h5");
    const DecompositionSettings settings = parseSettings(args, importOptionNames());
    const ImportOptions importOptions = parseImportOptions(args);
    const std::string output = args.text("--output");

    ProgressPrinter printer(args.has("--quiet"));
    const auto start = std::chrono::steady_clock::now();
    const MeshSequence sequence = loadTrainingSet(args.positional(), printer.callback());
    printer.finishLine();
    if (!args.has("--quiet") && sequence.sequences.empty()) {
        std::fprintf(stderr, "loaded %d frames, %d vertices, %d triangles from %s\n", sequence.frameCount(),
                     sequence.vertexCount(), sequence.triangleCount(), args.positional()[0].c_str());
    } else if (!args.has("--quiet")) {
        std::fprintf(stderr, "loaded %d frames of %zu sequences, %d vertices, %d triangles\n", sequence.frameCount(),
                     sequence.sequences.size(), sequence.vertexCount(), sequence.triangleCount());
    }
    const Decomposition d = decompose(sequence, settings, printer.callback());
    printer.finishLine();
    saveDecomposition(output, d);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    double support = 0;
    for (int k = 0; k < d.componentCount(); ++k) support += d.supportShare(k);
    std::printf("method %s, K = %d, d = %g..%g, lambda %g, %d iterations: objective %.6f\n", methodName(d.method()),
                d.componentCount(), settings.solver.dMin, settings.solver.dMax, d.settings.solver.lambda,
                d.solution.iterationsRun, d.solution.objective.empty() ? 0.0 : d.solution.objective.back());
    if (!d.lambdaChoice.empty()) std::printf("%s\n", lambdaChoiceText(d.lambdaChoice).c_str());
    for (const SequenceRange& r : d.sequences)
        std::printf("sequence %s: frames %d..%d (%d) from %s\n", r.name.c_str(), r.firstFrame, r.firstFrame + r.frameCount - 1,
                    r.frameCount, r.origin.c_str());
    std::printf("mean support %.1f%% of the %s, %.2f s in all; saved %s\n", 100.0 * support / d.componentCount(),
                d.method() == Method::Vertex ? "vertices" : "triangles", seconds, output.c_str());
    return 0;
}

}  // namespace sdg::cli
