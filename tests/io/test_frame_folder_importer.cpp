// Loading folders of frames: natural order, filtering, and the same-connectivity contract.
// (The checks of any sequence built in memory: tests/io/test_make_sequence.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/obj_file.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

// Writes `count` frames of a slightly moving icosphere as OBJ files frame<i>.obj.
TriangleMesh writeFrames(const test::TempDir& dir, int count, const std::string& prefix = "frame") {
    TriangleMesh mesh = test::icosphere(1);
    for (int f = 0; f < count; ++f) {
        Positions p = mesh.vertices;
        p.col(0) *= 1.0 + 0.1 * f;
        writeObj(dir.file(prefix + std::to_string(f) + ".obj"), p, mesh.faces);
    }
    return mesh;
}

std::vector<std::string> fileNames(const std::vector<std::string>& paths) {
    std::vector<std::string> names;
    for (const auto& p : paths) names.push_back(fs::path(p).filename().string());
    return names;
}

}  // namespace

TEST_CASE("naturalLess compares digit runs by value", "[frame_folder_importer]") {
    REQUIRE(naturalLess("frame2", "frame10"));
    REQUIRE_FALSE(naturalLess("frame10", "frame2"));
    REQUIRE(naturalLess("a1b2", "a1b10"));
    REQUIRE(naturalLess("frame_9.obj", "frame_10.obj"));
    REQUIRE(naturalLess("a", "a1"));
    REQUIRE(naturalLess("a1", "b0"));
    REQUIRE(naturalLess("x99999999999999999999999", "x100000000000000000000000"));  // longer than any integer
    // Distinct spellings of one number still have a strict order, and equality is irreflexive.
    REQUIRE(naturalLess("f01", "f1") != naturalLess("f1", "f01"));
    REQUIRE_FALSE(naturalLess("f1", "f1"));
    std::vector<std::string> names = {"f10", "f2", "f1", "f002", "g", "f", "f1a", "f1b2", "f1b10"};
    std::sort(names.begin(), names.end(), naturalLess);
    REQUIRE(names == std::vector<std::string>{"f", "f1", "f1a", "f1b2", "f1b10", "f002", "f2", "f10", "g"});
}

TEST_CASE("listFrameFiles keeps mesh files in natural order and ignores the rest", "[frame_folder_importer]") {
    test::TempDir dir;
    for (const char* name : {"frame10.obj", "frame2.OBJ", "frame1.off", "frame3.Ply"}) test::writeText(dir.file(name), "x");
    for (const char* name : {"notes.txt", "frame4.obj.bak", "LICENSE", ".hidden5.obj", "._frame6.obj"}) test::writeText(dir.file(name), "x");
    fs::create_directory(dir.file("frame7.obj"));  // a folder named like a frame
    REQUIRE(fileNames(listFrameFiles(dir.path())) == std::vector<std::string>{"frame1.off", "frame2.OBJ", "frame3.Ply", "frame10.obj"});
    REQUIRE(listFrameFiles(dir.path()).front() == (fs::path(dir.path()) / "frame1.off").string());
}

TEST_CASE("listFrameFiles: missing, not a folder, no mesh files", "[frame_folder_importer]") {
    test::TempDir dir;
    REQUIRE(test::inputErrorOf([&] { listFrameFiles(dir.path()); }).find("no mesh files") != std::string::npos);
    test::writeText(dir.file("readme.txt"), "x");
    REQUIRE(test::inputErrorOf([&] { listFrameFiles(dir.path()); }).find(dir.path() + ": no mesh files") == 0);
    REQUIRE(test::inputErrorOf([&] { listFrameFiles(dir.file("gone")); }).find("gone: folder does not exist") != std::string::npos);
    REQUIRE(test::inputErrorOf([&] { listFrameFiles(dir.file("readme.txt")); }).find("readme.txt: is not a folder") != std::string::npos);
    REQUIRE_THROWS_AS(loadSequenceFolder(dir.path()), InputError);
}

