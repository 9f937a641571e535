// sparsedg convert: folder of frames to an HDF5 animation file and back, without a bit changed.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"
#include "sparsedg/io/make_sequence.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

bool sameBits(const MeshSequence& a, const MeshSequence& b) {
    if (a.faces != b.faces || a.frameCount() != b.frameCount()) return false;
    for (int f = 0; f < a.frameCount(); ++f)
        if (a.frames[f].rows() != b.frames[f].rows() ||
            std::memcmp(a.frames[f].data(), b.frames[f].data(), sizeof(double) * a.frames[f].size()) != 0)
            return false;
    return true;
}

}  // namespace

TEST_CASE("convert: frames -> h5 -> frames is exact, and decompose reads both alike", "[cli][convert]") {
    test::TempDir dir;
    const MeshSequence tube = test::articulatedTube(6, 16, 12);
    test::writeObjFrames(tube, dir.file("frames"));
    std::string out;
    REQUIRE(test::runCli("convert " + quoted(dir.file("frames")) + " -o " + quoted(dir.file("tube.h5")), &out) == 0);
    CHECK_THAT(out, Catch::Contains("6 frames, 192 vertices, 352 triangles"));
    const MeshSequence packed = loadSplocsAnimation(dir.file("tube.h5"));
    CHECK(sameBits(packed, tube));

    REQUIRE(test::runCli("convert " + quoted(dir.file("tube.h5")) + " -o " + quoted(dir.file("again")) + " -q", &out) == 0);
    CHECK(out.empty());
    const MeshSequence unpacked = loadSequenceFolder(dir.file("again"));
    CHECK(sameBits(unpacked, tube));
    CHECK(fs::path(unpacked.frameNames.at(5)).filename() == "frame_0005.obj");

    // The same decomposition from the folder and from the file (one thread: deterministic).
    const std::string options = " -K 3 --iterations 3 --threads 1 -q";
    REQUIRE(test::runCli("decompose " + quoted(dir.file("frames")) + " -o " + quoted(dir.file("a.h5")) + options, &out) == 0);
    REQUIRE(test::runCli("decompose " + quoted(dir.file("tube.h5")) + " -o " + quoted(dir.file("b.h5")) + options, &out) == 0);
    const Decomposition a = loadDecomposition(dir.file("a.h5")), b = loadDecomposition(dir.file("b.h5"));
    CHECK(a.solution.objective == b.solution.objective);
    CHECK(a.solution.components == b.solution.components);
}

TEST_CASE("convert: refuses what it cannot do, naming it", "[cli][convert]") {
    test::TempDir dir;
    std::string out;
    CHECK(test::runCli("convert --help", &out) == 0);
    CHECK_THAT(out, Catch::Contains("bit for bit"));
    CHECK(test::runCli("convert " + quoted(dir.path()), &out) == 2);  // no -o
    test::writeObjFrames(test::articulatedTube(2, 8, 4), dir.file("frames"));
    test::writeText(dir.file("plain.txt"), "x");
    CHECK(test::runCli("convert " + quoted(dir.file("frames")) + " -o " + quoted(dir.file("plain.txt")), &out) == 2);
    CHECK_THAT(out, Catch::Contains("plain.txt"));
    CHECK(test::runCli("convert " + quoted(dir.file("missing")) + " -o " + quoted(dir.file("x.h5")), &out) == 1);
    CHECK_THAT(out, Catch::Contains("missing"));
    CHECK_FALSE(fs::exists(dir.file("x.h5")));
}
