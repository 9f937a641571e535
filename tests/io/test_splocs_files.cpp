// The reference SPLOCS tool's HDF5 files (io/splocs_files.h): its animation file in (the data set's
// copy) and out bit for bit, its components layout out, and clear errors for files that are not
// its layout. (Against the tool's own output for one input: tests/io/test_splocs_interop.cpp.)
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/make_sequence.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"
#include "../support.h"


using namespace sdg;
namespace fs = std::filesystem;

namespace {

// A consistent result of K = 3 on a 12-vertex grid, values not round in binary.
Decomposition vertexResult(Method method) {
    const TriangleMesh mesh = test::grid(1.0, 0.5, 3, 2);
    Decomposition d;
    d.settings.method = method;
    d.settings.solver.components = 3;
    d.faces = mesh.faces;
    d.reference = mesh.vertices;
    d.normalization.offset = Eigen::RowVector3d(0.25, -1.5, 3.0);
    d.normalization.scale = 0.1 + 1.0 / 3.0;
    const int F = 4, K = 3, E = d.elementCount(), b = d.blockSize();
    d.solution.weights = Eigen::MatrixXd::NullaryExpr(F, K, [](Eigen::Index r, Eigen::Index c) { return std::sin(1.0 + r + 7 * c); });
    d.solution.components.resize(K, b * E);
    for (int r = 0; r < K; ++r)
        for (int c = 0; c < b * E; ++c) d.solution.components(r, c) = (c % 5 == 0) ? 0.0 : std::cos(0.5 + r * 31 + c) / 7.0;
    d.solution.penalties = Eigen::MatrixXd::Constant(K, E, 0.5);
    d.solution.centres = {E - 1, 0, E / 2};
    d.poses = PoseLibrary(K);
    return d;
}

std::vector<std::string> entries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// An HDF5 file holding float64 `verts` and int64 `tris` of the given shapes (zeros), or only one
// of them when the other's shape is empty.
void writeAnimationLike(const std::string& path, const std::vector<hsize_t>& verts, const std::vector<hsize_t>& tris) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(file >= 0);
    for (const auto& [name, dims, type] : {std::tuple<const char*, std::vector<hsize_t>, hid_t>{"verts", verts, H5T_IEEE_F64LE},
                                           std::tuple<const char*, std::vector<hsize_t>, hid_t>{"tris", tris, H5T_STD_I64LE}}) {
        if (dims.empty()) continue;
        hsize_t count = 1;
        for (hsize_t d : dims) count *= d;
        const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
        const hid_t ds = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        REQUIRE(ds >= 0);
        if (type == H5T_IEEE_F64LE) {
            const std::vector<double> zeros(count, 0.0);
            if (count) REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data()) >= 0);
        } else {
            std::vector<int64_t> values(count);
            for (size_t i = 0; i < values.size(); ++i) values[i] = static_cast<int64_t>(i % 3);
            if (count) REQUIRE(H5Dwrite(ds, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
        }
        H5Dclose(ds);
        H5Sclose(space);
    }
    H5Fclose(file);
}

}  // namespace

