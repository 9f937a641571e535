// sparsedg convert: a sequence from one container to the other, losslessly. A folder of frames
// becomes one HDF5 animation file in the reference SPLOCS tool's layout (float64, compressed;
// read back and compared bit for bit before the command succeeds), and such a file becomes a
// folder of OBJ frames (17 significant digits, so the doubles survive the text exactly).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "commands.h"
#include "progress_printer.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/mesh_io.h"
#include "sparsedg/io/result_file.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg convert INPUT -o OUTPUT [--stem NAME] [-q]\n"
    "\n"
    "Converts a mesh sequence without changing a bit of it:\n"
    "  FOLDER -o FILE.h5    a folder of OBJ/OFF/PLY frames (natural order) to one HDF5 animation file\n"
    "                       in the reference SPLOCS tool's layout: verts float64 F x N x 3, tris int64\n"
    "                       M x 3 (shuffle + deflate); the file is read back and compared bit for bit\n"
    "  FILE.h5 -o FOLDER    such a file to OBJ frames STEM_0000.obj ... (default stem: frame)\n"
    "Every command that takes a FOLDER of frames also takes the .h5 file.\n";

bool isHdf5Name(const std::string& path) {
    const std::string ext = std::filesystem::u8path(path).extension().string();
    return ext == ".h5" || ext == ".hdf5";
}

bool sameBits(const MeshSequence& a, const MeshSequence& b) {
    if (a.faces != b.faces || a.frames.size() != b.frames.size()) return false;
    for (size_t f = 0; f < a.frames.size(); ++f) {
        if (a.frames[f].rows() != b.frames[f].rows()) return false;
        if (std::memcmp(a.frames[f].data(), b.frames[f].data(), sizeof(double) * a.frames[f].size()) != 0) return false;
    }
    return true;
}

}  // namespace

int runConvert(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help", "--quiet"}, {"--output", "--stem"}, {{"-h", "--help"}, {"-q", "--quiet"}, {"-o", "--output"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("--output")) {
        std::fputs(kHelp, stderr);
        return 2;
    }
    const std::string input = args.positional()[0], output = args.text("--output");
    const bool quiet = args.has("--quiet");
    ProgressPrinter printer(quiet);
    const MeshSequence sequence = loadSequence(input, printer.callback());
    if (isHdf5Name(output)) {
        saveSplocsAnimation(output, sequence);
        if (!sameBits(loadSplocsAnimation(output), sequence))
            throw Error(output + ": read back, it differs from " + input + " (HDF5 conversion not exact)");
    } else {
        if (std::filesystem::is_regular_file(std::filesystem::u8path(output)))
            throw ParameterError("-o " + output + ": a file; give a folder, or a name ending in .h5");
        std::filesystem::create_directories(std::filesystem::u8path(output));
        const std::string stem = args.text("--stem", "frame");
        const int count = sequence.frameCount();
        for (int f = 0; f < count; ++f)
            writeObj((std::filesystem::u8path(output) / numberedObjName(stem, f, count)).string(), sequence.frames[f],
                     sequence.faces);
    }
    printer.finishLine();
    if (!quiet)
        std::printf("%s: %d frames, %d vertices, %d triangles -> %s\n", input.c_str(), sequence.frameCount(),
                    sequence.vertexCount(), sequence.triangleCount(), output.c_str());
    return 0;
}

}  // namespace sdg::cli
