// The importer registry: one place that says which paths load as sequences and how. (Which
// importers it starts with: tests/io/test_built_in_importers.cpp.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <hdf5.h>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/make_sequence.h"
#include "sparsedg/io/splocs_files.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

// The reference tool's animation layout: verts float32 F x N x 3, tris int64 M x 3.
void writeSplocsAnimation(const std::string& path, const std::vector<Positions>& frames, const Triangles& faces) {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(file >= 0);
    std::vector<float> verts;
    for (const Positions& p : frames)
        for (Eigen::Index i = 0; i < p.rows(); ++i)
            for (int j = 0; j < 3; ++j) verts.push_back(static_cast<float>(p(i, j)));
    std::vector<long long> tris;
    for (Eigen::Index t = 0; t < faces.rows(); ++t)
        for (int j = 0; j < 3; ++j) tris.push_back(faces(t, j));
    const hsize_t vdims[3] = {frames.size(), static_cast<hsize_t>(frames[0].rows()), 3};
    const hsize_t tdims[2] = {static_cast<hsize_t>(faces.rows()), 3};
    const hid_t vspace = H5Screate_simple(3, vdims, nullptr), tspace = H5Screate_simple(2, tdims, nullptr);
    const hid_t v = H5Dcreate2(file, "verts", H5T_IEEE_F32LE, vspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t t = H5Dcreate2(file, "tris", H5T_STD_I64LE, tspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(H5Dwrite(v, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, verts.data()) >= 0);
    REQUIRE(H5Dwrite(t, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, tris.data()) >= 0);
    H5Dclose(v);
    H5Dclose(t);
    H5Sclose(vspace);
    H5Sclose(tspace);
    H5Fclose(file);
}

// A small two-frame sequence with float32-exact coordinates.
MeshSequence smallSequence() {
    const TriangleMesh g = test::grid(1.0, 1.0, 4, 4);
    Positions bent = g.vertices;
    bent.col(2) = 0.25 * g.vertices.col(0).array().square();
    return makeSequence(g.faces, {g.vertices, bent}, {"a", "b"});
}

}  // namespace

TEST_CASE("a folder, or one of its frame files, loads as the folder's sequence", "[importer]") {
    const std::string example = test::sourcePath("resources/example");
    const MeshSequence direct = loadSequenceFolder(example);
    const MeshSequence viaFolder = loadSequence(example);
    const std::string frame = listFrameFiles(example).at(3);
    CHECK(ImporterRegistry::global().sequencePath(frame) == fs::path(example).string());
    const MeshSequence viaFrame = loadSequence(frame);
    for (const MeshSequence* s : {&viaFolder, &viaFrame}) {
        REQUIRE(s->frameCount() == direct.frameCount());
        CHECK(s->faces == direct.faces);
        CHECK(s->frames.back() == direct.frames.back());
    }
    CHECK(ImporterRegistry::global().find(example)->name == "OBJ, OFF or PLY frames");
}

TEST_CASE("the reference tool's animation .h5 loads, a SparseDG result .h5 is told apart by content", "[importer]") {
    test::TempDir dir;
    const MeshSequence small = smallSequence();
    // Named like a result, holding an animation; and a result named like an animation.
    const std::string animation = dir.file("result.h5");
    writeSplocsAnimation(animation, small.frames, small.faces);
    DecompositionSettings settings;
    settings.method = Method::Vertex;
    settings.solver.components = 2;
    settings.solver.iterations = 1;
    settings.solver.tolerance = 0;
    const std::string result = dir.file("animation.hdf5");
    saveDecomposition(result, decompose(small, settings));

    CHECK(isHdf5File(animation));
    CHECK(isHdf5File(result));
    CHECK_FALSE(isResultFile(animation));
    CHECK(isResultFile(result));
    CHECK_FALSE(isResultFile(dir.file("missing.h5")));
    test::writeText(dir.file("text.h5"), "not hdf5");
    CHECK_FALSE(isHdf5File(dir.file("text.h5")));
    CHECK_FALSE(isResultFile(dir.file("text.h5")));

    const MeshSequence loaded = loadSequence(animation);
    REQUIRE(loaded.frameCount() == 2);
    CHECK(loaded.faces == small.faces);
    CHECK(loaded.frames[1] == small.frames[1]);  // the grid's coordinates are exact in float32
    CHECK(ImporterRegistry::global().find(animation)->name == splocsAnimationImporter().name);

    // A result is no animation: refused, naming the file and why.
    CHECK_FALSE(ImporterRegistry::global().find(result));
    const std::string message = test::inputErrorOf([&] { loadSequence(result); });
    CHECK_THAT(message, Catch::StartsWith(result + ": not a file the Reference SPLOCS animation importer reads"));
    // Not HDF5 at all: refused the same way.
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.file("text.h5")); }), Catch::StartsWith(dir.file("text.h5") + ": "));

    // The shared file written by the reference tool itself.
    const MeshSequence tool = loadSequence(test::dataPath("splocs-cyl5k/reference-tool-files/animation_input.h5"));
    CHECK(tool.frameCount() == 40);
    CHECK(tool.vertexCount() == 5120);
}

TEST_CASE("unknown and missing paths name the path and the supported extensions", "[importer]") {
    test::TempDir dir;
    test::writeText(dir.file("notes.txt"), "x");
    CHECK(test::inputErrorOf([&] { loadSequence(dir.file("notes.txt")); }) ==
          dir.file("notes.txt") + ": expected a folder of frames or an animation file (.obj, .off, .ply, .h5, .hdf5, .fbx, .gltf, .glb, .dae)");
    CHECK(test::inputErrorOf([&] { loadSequence(dir.file("gone")); }) == dir.file("gone") + ": no such file or folder");
    // An empty folder: the frame importer says what is missing.
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.path()); }), Catch::Contains("no mesh files (.obj, .off or .ply)"));
}

TEST_CASE("a new format is one registration", "[importer]") {
    test::TempDir dir;
    const MeshSequence small = smallSequence();
    ImporterRegistry registry;
    int reads = 0;
    Importer planted;
    planted.name = "Planted";
    planted.extensions = {".tst"};
    planted.canRead = [](const std::string& path) { return fs::exists(path); };
    planted.read = [&](const std::string& path, const ImportOptions&, const ProgressCallback& progress) {
        ++reads;
        reportProgress(progress, {"loading", 1, 1, 0.0, path});
        return small;
    };
    registry.add(planted);
    test::writeText(dir.file("seq.TST"), "anything");
    CHECK(registry.hasExtension(dir.file("seq.TST")));
    CHECK(registry.supportedExtensions().back() == ".tst");
    CHECK_THAT(registry.fileDialogFilter("All"), Catch::EndsWith(";;Planted (*.tst)"));
    const MeshSequence loaded = registry.loadSequence(dir.file("seq.TST"));
    CHECK(reads == 1);
    CHECK(loaded.frames[1] == small.frames[1]);
    // Cancellation reaches the importer's progress reports.
    CHECK_THROWS_AS(registry.loadSequence(dir.file("seq.TST"), [](const ProgressInfo&) { return false; }), Cancelled);
    // The global registry is untouched.
    CHECK_FALSE(ImporterRegistry::global().hasExtension(dir.file("seq.tst")));
    CHECK_THROWS_AS(registry.add(Importer{}), ParameterError);
}