TEST_CASE("the reference tool's animation file loads as a sequence", "[splocs_files]") {
    const std::string folder = test::dataPath("splocs-cyl5k");
    const MeshSequence s = loadSplocsAnimation(folder + "/reference-tool-files/animation_input.h5");
    REQUIRE(s.frameCount() == 40);
    REQUIRE(s.vertexCount() == 5120);
    REQUIRE(s.triangleCount() == 10112);
    CHECK(s.frameNames.at(3) == "animation_input.h5 frame 3");

    // The same frames as the float64 copy of the OBJ frames the tool was run on (float32 here).
    const MeshSequence& frames = test::dataSequence("splocs-cyl5k");
    REQUIRE(frames.vertexCount() == 5120);
    CHECK((s.frames[0] - frames.frames[0]).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(s.faces == frames.faces);
    CHECK((s.frames[39] - frames.frames[39]).cwiseAbs().maxCoeff() < 1e-6);

    CHECK_THAT(test::inputErrorOf([&] { loadSplocsAnimation(folder + "/reference-tool-files/no-such.h5"); }),
               Catch::Contains("no-such.h5"));
}

TEST_CASE("vertex results export in the reference tool's components layout", "[splocs_files]") {
    test::TempDir dir;
    const Decomposition d = vertexResult(Method::Vertex);
    const std::string path = dir.file("components.h5");
    saveSplocsComponents(path, d);
    CHECK(entries(dir.path()) == std::vector<std::string>{"components.h5"});

    // Not a result file, and refused for deformation-gradient results.
    CHECK_THAT(test::inputErrorOf([&] { loadDecomposition(path); }), Catch::Contains("not a SparseDG result"));
    CHECK_THROWS_AS(saveSplocsComponents(dir.file("dg.h5"), vertexResult(Method::DeformationGradient)),
                    ParameterError);
    CHECK_FALSE(fs::exists(dir.file("dg.h5")));

    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    auto read = [&](const char* name, hid_t memType, void* buffer, hid_t expectedFileType) {
        const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
        REQUIRE(ds >= 0);
        const hid_t type = H5Dget_type(ds);
        CHECK(H5Tequal(type, expectedFileType) > 0);
        const hid_t space = H5Dget_space(ds);
        hsize_t dims[2] = {0, 0};
        CHECK(H5Sget_simple_extent_ndims(space) == 2);
        H5Sget_simple_extent_dims(space, dims, nullptr);
        CHECK(dims[1] == 3);
        REQUIRE(H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) >= 0);
        H5Sclose(space);
        H5Tclose(type);
        H5Dclose(ds);
    };
    const Eigen::Index V = d.reference.rows();
    Positions rest(V, 3), comp1(V, 3);
    Eigen::Matrix<int64_t, Eigen::Dynamic, 3, Eigen::RowMajor> tris(d.faces.rows(), 3);
    read("default", H5T_NATIVE_DOUBLE, rest.data(), H5T_IEEE_F64LE);
    read("tris", H5T_NATIVE_INT64, tris.data(), H5T_STD_I64LE);
    read("comp001", H5T_NATIVE_DOUBLE, comp1.data(), H5T_IEEE_F64LE);
    CHECK(H5Lexists(file, "comp002", H5P_DEFAULT) > 0);
    CHECK(H5Lexists(file, "comp003", H5P_DEFAULT) == 0);
    H5Fclose(file);

    const Positions expectedRest = d.normalization.toInput(d.reference);
    CHECK(rest == expectedRest);
    CHECK(tris == d.faces.cast<int64_t>());
    for (Eigen::Index v = 0; v < V; ++v)
        for (int j = 0; j < 3; ++j)
            CHECK(comp1(v, j) - rest(v, j) ==
                  Approx(d.solution.components(1, 3 * v + j) * d.normalization.scale).margin(1e-9));
}

TEST_CASE("an animation file keeps every bit of every coordinate", "[splocs_files]") {
    // Awkward doubles: random bit patterns (finite), subnormals, negative zero, huge and tiny.
    const TriangleMesh mesh = test::grid(1.0, 1.0, 6, 5);
    std::mt19937_64 bits(12345);
    std::vector<Positions> frames;
    for (int f = 0; f < 7; ++f) {
        Positions p = mesh.vertices;
        for (Eigen::Index i = 0; i < p.size(); ++i) {
            double v;
            do {
                const std::uint64_t b = bits();
                std::memcpy(&v, &b, sizeof v);
            } while (!std::isfinite(v));
            if (f > 0) p.data()[i] = v;  // frame 0 stays the valid reference mesh
        }
        frames.push_back(p);
    }
    frames[3](0, 0) = -0.0;
    frames[3](1, 1) = std::numeric_limits<double>::denorm_min();
    frames[3](2, 2) = std::numeric_limits<double>::max();
    const MeshSequence s = makeSequence(mesh.faces, frames, std::vector<std::string>(7, "f"));

    test::TempDir dir;
    const std::string path = dir.file("animation.h5");
    saveSplocsAnimation(path, s);
    const MeshSequence back = loadSplocsAnimation(path);
    REQUIRE(back.frameCount() == 7);
    CHECK(back.faces == s.faces);
    for (int f = 0; f < 7; ++f)
        CHECK(std::memcmp(back.frames[f].data(), s.frames[f].data(), sizeof(double) * s.frames[f].size()) == 0);
    CHECK(std::signbit(back.frames[3](0, 0)));
    for (const auto& entry : fs::directory_iterator(dir.path()))  // written atomically: no temporary left
        CHECK(entry.path().filename() == "animation.h5");
    // The reference tool's layout and types: verts float64 F x V x 3, tris int64 M x 3.
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    for (const auto& [name, type, rank, first] :
         {std::tuple<const char*, hid_t, int, hsize_t>{"verts", H5T_IEEE_F64LE, 3, 7},
          std::tuple<const char*, hid_t, int, hsize_t>{"tris", H5T_STD_I64LE, 2, 60}}) {
        const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
        REQUIRE(ds >= 0);
        const hid_t t = H5Dget_type(ds), space = H5Dget_space(ds);
        CHECK(H5Tequal(t, type) > 0);
        hsize_t dims[3] = {0, 0, 0};
        CHECK(H5Sget_simple_extent_ndims(space) == rank);
        H5Sget_simple_extent_dims(space, dims, nullptr);
        CHECK(dims[0] == first);
        H5Sclose(space);
        H5Tclose(t);
        H5Dclose(ds);
    }
    H5Fclose(file);
}

