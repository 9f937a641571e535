// sparsedg convert: a sequence from one container to the other, losslessly. A folder of frames
// becomes one HDF5 animation file in the reference SPLOCS tool's layout (float64, compressed;
// read back and compared bit for bit before the command succeeds), and any input the loader
// reads (such a file, a folder, an FBX/glTF/Collada scene) becomes a folder of OBJ frames (17
// significant digits, so the doubles survive the text exactly).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "commands.h"
#include "progress_printer.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"

namespace sdg::cli {

namespace {

const char* kHelp =
    "usage: sparsedg convert INPUT -o OUTPUT [--stem NAME] [--fps N] [--mesh NAME] [--animation NAME] [-q]\n"
    "\n"
    "Converts a mesh sequence without changing a bit of it:\n"
    "  INPUT -o FILE.h5     the sequence as one HDF5 animation file in the reference SPLOCS tool's\n"
    "                       layout: verts float64 F x N x 3, tris int64 M x 3 (shuffle + deflate);\n"
    "                       the file is read back and compared bit for bit\n"
    "  INPUT -o FOLDER      the sequence as OBJ frames STEM_0000.obj ... (default stem: frame) in a\n"
    "                       new or empty folder (a folder with files in it is refused)\n"
    "INPUT is anything the other commands read: a folder of OBJ/OFF/PLY frames (natural order), such\n"
    "an .h5 file, or an FBX, glTF or Collada scene (sampled and welded as the import options say).\n";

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
    std::set<std::string> options = importOptionNames();
    options.insert({"--output", "--stem"});
    const Arguments args(argc, argv, 2, {"--help", "--quiet"}, options, {{"-h", "--help"}, {"-q", "--quiet"}, {"-o", "--output"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        std::fputs(importOptionsHelp(), stdout);
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("--output")) {
        std::fputs(kHelp, stderr);
        return 2;
    }
    const std::string input = args.positional()[0], output = args.text("--output");
    const bool quiet = args.has("--quiet");
    ProgressPrinter printer(quiet);
    const ImportOptions importOptions = parseImportOptions(args);
    const bool toFolder = !isHdf5Name(output);
    const std::filesystem::path folder = std::filesystem::u8path(output);
    std::error_code ec;
    if (toFolder && std::filesystem::is_regular_file(folder, ec))
        throw ParameterError("-o " + output + ": a file; give a folder, or a name ending in .h5");
    // Frames are never mixed with what a folder already holds.
    if (toFolder && std::filesystem::is_directory(folder, ec) && !std::filesystem::is_empty(folder, ec))
        throw ParameterError("-o " + output + ": the folder is not empty; give a new or empty folder");
    const MeshSequence sequence = loadSequence(input, printer.callback(), importOptions);
    if (isHdf5Name(output)) {
        saveSplocsAnimation(output, sequence);
        if (!sameBits(loadSplocsAnimation(output), sequence))
            throw Error(output + ": read back, it differs from " + input + " (HDF5 conversion not exact)");
    } else {
        std::filesystem::create_directories(std::filesystem::u8path(output));
        const std::string stem = args.text("--stem", "frame");
        const int count = sequence.frameCount();
        for (int f = 0; f < count; ++f)
            writeObj((std::filesystem::u8path(output) / numberedObjName(stem, f, count)).string(), sequence.frames[f],
                     sequence.faces, sequence.surface);
    }
    printer.finishLine();
    if (!quiet) {
        std::printf("%s: %d frames, %d vertices, %d triangles", input.c_str(), sequence.frameCount(), sequence.vertexCount(),
                    sequence.triangleCount());
        if (sequence.framesPerSecond > 0) std::printf(" at %g fps", sequence.framesPerSecond);
        std::printf(" -> %s\n", output.c_str());
    }
    return 0;
}

}  // namespace sdg::cli
