// Result files (HDF5): round trip, atomic saving, damaged and foreign files. (The reference
// SPLOCS tool's files: tests/io/test_splocs_files.cpp.)
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <unistd.h>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/io/result_file.h"
#include "../support.h"
#include "hand_built_result.h"

// The library links HDF5 privately; Debian's serial headers are reachable from /usr/include.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#define SPARSEDG_TEST_HDF5 1
#elif __has_include(<hdf5/serial/hdf5.h>)
#include <hdf5/serial/hdf5.h>
#define SPARSEDG_TEST_HDF5 1
#endif

using namespace sdg;
namespace fs = std::filesystem;

using test::handBuilt;
using test::handBuiltSurface;
using test::requireEqual;
using test::requireSamePoses;
using test::value;

namespace {

std::vector<std::string> folderEntries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The message of the InputError that `load` throws ("" if it throws nothing or something else).
template <typename Fn>
std::string inputErrorMessage(Fn load) {
    try {
        load();
    } catch (const InputError& e) {
        return e.what();
    } catch (...) {
        return "(another exception)";
    }
    return "(no exception)";
}

}  // namespace

TEST_CASE("a decomposition survives a save/load round trip bit for bit", "[result_file]") {
    test::TempDir dir;
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        for (bool motions : {false, true}) {
            const Decomposition d = handBuilt(method, motions);
            const std::string path = dir.file(std::string("result-") + methodName(method) + (motions ? "-m" : "") + ".sdg.h5");
            saveDecomposition(path, d);
            requireEqual(d, loadDecomposition(path));
        }
    }
    // No temporary siblings are left behind.
    for (const std::string& name : folderEntries(dir.path())) CHECK(name.find(".tmp-") == std::string::npos);
    CHECK(folderEntries(dir.path()).size() == 4);
}

TEST_CASE("saving replaces an existing file", "[result_file]") {
    test::TempDir dir;
    const std::string path = dir.file("r.h5");
    Decomposition first = handBuilt(Method::Vertex, false);
    saveDecomposition(path, first);
    Decomposition second = handBuilt(Method::DeformationGradient, true);
    saveDecomposition(path, second);
    requireEqual(second, loadDecomposition(path));
    CHECK(folderEntries(dir.path()) == std::vector<std::string>{"r.h5"});
}

TEST_CASE("a failed save leaves the previous file intact", "[result_file]") {
    test::TempDir dir;
    const Decomposition d = handBuilt(Method::DeformationGradient, false);

    SECTION("missing folder") {
        const std::string path = dir.file("no-such-folder/r.h5");
        try {
            saveDecomposition(path, d);
            FAIL("saving into a missing folder succeeded");
        } catch (const Error& e) {
            CHECK_THAT(e.what(), Catch::Contains(path));
        }
    }

    SECTION("read-only folder") {
        const std::string folder = dir.file("ro");
        fs::create_directory(folder);
        const std::string path = folder + "/r.h5";
        saveDecomposition(path, d);
        const std::string before = test::readText(path);
        fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
        // As root, permissions do not stop writing; then the missing-folder case covers it.
        const bool enforced = ::access(folder.c_str(), W_OK) != 0;
        if (enforced) {
            Decomposition other = handBuilt(Method::Vertex, true);
            CHECK_THROWS_AS(saveDecomposition(path, other), Error);
            CHECK(test::readText(path) == before);
            CHECK(folderEntries(folder) == std::vector<std::string>{"r.h5"});
        }
        fs::permissions(folder, fs::perms::owner_all);
        if (!enforced) WARN("running with write access to read-only folders (root?): read-only check skipped");
    }

    SECTION("inconsistent decomposition") {
        const std::string path = dir.file("r.h5");
        saveDecomposition(path, d);
        const std::string before = test::readText(path);
        Decomposition broken = d;
        broken.solution.penalties.resize(3, 2);
        try {
            saveDecomposition(path, broken);
            FAIL("saving an inconsistent decomposition succeeded");
        } catch (const ParameterError& e) {
            CHECK_THAT(e.what(), Catch::Contains("/lambda"));
        }
        CHECK(test::readText(path) == before);
        CHECK(folderEntries(dir.path()) == std::vector<std::string>{"r.h5"});
    }
}