TEST_CASE("an articulated limb's frames load bit for bit, with one progress report per frame", "[frame_folder_importer]") {
    test::TempDir dir;
    const MeshSequence written = test::articulatedTube(19, 48, 60);
    test::writeObjFrames(written, dir.path());
    std::vector<ProgressInfo> reports;
    MeshSequence s = loadSequenceFolder(dir.path(), [&](const ProgressInfo& p) {
        reports.push_back(p);
        return true;
    });
    REQUIRE(s.frameCount() == 19);
    REQUIRE(s.vertexCount() == 48 * 60);
    REQUIRE(s.triangleCount() == 2 * 48 * 59);
    REQUIRE(s.faces == written.faces);
    for (int f = 0; f < 19; ++f) REQUIRE(s.frames[f] == written.frames[f]);  // 17 digits: exact round trip
    // The joints bend: the free end moves away from the straight pose.
    REQUIRE((s.frames[9].row(s.vertexCount() - 1) - s.frames[0].row(s.vertexCount() - 1)).norm() > 0.2);
    REQUIRE(s.frameNames.size() == 19);
    REQUIRE(fs::path(s.frameNames[0]).filename() == "frame_000.obj");
    REQUIRE(fs::path(s.frameNames[18]).filename() == "frame_018.obj");
    REQUIRE(reports.size() == 19);
    for (int i = 0; i < 19; ++i) {
        REQUIRE(reports[i].stage == "loading");
        REQUIRE(reports[i].step == i + 1);
        REQUIRE(reports[i].total == 19);
    }
}

TEST_CASE("loading can be cancelled from the progress callback", "[frame_folder_importer]") {
    test::TempDir dir;
    writeFrames(dir, 3);
    int calls = 0;
    REQUIRE_THROWS_AS(loadSequenceFolder(dir.path(), [&](const ProgressInfo&) { return ++calls < 2; }), Cancelled);
    REQUIRE(calls == 2);
}

TEST_CASE("frames come in natural order, a non-mesh file is ignored", "[frame_folder_importer]") {
    test::TempDir dir;
    writeFrames(dir, 12);
    test::writeText(dir.file("info.json"), "{}");
    MeshSequence s = loadSequenceFolder(dir.path());
    REQUIRE(s.frameCount() == 12);
    for (int f = 0; f < 12; ++f) {
        REQUIRE(fs::path(s.frameNames[f]).filename() == "frame" + std::to_string(f) + ".obj");
        REQUIRE(s.frames[f](0, 0) == s.frames[0](0, 0) * (1.0 + 0.1 * f) / 1.0);
    }
}

TEST_CASE("a folder with one frame is valid for loading", "[frame_folder_importer]") {
    test::TempDir dir;
    writeFrames(dir, 1);
    REQUIRE(loadSequenceFolder(dir.path()).frameCount() == 1);
}

TEST_CASE("paths with spaces and unicode", "[frame_folder_importer]") {
    test::TempDir root;
    const fs::path folder = fs::path(root.path()) / "my frames – ünïcode 形状";
    fs::create_directory(folder);
    TriangleMesh mesh = test::icosphere(0);
    writeObj((folder / "pose 1.obj").string(), mesh.vertices, mesh.faces);
    writeObj((folder / "pose 2 é.obj").string(), mesh.vertices * 2.0, mesh.faces);
    MeshSequence s = loadSequenceFolder(folder.string());
    REQUIRE(s.frameCount() == 2);
    REQUIRE(s.frames[1] == mesh.vertices * 2.0);
}

TEST_CASE("mixed vertex counts name the second file", "[frame_folder_importer]") {
    test::TempDir dir;
    TriangleMesh mesh = writeFrames(dir, 3);
    Positions more(mesh.vertices.rows() + 1, 3);
    more << mesh.vertices, Eigen::RowVector3d(9, 9, 9);
    writeObj(dir.file("frame1.obj"), more, mesh.faces);
    const std::string msg = test::inputErrorOf([&] { loadSequenceFolder(dir.path()); });
    INFO(msg);
    REQUIRE(msg.find(dir.file("frame1.obj") + ": has 43 vertices but frame0.obj has 42") == 0);
}

