// An OBJ's surface attributes (io/obj_surface.h): vt, vn slots, usemtl groups, mtllib and
// polygons read from the text, written back with the input's indices, and the plain writer's
// bytes when there is nothing to keep.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/material_textures.h"
#include "sparsedg/io/obj_surface.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

// A quad and a triangle in two materials, vt with a seam (the quad's last corner has its own),
// smooth vn on the quad, a flat one on the triangle, relative indices on the triangle.
const char* kTwoGroups =
    "# two groups\n"
    "mtllib two.mtl\n"
    "o thing\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0.5 0.25\n"
    "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 0.75 0.25 0.5\nvt 1 0.125\n"
    "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
    "usemtl Skin tone\n"
    "s 1\n"
    "f 1/1/1 2/2/2 3/3/3 4/6/4\n"
    "usemtl Cloth\n"
    "g other\n"
    "f -4/-2/-1 5/5/5 3/3/5\n";

std::vector<std::string> linesStartingWith(const std::string& text, const std::vector<std::string>& keys) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        for (const std::string& key : keys)
            if (line.rfind(key + " ", 0) == 0) out.push_back(line);
    return out;
}

}  // namespace

TEST_CASE("OBJ surface: vt, vn slots, materials and polygons per triangle corner", "[io][obj_surface]") {
    const PolygonMesh mesh = parseObj(kTwoGroups, "two.obj");
    const Triangles faces = triangulate(mesh.polygons);
    const Surface s = parseObjSurface(kTwoGroups, "two.obj");
    REQUIRE(faces.rows() == 3);
    REQUIRE(s.texcoords.rows() == 6);
    CHECK(s.texcoords.row(4) == Eigen::RowVector2d(0.75, 0.25));  // w dropped
    REQUIRE(s.cornerTexcoords.rows() == 3);
    // The quad (0 1 2 3) is triangles (0 1 2), (0 2 3); the triangle's -4/-2/-1 is vertex 2, vt 5, vn 5.
    CHECK(s.cornerTexcoords.row(0) == Eigen::RowVector3i(0, 1, 2));
    CHECK(s.cornerTexcoords.row(1) == Eigen::RowVector3i(0, 2, 5));
    CHECK(s.cornerTexcoords.row(2) == Eigen::RowVector3i(4, 4, 2));
    CHECK(s.normalCount == 5);
    CHECK(s.cornerNormals.row(2) == Eigen::RowVector3i(4, 4, 4));
    CHECK(s.materials == std::vector<std::string>{"Skin tone", "Cloth"});
    CHECK(s.triangleMaterials == std::vector<int>{0, 0, 1});
    REQUIRE(s.materialLibraries.size() == 1);
    CHECK(s.materialLibraries[0].name == "two.mtl");
    CHECK(s.polygonSizes == std::vector<int>{4, 3});
    CHECK(surfaceInconsistency(s, mesh.vertices.rows(), faces).empty());
}

TEST_CASE("OBJ surface: a file without vt, vn, usemtl, mtllib, o, g or s has an empty surface, quads or not", "[io][obj_surface]") {
    const char* plain = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    CHECK(parseObjSurface(plain, "plain.obj").empty());
    // vt lines that no face uses are not kept either.
    CHECK(parseObjSurface(std::string(plain) + "vt 0 0\nvn 0 0 1\n", "unused.obj").empty());
    // o, g and s lines are kept where they stand, and with them the quad.
    const Surface grouped = parseObjSurface("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng  quad  # the only one\ns off\nf 1 2 3 4\ng\n", "g.obj");
    CHECK(grouped.groupLines == std::vector<GroupLine>{{0, "g  quad"}, {0, "s off"}, {1, "g"}});
    CHECK(grouped.polygonSizes == std::vector<int>{4});
}