TEST_CASE("damaged and foreign files give an InputError naming the file", "[result_file]") {
    test::TempDir dir;
    const std::string good = dir.file("good.h5");
    saveDecomposition(good, handBuilt(Method::DeformationGradient, true));
    const std::string contents = test::readText(good);

    SECTION("truncated") {
        const std::string path = dir.file("truncated.h5");
        test::writeText(path, contents.substr(0, contents.size() / 2));
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }), Catch::Contains(path));
    }
    SECTION("every truncation length") {
        // No cut may crash the loader or load silently.
        const std::string path = dir.file("cut.h5");
        for (size_t length : {size_t(0), size_t(7), size_t(100), size_t(512), size_t(2048), contents.size() - 1}) {
            test::writeText(path, contents.substr(0, length));
            CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }), Catch::Contains(path));
        }
    }
    SECTION("not HDF5") {
        const std::string path = dir.file("text.h5");
        test::writeText(path, "this is not an HDF5 file\n");
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }), Catch::Contains(path) && Catch::Contains("not an HDF5"));
    }
    SECTION("missing file") {
        const std::string path = dir.file("missing.h5");
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }), Catch::Contains(path));
    }
    SECTION("the reference tool's files are foreign") {
        const std::string path =
            test::dataPath("splocs-cyl5k/reference-tool-files/components_K10.h5");
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("not a SparseDG result"));
    }
#ifdef SPARSEDG_TEST_HDF5
    SECTION("a foreign HDF5 file with a random dataset") {
        const std::string path = dir.file("foreign.h5");
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        REQUIRE(file >= 0);
        const hsize_t dims[2] = {4, 5};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        const hid_t ds = H5Dcreate2(file, "random", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        std::vector<double> data(20);
        for (int i = 0; i < 20; ++i) data[i] = value(i);
        H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
        H5Dclose(ds);
        H5Sclose(space);
        H5Fclose(file);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }), Catch::Contains(path));
    }
    SECTION("a dataset with the wrong shape is named") {
        // Replace /lambda (K x E) by a 3 x 2 one; then, in a fresh copy, drop /centres.
        const std::string path = dir.file("shape.h5");
        test::writeText(path, contents);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        REQUIRE(file >= 0);
        REQUIRE(H5Ldelete(file, "/lambda", H5P_DEFAULT) >= 0);
        const hsize_t dims[2] = {3, 2};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        const hid_t ds = H5Dcreate2(file, "/lambda", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        REQUIRE(ds >= 0);
        H5Dclose(ds);
        H5Sclose(space);
        H5Fclose(file);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/lambda") && Catch::Contains("K x M"));

        test::writeText(path, contents);
        file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        REQUIRE(H5Ldelete(file, "/centres", H5P_DEFAULT) >= 0);
        H5Fclose(file);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }), Catch::Contains("/centres"));
    }
#endif
}

#ifdef SPARSEDG_TEST_HDF5
namespace {
// Overwrites the root attribute "version" of a saved file in place.
void setFormatVersion(const std::string& path, int version) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t attribute = H5Aopen(file, "version", H5P_DEFAULT);
    REQUIRE(attribute >= 0);
    const int32_t value = version;
    REQUIRE(H5Awrite(attribute, H5T_NATIVE_INT32, &value) >= 0);
    H5Aclose(attribute);
    H5Fclose(file);
}
}  // namespace

TEST_CASE("files of the previous format version load, newer versions are refused by number", "[result_file]") {
    test::TempDir dir;
    const Decomposition d = handBuilt(Method::DeformationGradient, true);
    const std::string path = dir.file("r.h5");
    saveDecomposition(path, d);
    setFormatVersion(path, 1);
    requireEqual(d, loadDecomposition(path));
    for (int unreadable : {0, 99}) {
        setFormatVersion(path, unreadable);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("version " + std::to_string(unreadable)));
    }
}
#endif

