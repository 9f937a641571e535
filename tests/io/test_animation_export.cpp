// Writing a reconstructed animation as numbered OBJ files (io/animation_export.h): one file per
// frame, named in order, each the frame's positions bit for bit with the surface, progress per
// frame, and a folder that cannot be made is an Error naming it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/animation_export.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST_CASE("animation export: one OBJ per frame, numbered in order, positions bit for bit", "[animation_export]") {
    const TriangleMesh mesh = test::grid(1.0, 0.5, 3, 2);
    std::vector<Positions> frames;
    for (int f = 0; f < 3; ++f) {
        Positions p = mesh.vertices;
        p.col(2).setConstant(1.0 / (3.0 + f));  // not round in binary
        frames.push_back(p);
    }
    test::TempDir dir;
    const std::string folder = dir.file("new folder/anim");  // created, parents too
    std::vector<int> steps;
    exportAnimation(folder, mesh.faces, Surface(), frames, [&](const ProgressInfo& p) {
        CHECK(p.stage == "export");
        CHECK(p.total == 3);
        steps.push_back(p.step);
        return true;
    });
    CHECK(steps == std::vector<int>{1, 2, 3});
    CHECK(entries(folder) == std::vector<std::string>{"frame_0000.obj", "frame_0001.obj", "frame_0002.obj"});
    for (int f = 0; f < 3; ++f) {
        const std::string path = folder + "/" + numberedObjName("frame", f, 3);
        const PolygonMesh back = parseObj(test::readText(path), path);
        CHECK(back.vertices == frames[static_cast<size_t>(f)]);
        CHECK(triangulate(back.polygons) == mesh.faces);
        CHECK_THAT(test::readText(path), Catch::StartsWith("# SparseDG reconstruction of frame " + std::to_string(f) + " (input units)\n"));
    }
}

TEST_CASE("animation export: the surface goes with every frame, and a folder that cannot be made is an Error", "[animation_export]") {
    const TriangleMesh mesh = test::grid(1.0, 1.0, 1, 1);  // 4 vertices, 2 triangles
    Surface surface;
    surface.materials = {"skin"};
    surface.triangleMaterials = {0, 0};
    test::TempDir dir;
    exportAnimation(dir.file("out"), mesh.faces, surface, {mesh.vertices, mesh.vertices}, {});
    for (const char* name : {"frame_0000.obj", "frame_0001.obj"})
        CHECK(parseObjSurface(test::readText(dir.file("out/") + name), name) == surface);
    test::writeText(dir.file("file"), "not a folder");
    CHECK_THROWS_AS(exportAnimation(dir.file("file/out"), mesh.faces, Surface(), {mesh.vertices}, {}), Error);
}
