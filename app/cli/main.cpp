// sparsedg: the command-line front end of the core library.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "commands.h"
#include "sparsedg/io/importer.h"
#include "progress_printer.h"
#include "sparsedg/core/errors.h"

namespace {

const char* kCommands =
    "sparsedg - sparse localized decomposition of mesh animations\n"
    "\n"
    "usage:\n"
    "  sparsedg decompose INPUT -o RESULT.h5 [options]    decompose a sequence\n"
    "  sparsedg decompose INPUT INPUT ... -o RESULT.h5    several sequences with one mesh as one training set\n"
    "  sparsedg reconstruct RESULT.h5 -o POSE.obj [--weights 0=0.8,3=-0.5] [--frame F]   one pose as OBJ\n"
    "  sparsedg evaluate INPUT [INPUT...] [--train-every 10] [-K 5,10,20,50] [--method dg,vertex] [--csv OUT.csv]\n"
    "  sparsedg export RESULT.h5 -o FOLDER (--animation | --components [--weight 1])   OBJ files into FOLDER\n"
    "  sparsedg export RESULT.h5 -o OUT.glb|OUT.gltf (--animation | --components)      glTF 2.0 morph targets\n"
    "  sparsedg export RESULT.h5 -o FILE.h5 --splocs      the reference SPLOCS tool's component file\n"
    "  sparsedg fit RESULT.h5 (--target FRAME | --handles FILE) -o POSE.obj [--weights-out W.csv]\n"
    "  sparsedg info RESULT.h5 | INPUT                    what a result or an input holds\n"
    "  sparsedg convert INPUT -o FILE.h5 | INPUT -o FOLDER   any input as one HDF5 animation file or OBJ frames\n"
    "  sparsedg bench [--suite quick|full] [--data NAME|FOLDER|FILE.h5] [--synthetic T,F]   time the stages\n"
    "  sparsedg COMMAND --help                           options of one command\n"
    "\n"
    "INPUT (the importer registry, decided by extension and content):\n";

// The commands, then every input format the importer registry reads.
std::string usage() {
    std::string text = kCommands;
    for (const sdg::Importer& importer : sdg::ImporterRegistry::global().importers()) {
        std::string extensions;
        for (const std::string& e : importer.extensions) extensions += (extensions.empty() ? "" : " ") + e;
        text += "  " + importer.name + (importer.readsFolders ? " (a folder of " + extensions + " files, or one of them)"
                                                              : " (" + extensions + ")") + "\n";
    }
    text += "RESULT.h5 is a SparseDG result (decompose -o); FRAME a mesh file of the sequence's connectivity.\n";
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(usage().c_str(), argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    sdg::cli::installInterruptHandler();
    const std::string command = argv[1];
    try {
        if (command == "decompose") return sdg::cli::runDecompose(argc, argv);
        if (command == "reconstruct") return sdg::cli::runReconstruct(argc, argv);
        if (command == "evaluate") return sdg::cli::runEvaluate(argc, argv);
        if (command == "info") return sdg::cli::runInfo(argc, argv);
        if (command == "export") return sdg::cli::runExport(argc, argv);
        if (command == "convert") return sdg::cli::runConvert(argc, argv);
        if (command == "bench") return sdg::cli::runBench(argc, argv);
        if (command == "fit") return sdg::cli::runFit(argc, argv);
        std::fprintf(stderr, "sparsedg: unknown command '%s'\n\n%s", command.c_str(), usage().c_str());
        return 2;
    } catch (const sdg::Cancelled&) {
        std::fprintf(stderr, "\nsparsedg: interrupted; nothing was written\n");
        return 130;
    } catch (const sdg::ParameterError& e) {
        std::fprintf(stderr, "\nsparsedg %s: %s\n", command.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "\nsparsedg %s: error: %s\n", command.c_str(), e.what());
        return 1;
    }
}