TEST_CASE("the pose library is stored in /poses, and without poses the group is absent and loads empty", "[result_file][poses]") {
    test::TempDir dir;
    Decomposition d = handBuilt(Method::Vertex, false);
    const std::string path = dir.file("poses.h5");
    saveDecomposition(path, d);
    const Decomposition loaded = loadDecomposition(path);
    requireSamePoses(d.poses, loaded.poses);
    CHECK(loaded.poses.componentCount() == 3);

    // The library passed beside the decomposition is the one saved (the studio's edited library).
    PoseLibrary edited(3);
    edited.add("only", Eigen::Vector3d(value(700), value(701), value(702)));
    saveDecomposition(path, d, edited);
    requireSamePoses(edited, loadDecomposition(path).poses);
    // Poses of another K are refused before anything is written.
    PoseLibrary wrongK(2);
    wrongK.add("two", Eigen::Vector2d(1.0, 2.0));
    CHECK_THROWS_AS(saveDecomposition(path, d, wrongK), ParameterError);
    requireSamePoses(edited, loadDecomposition(path).poses);

    d.poses = PoseLibrary();
    saveDecomposition(path, d);
    const Decomposition empty = loadDecomposition(path);
    CHECK(empty.poses.empty());
    CHECK(empty.poses.componentCount() == 3);
#ifdef SPARSEDG_TEST_HDF5
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    CHECK(H5Lexists(file, "/poses", H5P_DEFAULT) == 0);
    H5Fclose(file);
#endif
}

TEST_CASE("the poses' local edits are stored beside them and load bit for bit", "[result_file][poses]") {
    test::TempDir dir;
    const Decomposition d = handBuilt(Method::DeformationGradient, false);  // K = 3, 12 vertices
    const std::string path = dir.file("edits.h5");
    PoseLibrary poses(3);
    poses.add("plain", Eigen::Vector3d(0.1, 0.2, 0.3));
    LocalEdit one{{4}, 0.2, Eigen::Vector3d(value(1), -value(2), value(3)), {}, Positions(1, 3)};
    one.offsets << value(4), value(5), -value(6);
    LocalEdit two{{1, 7}, 0.35, Eigen::Vector3d(-value(7), value(8), 0.0), {11}, Positions(3, 3)};  // 11 held
    two.offsets << value(9), 0, 0, 0, value(10), 0, 0, 0, -value(11);
    poses.add("one edit", EditedPose{Eigen::Vector3d(0.5, 0, -0.25), {one}});
    poses.add("plain too", Eigen::Vector3d(1, 1, 1));
    poses.add("two edits", EditedPose{Eigen::Vector3d(0, 0, 0), {two, one}});
    saveDecomposition(path, d, poses);
    const PoseLibrary loaded = loadDecomposition(path).poses;
    requireSamePoses(poses, loaded);
    CHECK(loaded == poses);
    CHECK(loaded.at(3).edits.size() == 2);
    CHECK(loaded.at(3).edits[0].holds == std::vector<int>{11});
    CHECK(loaded.at(0).edits.empty());
    // An edit around a vertex the mesh does not have is refused before anything is written.
    PoseLibrary outside(3);
    outside.add("outside", EditedPose{Eigen::Vector3d(0, 0, 0), {LocalEdit{{12}, 0.2, Eigen::Vector3d(1, 0, 0), {}, {}}}});
    CHECK_THROWS_WITH(saveDecomposition(path, d, outside), Catch::Contains("vertex 12") && Catch::Contains("12 vertices"));
    CHECK(loadDecomposition(path).poses == poses);
}

#ifdef SPARSEDG_TEST_HDF5
namespace {
// Replaces dataset `name` of a saved file by a float64 one of shape rows x cols (all zeros).
void replaceWithDoubles(const std::string& path, const char* name, hsize_t rows, hsize_t cols) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    REQUIRE(H5Ldelete(file, name, H5P_DEFAULT) >= 0);
    const hsize_t dims[2] = {rows, cols};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t ds = H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(ds >= 0);
    const std::vector<double> zeros(static_cast<size_t>(rows * cols), 0.0);
    REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data()) >= 0);
    H5Dclose(ds);
    H5Sclose(space);
    H5Fclose(file);
}