TEST_CASE("OBJ surface: an o or g line split by a carriage return, form feed or vertical tab is kept on one line", "[io][obj_surface]") {
    // Fuzzing: "o\r..." was kept as written, a line that an export would split in two, and the
    // surface's own consistency check refused it. The tokens' whitespace is kept as spaces.
    const std::string text = "v 0 0 0\nv 1 0 0\nv 1 1 0\no\rname\fwith\vspaces\ng\tkept\nf 1 2 3\n";
    Surface surface;
    const PolygonMesh mesh = parseObjWithSurface(text, "cr.obj", &surface);
    CHECK(surface.groupLines == std::vector<GroupLine>{{0, "o name with spaces"}, {0, "g\tkept"}});
    CHECK(surfaceInconsistency(surface, mesh.vertices.rows(), triangulate(mesh.polygons)).empty());
}

TEST_CASE("OBJ surface: bad indices and values name the file and line", "[io][obj_surface]") {
    const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
    const auto error = [&](const std::string& tail) { return test::inputErrorOf([&] { parseObjSurface(head + tail, "bad.obj"); }); };
    CHECK_THAT(error("f 1/2 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("texture coordinate index 2 out of range"));
    CHECK_THAT(error("f 1//3 2//1 3//1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("normal index 3 out of range"));
    CHECK_THAT(error("f 1/0 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("invalid face corner"));
    CHECK_THAT(error("f 1/-2 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("refers before the first"));
    CHECK_THAT(error("vt nan 0\nf 1/1 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("non-finite texture coordinate"));
    CHECK_THAT(error("vn 0 1\nf 1/1 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("normal line"));
    CHECK_THAT(error("usemtl   \nf 1/1 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("usemtl without"));
    // A name another reader would split in two (a carriage return kept inside it) is refused;
    // one at the end of the line is the line's own (CRLF) and read as usual.
    CHECK_THAT(error("usemtl skin\rtone\nf 1/1 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("carriage return"));
    CHECK_THAT(error("mtllib a\vb.mtl\nf 1/1 2/1 3/1\n"), Catch::Contains("bad.obj:6") && Catch::Contains("mtllib: the file name"));
    CHECK(parseObjSurface(head + "usemtl skin tone\r\nf 1/1 2/1 3/1\n", "crlf.obj").materials.at(0) == "skin tone");
    // A vt defined after the face that uses it is fine, as for v (indices are checked at the end).
    CHECK_NOTHROW(parseObjSurface(head + "f 1/2 2/1 3/1\nvt 1 1\n", "later.obj"));
}

TEST_CASE("OBJ surface: written back with the input's vt lines, corners, materials, with vn recomputed from the pose", "[io][obj_surface]") {
    test::TempDir dir;
    test::writeText(dir.file("two.mtl"), "newmtl Skin tone\nKd 1 0.5 0.25\nnewmtl Cloth\nKd 0 0 1\n");
    test::writeText(dir.file("two.obj"), kTwoGroups);
    Surface surface;
    const PolygonMesh mesh = readMeshFile(dir.file("two.obj"), &surface);
    const Triangles faces = triangulate(mesh.polygons);
    REQUIRE(surface.materialLibraries.at(0).text == test::readText(dir.file("two.mtl")));

    // A pose: vertex 4 lifted, so the triangle's flat normal is not the rest's.
    Positions pose = mesh.vertices;
    pose(4, 2) = 1.0;
    fs::create_directories(dir.file("out"));
    writeObj(dir.file("out/pose.obj"), pose, faces, surface, "a pose");
    const std::string written = test::readText(dir.file("out/pose.obj"));
    const std::vector<std::string> keys = {"mtllib", "vt", "usemtl", "f"};
    CHECK(linesStartingWith(written, keys) ==
          std::vector<std::string>{"mtllib two.mtl", "vt 0 0", "vt 0.5 0", "vt 0.5 1", "vt 0 1", "vt 0.75 0.25", "vt 1 0.125",
                                   "usemtl Skin tone", "f 1/1/1 2/2/2 3/3/3 4/6/4", "usemtl Cloth", "f 2/5/5 5/5/5 3/3/5"});
    // The .mtl beside the input is copied beside the output.
    CHECK(test::readText(dir.file("out/two.mtl")) == test::readText(dir.file("two.mtl")));

    // vn: 5 lines (the input's count), slot 4 is the triangle's normal in the pose.
    const std::vector<std::string> vn = linesStartingWith(written, {"vn"});
    REQUIRE(vn.size() == 5);
    const PolygonMesh back = parseObj(written, "pose.obj");
    CHECK(back.vertices == pose);
    const Eigen::Vector3d a = pose.row(1), b = pose.row(4), c = pose.row(2);
    const Eigen::Vector3d expected = (b - a).cross(c - a).normalized();
    std::istringstream slot4(vn[4].substr(3));
    Eigen::Vector3d n;
    slot4 >> n.x() >> n.y() >> n.z();
    CHECK((n - expected).norm() < 1e-12);
    CHECK(expected.z() < 0.99);  // the pose's normal, not the input's (0 0 1)
    // Read back, the written file has the same surface (the texts aside, which stay with the input).
    Surface again = parseObjSurface(written, "pose.obj");
    CHECK(again.texcoords == surface.texcoords);
    CHECK(again.cornerTexcoords == surface.cornerTexcoords);
    CHECK(again.cornerNormals == surface.cornerNormals);
    CHECK(again.normalCount == surface.normalCount);
    CHECK(again.materials == surface.materials);
    CHECK(again.triangleMaterials == surface.triangleMaterials);
    CHECK(again.polygonSizes == surface.polygonSizes);

    // An .mtl already next to the output is never overwritten: the copy takes a free name, which
    // the OBJ names; written again, the same copy serves.
    test::writeText(dir.file("out/two.mtl"), "newmtl Mine\n");
    writeObj(dir.file("out/pose2.obj"), pose, faces, surface);
    CHECK(test::readText(dir.file("out/two.mtl")) == "newmtl Mine\n");
    CHECK(linesStartingWith(test::readText(dir.file("out/pose2.obj")), {"mtllib"}) == std::vector<std::string>{"mtllib two-2.mtl"});
    CHECK(test::readText(dir.file("out/two-2.mtl")) == test::readText(dir.file("two.mtl")));
    writeObj(dir.file("out/pose3.obj"), pose, faces, surface);
    CHECK(linesStartingWith(test::readText(dir.file("out/pose3.obj")), {"mtllib"}) == std::vector<std::string>{"mtllib two-2.mtl"});
    CHECK_FALSE(fs::exists(dir.file("out/two-3.mtl")));
}

TEST_CASE("OBJ surface: read, write, read keeps objects, groups, materials and textures that resolve", "[io][obj_surface]") {
    test::TempDir dir;
    // A texture in a subfolder, one beside the input, bytes that are not text.
    const std::string checker("\x89PNG\r\n\x1a\n\0checker", 16), wood("\x89PNG\r\n\x1a\n\0wood", 13);
    fs::create_directories(dir.file("in/textures"));
    test::writeText(dir.file("in/textures/checker.png"), checker);
    test::writeText(dir.file("in/wood.png"), wood);
    const std::string mtl = "newmtl Skin tone\nKd 1 0.5 0.25\nmap_Kd -s 2 2 1 textures/checker.png\n"
                            "newmtl Cloth\nmap_Kd wood.png\nmap_Bump missing.png\n";
    test::writeText(dir.file("in/two.mtl"), mtl);
    test::writeText(dir.file("in/two.obj"), kTwoGroups);
    Surface surface;
    const PolygonMesh mesh = readMeshFile(dir.file("in/two.obj"), &surface);
    const Triangles faces = triangulate(mesh.polygons);
    CHECK(surface.groupLines == std::vector<GroupLine>{{0, "o thing"}, {0, "s 1"}, {1, "g other"}});
    CHECK(fs::equivalent(surface.materialLibraries.at(0).folder, dir.file("in")));

    // Into another folder, which already holds a different wood.png: kept, the copy is wood-2.png.
    fs::create_directories(dir.file("out"));
    test::writeText(dir.file("out/wood.png"), "not the input's wood");
    writeObj(dir.file("out/pose.obj"), mesh.vertices, faces, surface);
    const std::string written = test::readText(dir.file("out/pose.obj"));
    // The input's lines in the input's order (usemtl named again after g).
    CHECK(linesStartingWith(written, {"mtllib", "o", "g", "s", "usemtl", "f"}) ==
          std::vector<std::string>{"mtllib two.mtl", "o thing", "s 1", "usemtl Skin tone", "f 1/1/1 2/2/2 3/3/3 4/6/4", "g other",
                                   "usemtl Cloth", "f 2/5/5 5/5/5 3/3/5"});
    CHECK(test::readText(dir.file("out/wood.png")) == "not the input's wood");
    CHECK(test::readText(dir.file("out/textures/checker.png")) == checker);
    CHECK(test::readText(dir.file("out/wood-2.png")) == wood);
    // The written .mtl is the input's but for the name that changed; the missing bump map stays as written.
    std::string expectedMtl = mtl;
    expectedMtl.replace(expectedMtl.find("wood.png"), 8, "wood-2.png");
    CHECK(test::readText(dir.file("out/two.mtl")) == expectedMtl);

    // Read back: the same groups and materials, and every map_Kd resolves to the input's bytes.
    Surface again;
    const PolygonMesh back = readMeshFile(dir.file("out/pose.obj"), &again);
    CHECK(back.polygons == mesh.polygons);
    CHECK(again.groupLines == surface.groupLines);
    CHECK(again.materials == surface.materials);
    CHECK(again.triangleMaterials == surface.triangleMaterials);
    CHECK(again.polygonSizes == surface.polygonSizes);
    CHECK(test::readText(diffuseTexturePath(again, "Skin tone")) == checker);
    CHECK(test::readText(diffuseTexturePath(again, "Cloth")) == wood);

    // Written again: the same files serve, nothing new appears.
    const auto entries = [&] {
        std::vector<std::string> names;
        for (const auto& e : fs::recursive_directory_iterator(dir.file("out"))) names.push_back(e.path().string());
        std::sort(names.begin(), names.end());
        return names;
    };
    const std::vector<std::string> before = entries();
    writeObj(dir.file("out/pose.obj"), mesh.vertices, faces, surface);
    CHECK(entries() == before);
    CHECK(test::readText(dir.file("out/pose.obj")) == written);

    // Into the input's own folder: its .mtl and textures are the input's, left as they are.
    test::writeText(dir.file("in/two.mtl"), mtl + "# edited since\n");
    writeObj(dir.file("in/posed.obj"), mesh.vertices, faces, surface);
    CHECK(linesStartingWith(test::readText(dir.file("in/posed.obj")), {"mtllib"}) == std::vector<std::string>{"mtllib two.mtl"});
    CHECK(test::readText(dir.file("in/two.mtl")) == mtl + "# edited since\n");
    CHECK_FALSE(fs::exists(dir.file("in/wood-2.png")));
    CHECK_FALSE(fs::exists(dir.file("in/two-2.mtl")));
}

TEST_CASE("OBJ surface: an empty surface writes exactly the plain writer's bytes", "[io][obj_surface]") {
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(1);
    writeObj(dir.file("plain.obj"), m.vertices, m.faces, "comment");
    writeObj(dir.file("surface.obj"), m.vertices, m.faces, Surface(), "comment");
    CHECK(test::readText(dir.file("surface.obj")) == test::readText(dir.file("plain.obj")));
    // A surface that does not fit the mesh is an Error, not a wrong file.
    Surface bad;
    bad.triangleMaterials.assign(3, 0);
    bad.materials = {"x"};
    CHECK_THROWS_AS(writeObj(dir.file("bad.obj"), m.vertices, m.faces, bad), Error);
    CHECK_FALSE(fs::exists(dir.file("bad.obj")));
}