TEST_CASE("an animation file that is not the tool's layout names the file and the dataset", "[splocs_files]") {
    test::TempDir dir;
    const auto errorOf = [&](const std::vector<hsize_t>& verts, const std::vector<hsize_t>& tris) {
        const std::string path = dir.file("bad.h5");
        writeAnimationLike(path, verts, tris);
        return test::inputErrorOf([&] { loadSplocsAnimation(path); });
    };
    const std::string file = dir.file("bad.h5");
    CHECK(errorOf({}, {2, 3}) == file + ": dataset /verts is missing");
    CHECK(errorOf({2, 4, 3}, {}) == file + ": dataset /tris is missing");
    CHECK(errorOf({2, 4, 2}, {2, 3}) == file + ": dataset /verts has shape 2 x 4 x 2, expected F x N x 3");
    CHECK(errorOf({2, 4, 3}, {2, 4}) == file + ": dataset /tris has shape 2 x 4, expected M x 3");
    CHECK(errorOf({0, 4, 3}, {2, 3}) == file + ": dataset /verts is empty");
    // tris counts 0 1 2 0 1 2 ...: with 2 vertices, vertex 2 is out of range.
    CHECK(errorOf({1, 2, 3}, {1, 3}) == file + ": dataset /tris: triangle 0 refers to vertex 2 but there are 2 vertices");
    // The frames get the checks of any sequence: all-zero positions are a degenerate reference.
    CHECK_THAT(errorOf({1, 3, 3}, {1, 3}), Catch::StartsWith("bad.h5 frame 0: "));
    // Not HDF5 at all.
    test::writeText(dir.file("text.h5"), "not hdf5");
    CHECK(test::inputErrorOf([&] { loadSplocsAnimation(dir.file("text.h5")); }) == dir.file("text.h5") + ": not an HDF5 file");
}

TEST_CASE("saving an animation refuses a sequence without frames, and the importer takes the tool's files only", "[splocs_files]") {
    test::TempDir dir;
    MeshSequence empty;
    CHECK_THROWS_AS(saveSplocsAnimation(dir.file("none.h5"), empty), ParameterError);
    CHECK(entries(dir.path()).empty());

    const TriangleMesh mesh = test::grid(1.0, 1.0, 2, 2);
    saveSplocsAnimation(dir.file("animation.h5"), makeSequence(mesh.faces, {mesh.vertices}, {"rest"}));
    saveDecomposition(dir.file("result.h5"), vertexResult(Method::Vertex));
    const Importer importer = splocsAnimationImporter();
    CHECK(importer.canRead(dir.file("animation.h5")));
    CHECK_FALSE(importer.canRead(dir.file("result.h5")));
    CHECK_FALSE(importer.canRead(dir.file("missing.h5")));
    const MeshSequence read = importer.read(dir.file("animation.h5"), ImportOptions{}, {});
    CHECK(read.frames[0] == mesh.vertices);
    CHECK(read.frameNames == std::vector<std::string>{"animation.h5 frame 0"});
}