// Rewrites the fixed-length string dataset /poses/names with `names` (same width).
void rewritePoseNames(const std::string& path, const std::vector<std::string>& names) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t ds = H5Dopen2(file, "/poses/names", H5P_DEFAULT);
    REQUIRE(ds >= 0);
    const hid_t type = H5Dget_type(ds);
    const size_t width = H5Tget_size(type);
    std::vector<char> packed(names.size() * width, '\0');
    for (size_t i = 0; i < names.size(); ++i) std::copy(names[i].begin(), names[i].end(), packed.begin() + i * width);
    REQUIRE(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()) >= 0);
    H5Tclose(type);
    H5Dclose(ds);
    H5Fclose(file);
}
}  // namespace

TEST_CASE("a malformed /poses is an InputError naming the file and the dataset", "[result_file][poses]") {
    test::TempDir dir;
    const std::string path = dir.file("r.h5");
    const Decomposition d = handBuilt(Method::DeformationGradient, false);  // K = 3, 3 poses
    SECTION("weights of the wrong width") {
        saveDecomposition(path, d);
        replaceWithDoubles(path, "/poses/weights", 3, 4);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses/weights") && Catch::Contains("3 x 4") &&
                       Catch::Contains("P x K = 3 x 3"));
    }
    SECTION("fewer weight rows than names") {
        saveDecomposition(path, d);
        replaceWithDoubles(path, "/poses/weights", 2, 3);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses/weights") && Catch::Contains("2 x 3"));
    }
    SECTION("two poses of the same name") {
        saveDecomposition(path, d);
        rewritePoseNames(path, {"smile", "smile", "x"});
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses: pose 1") && Catch::Contains("already exists"));
    }
    SECTION("an empty name") {
        saveDecomposition(path, d);
        rewritePoseNames(path, {"smile", "", "x"});
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses: pose 1") && Catch::Contains("empty"));
    }
    SECTION("local edits whose datasets disagree") {
        PoseLibrary poses = d.poses;
        poses.setPose(1, EditedPose{poses.at(1).weights, {LocalEdit{{2, 3}, 0.2, Eigen::Vector3d(1, 0, 0), {}, Positions::Zero(2, 3)}}});
        saveDecomposition(path, d, poses);
        REQUIRE(loadDecomposition(path).poses == poses);
        replaceWithDoubles(path, "/poses/edit_change", 1, 2);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses/edit_change") && Catch::Contains("L x K"));
        saveDecomposition(path, d, poses);
        replaceWithDoubles(path, "/poses/edit_offsets", 3, 3);
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses/edit_offsets") && Catch::Contains("N x 3"));
        saveDecomposition(path, d, poses);
        replaceWithDoubles(path, "/poses/edit_radius", 1, 1);  // 1 x 1 where L = 1 numbers are expected
        CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
                   Catch::Contains(path) && Catch::Contains("/poses/edit_radius"));
    }
}
#endif

TEST_CASE("the input's surface is stored in /surface (version 3) and loads bit for bit, and without one there is no group", "[result_file][surface]") {
    test::TempDir dir;
    Decomposition d = handBuilt(Method::DeformationGradient, true);
    REQUIRE(d.reference.rows() == 12);
    REQUIRE(d.faces.rows() == 12);
    d.surface = handBuiltSurface();
    const std::string path = dir.file("surface.h5");
    saveDecomposition(path, d);
    requireEqual(d, loadDecomposition(path));
    // Each attribute alone (the others absent) loads as it was saved.
    const Surface full = d.surface;
    for (int part = 0; part < 6; ++part) {
        Surface one;
        if (part == 0) one.texcoords = full.texcoords, one.cornerTexcoords = full.cornerTexcoords;
        if (part == 1) one.cornerNormals = full.cornerNormals, one.normalCount = full.normalCount;
        if (part == 2) one.materials = full.materials, one.triangleMaterials = full.triangleMaterials;
        if (part == 3) one.materialLibraries = full.materialLibraries, one.polygonSizes = full.polygonSizes;
        if (part == 4) one.sourceVertices = full.sourceVertices;
        if (part == 5) one.groupLines = full.groupLines;
        d.surface = one;
        saveDecomposition(path, d);
        INFO("part " << part);
        CHECK(loadDecomposition(path).surface == one);
    }
#ifdef SPARSEDG_TEST_HDF5
    d.surface = Surface();
    saveDecomposition(path, d);
    CHECK(loadDecomposition(path).surface.empty());
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    CHECK(H5Lexists(file, "/surface", H5P_DEFAULT) == 0);
    int32_t version = 0;
    const hid_t attribute = H5Aopen(file, "version", H5P_DEFAULT);
    REQUIRE(H5Aread(attribute, H5T_NATIVE_INT32, &version) >= 0);
    CHECK(version == 4);
    H5Aclose(attribute);
    H5Fclose(file);
#endif
    // A surface that does not fit the mesh is refused at saving.
    d.surface = handBuiltSurface();
    d.surface.cornerTexcoords(3, 1) = 14;
    CHECK_THROWS_AS(saveDecomposition(path, d), ParameterError);
}