TEST_CASE("a changed face list names the file and the face", "[frame_folder_importer]") {
    test::TempDir dir;
    TriangleMesh mesh = writeFrames(dir, 3);
    Triangles changed = mesh.faces;
    std::swap(changed(7, 1), changed(7, 2));
    writeObj(dir.file("frame2.obj"), mesh.vertices, changed);
    std::string msg = test::inputErrorOf([&] { loadSequenceFolder(dir.path()); });
    INFO(msg);
    REQUIRE(msg.find(dir.file("frame2.obj") + ": face 7 is (") == 0);
    REQUIRE(msg.find("in frame0.obj it is") != std::string::npos);

    // Fewer faces: the first missing face is named.
    writeObj(dir.file("frame2.obj"), mesh.vertices, mesh.faces.topRows(70));
    msg = test::inputErrorOf([&] { loadSequenceFolder(dir.path()); });
    INFO(msg);
    REQUIRE(msg.find(dir.file("frame2.obj") + ": has 70 faces but frame0.obj has 80 (first extra or missing face: 70)") == 0);
}

TEST_CASE("NaN and truncated frames name file and line", "[frame_folder_importer]") {
    test::TempDir dir;
    writeFrames(dir, 3);
    std::string text = test::readText(dir.file("frame1.obj"));
    const size_t line5 = [&] {
        size_t pos = 0;
        for (int i = 0; i < 4; ++i) pos = text.find('\n', pos) + 1;
        return pos;
    }();
    text.replace(line5, text.find(' ', line5 + 2) - line5, "v nan");
    test::writeText(dir.file("frame1.obj"), text);
    REQUIRE(test::inputErrorOf([&] { loadSequenceFolder(dir.path()); }).find(dir.file("frame1.obj") + ":5: ") == 0);

    writeFrames(dir, 3);
    std::string off = "OFF\n42 80 0\n";
    for (int i = 0; i < 10; ++i) off += "0 0 0\n";
    test::writeText(dir.file("frame3.off"), off);
    REQUIRE(test::inputErrorOf([&] { loadSequenceFolder(dir.path()); }).find(dir.file("frame3.off") + ":12: truncated: found 10 of 42") == 0);
}

TEST_CASE("the reference mesh is validated", "[frame_folder_importer]") {
    test::TempDir dir;
    TriangleMesh mesh = writeFrames(dir, 2);
    Positions bad = mesh.vertices;
    bad.row(mesh.faces(0, 2)) = 0.5 * (bad.row(mesh.faces(0, 0)) + bad.row(mesh.faces(0, 1)));
    writeObj(dir.file("frame0.obj"), bad, mesh.faces);
    REQUIRE(test::inputErrorOf([&] { loadSequenceFolder(dir.path()); }).find(dir.file("frame0.obj") + ": face 0 ") == 0);
}

TEST_CASE("readMeshFile: extensions, unreadable, empty and binary files", "[frame_folder_importer]") {
    test::TempDir dir;
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    test::writeText(dir.file("UPPER.OBJ"), tri);
    REQUIRE(readMeshFile(dir.file("UPPER.OBJ")).polygons.size() == 1);
    test::writeText(dir.file("mixed.Off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    REQUIRE(readMeshFile(dir.file("mixed.Off")).vertices.rows() == 3);

    auto msg = test::inputErrorOf([&] { readMeshFile(dir.file("missing.obj")); });
    REQUIRE(msg.find("missing.obj") != std::string::npos);
    REQUIRE(msg.find("cannot open") != std::string::npos);

    test::writeText(dir.file("empty.obj"), "");
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("empty.obj")); }).find("empty.obj: empty file") != std::string::npos);

    std::string junk = "v 0 0 0\nv 1 0 0\n";
    for (int i = 0; i < 256; ++i) junk += static_cast<char>((i * 37) & 0xff);
    test::writeText(dir.file("junk.obj"), junk);
    msg = test::inputErrorOf([&] { readMeshFile(dir.file("junk.obj")); });
    REQUIRE(msg.find("junk.obj:3: binary data") != std::string::npos);
    test::writeText(dir.file("junk.ply"), junk);
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("junk.ply")); }).find("junk.ply:1: not a PLY") != std::string::npos);

    test::writeText(dir.file("mesh.stl"), tri);
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("mesh.stl")); }).find("unsupported file type '.stl'") != std::string::npos);

    fs::create_directory(dir.file("folder.obj"));
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("folder.obj")); }).find("folder") != std::string::npos);
}