TEST_CASE("a result file written by the version 2 build (before /surface) loads, with an empty surface", "[result_file][surface]") {
    // tests/io/data/result-v2.h5: `sparsedg decompose` of commit 949c5c0 on a 5 x 4 grid of 4 OBJ
    // frames, K = 2, 5 iterations (tests/io/data/README.md).
    const std::string path = test::sourcePath("tests/io/data/result-v2.h5");
    const Decomposition d = loadDecomposition(path);
    CHECK(d.componentCount() == 2);
    CHECK(d.frameCount() == 4);
    CHECK(d.reference.rows() == 20);
    CHECK(d.faces.rows() == 24);
    CHECK(d.surface.empty());
    CHECK(d.poses.empty());
    // Saved again by this build, it is version 4 and the same decomposition.
    test::TempDir dir;
    saveDecomposition(dir.file("again.h5"), d);
    requireEqual(d, loadDecomposition(dir.file("again.h5")));
}

#ifdef SPARSEDG_TEST_HDF5
namespace {
// Replaces the integer dataset `name` by one of these values and shape.
void replaceWithInts(const std::string& path, const char* name, const std::vector<hsize_t>& dims, const std::vector<int32_t>& values) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    REQUIRE(H5Ldelete(file, name, H5P_DEFAULT) >= 0);
    const hid_t space = dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t ds = H5Dcreate2(file, name, H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(ds >= 0);
    REQUIRE(H5Dwrite(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
    H5Dclose(ds);
    H5Sclose(space);
    H5Fclose(file);
}
}  // namespace

TEST_CASE("a malformed /surface is an InputError naming the file and the dataset", "[result_file][surface]") {
    test::TempDir dir;
    const std::string path = dir.file("r.h5");
    Decomposition d = handBuilt(Method::Vertex, false);
    d.surface = handBuiltSurface();
    const auto damaged = [&](const char* name, const std::vector<hsize_t>& dims, const std::vector<int32_t>& values) {
        saveDecomposition(path, d);
        replaceWithInts(path, name, dims, values);
        return inputErrorMessage([&] { loadDecomposition(path); });
    };
    std::vector<int32_t> corners(36, 0);
    corners[7] = 14;  // one past the 14 texture coordinates
    CHECK_THAT(damaged("/surface/corner_texcoords", {12, 3}, corners),
               Catch::Contains(path) && Catch::Contains("/surface/corner_texcoords") && Catch::Contains("triangle 2"));
    CHECK_THAT(damaged("/surface/corner_texcoords", {11, 3}, std::vector<int32_t>(33, 0)),
               Catch::Contains("/surface/corner_texcoords") && Catch::Contains("M x 3"));
    corners[7] = -2;
    CHECK_THAT(damaged("/surface/corner_normals", {12, 3}, corners), Catch::Contains("/surface/corner_normals"));
    CHECK_THAT(damaged("/surface/normal_count", {}, {8}), Catch::Contains("/surface/corner_normals") && Catch::Contains("of 8"));
    CHECK_THAT(damaged("/surface/triangle_materials", {12}, std::vector<int32_t>(12, 2)),
               Catch::Contains("/surface/triangle_materials") && Catch::Contains("material 2 of 2"));
    CHECK_THAT(damaged("/surface/polygon_sizes", {5}, {4, 4, 4, 4, 4}), Catch::Contains("/surface/polygon_sizes"));
    CHECK_THAT(damaged("/surface/polygon_sizes", {6}, {4, 4, 4, 4, 4, 2}), Catch::Contains("/surface/polygon_sizes"));
    CHECK_THAT(damaged("/surface/source_vertices", {2}, {0, 12}), Catch::Contains("/surface/source_vertices"));
}
#endif

TEST_CASE("the training frames' noise level is stored in /noise_level, and a file without it loads unmeasured",
          "[result_file][noise]") {
    test::TempDir dir;
    const std::string path = dir.file("r.h5");
    Decomposition d = handBuilt(Method::DeformationGradient, false);
    REQUIRE_FALSE(d.noiseLevel.measured());
    saveDecomposition(path, d);
    CHECK_FALSE(loadDecomposition(path).noiseLevel.measured());
    for (bool noisy : {false, true}) {
        d.noiseLevel = NoiseLevel{1.0 / 3.0 * 1e-3, 0.07 + noisy, noisy ? 0.0625 : 1e-3 / 7, noisy};
        saveDecomposition(path, d);
        requireEqual(d, loadDecomposition(path));
    }
#ifdef SPARSEDG_TEST_HDF5
    replaceWithDoubles(path, "/noise_level/vertex", 1, 2);
    CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
               Catch::Contains(path) && Catch::Contains("/noise_level/vertex") && Catch::Contains("3 values"));
#endif
}

TEST_CASE("a lambda chosen by validation is stored in /lambda_choice with each candidate's dead components",
          "[result_file][lambda-choice]") {
    test::TempDir dir;
    const std::string path = dir.file("r.h5");
    Decomposition d = handBuilt(Method::DeformationGradient, false);
    d.lambdaChoice.candidates = {{1, value(1), 0.25, 0}, {2, value(2), 1.0 / 3.0, 2}, {4, value(3), 0.125, 3}};
    d.lambdaChoice.chosen = 1;
    d.lambdaChoice.trainingFrames = 9;
    d.lambdaChoice.validationFrames = 3;
    saveDecomposition(path, d);
    requireEqual(d, loadDecomposition(path));
#ifdef SPARSEDG_TEST_HDF5
    // A file from before the count (no /lambda_choice/dead_components) loads with none counted.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    REQUIRE(H5Ldelete(file, "/lambda_choice/dead_components", H5P_DEFAULT) >= 0);
    H5Fclose(file);
    const LambdaChoiceReport older = loadDecomposition(path).lambdaChoice;
    REQUIRE(older.candidates.size() == 3);
    for (const LambdaCandidate& c : older.candidates) CHECK(c.deadComponents == 0);
    CHECK(older.candidates[1].validationErms == d.lambdaChoice.candidates[1].validationErms);
    saveDecomposition(path, d);
    replaceWithInts(path, "/lambda_choice/dead_components", {2}, {1, 1});
    CHECK_THAT(inputErrorMessage([&] { loadDecomposition(path); }),
               Catch::Contains(path) && Catch::Contains("/lambda_choice/dead_components") &&
                   Catch::Contains("2 counts for 3 candidates"));
#endif
}

TEST_CASE("a result file's bytes load from memory as from the file (HDF5's core driver)", "[result_file]") {
    test::TempDir dir;
    Decomposition d = handBuilt(Method::DeformationGradient, true);
    d.surface = handBuiltSurface();
    const std::string path = dir.file("r.h5");
    saveDecomposition(path, d);
    const std::string bytes = test::readText(path);
    requireEqual(d, loadDecompositionFromMemory(bytes.data(), bytes.size(), "in memory"));
    // Damaged bytes are InputErrors naming the name given, as from a file.
    for (size_t length : {size_t(0), size_t(8), bytes.size() / 3, bytes.size() - 1}) {
        INFO("cut at " << length);
        CHECK_THAT(inputErrorMessage([&] { loadDecompositionFromMemory(bytes.data(), length, "in memory"); }), Catch::Contains("in memory"));
    }
    std::string flipped = bytes;
    for (size_t i = 0; i < flipped.size(); i += 97) flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    CHECK_THAT(inputErrorMessage([&] { loadDecompositionFromMemory(flipped.data(), flipped.size(), "in memory"); }), Catch::Contains("in memory"));
}
