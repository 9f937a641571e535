// The producer test: files Blender exported (make_animations.py, run by the CTest fixture before
// this) read with SparseDG match Blender's own evaluated frames to 1e-5 of the bounding-box
// diagonal. Vertices are matched by their position in the first frame (exporters reorder and
// split them; after the weld there must be exactly Blender's vertices, one to one). The only
// transform between the two is the fixed one io/assimp_importer.h documents: Blender's Z-up
// (x, y, z) is SparseDG's Y-up (x, z, -y), both in metres. Frames are sampled at 24 fps and end
// at Blender's last frame (20); glTF's skinned export starts at frame 0, the others at frame 1.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sparsedg/io/importer.h"
#include "sparsedg/io/polygon_mesh.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

const std::string kAnimations = SPARSEDG_BLENDER_ANIMATIONS;
constexpr int kLastFrame = 20;

std::string animation(const std::string& name) { return kAnimations + "/" + name; }

// Blender's frame `frame` of `object` ("skin" or "morph") in SparseDG's axes.
Positions blenderFrame(const std::string& object, int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%02d.obj", frame);
    std::ifstream in(animation(object + "_blender/" + name));
    REQUIRE(in);
    std::vector<Eigen::RowVector3d> points;
    std::string tag;
    double x, y, z;
    while (in >> tag >> x >> y >> z) points.emplace_back(x, z, -y);
    Positions p(static_cast<Eigen::Index>(points.size()), 3);
    for (size_t i = 0; i < points.size(); ++i) p.row(static_cast<Eigen::Index>(i)) = points[i];
    return p;
}

double diagonal(const Positions& p) { return (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm(); }

// Per vertex of `ours`, its vertex in `theirs`: the nearest, which must be within `tolerance`
// and taken by no other vertex.
std::vector<Eigen::Index> matchVertices(const Positions& ours, const Positions& theirs, double tolerance) {
    REQUIRE(ours.rows() == theirs.rows());
    std::vector<Eigen::Index> match(static_cast<size_t>(ours.rows()));
    std::vector<bool> taken(static_cast<size_t>(theirs.rows()), false);
    for (Eigen::Index v = 0; v < ours.rows(); ++v) {
        Eigen::Index nearest = 0;
        const double distance = std::sqrt((theirs.rowwise() - ours.row(v)).rowwise().squaredNorm().minCoeff(&nearest));
        INFO("vertex " << v << " at " << ours.row(v) << ": nearest Blender vertex " << nearest << " at " << distance);
        REQUIRE(distance <= tolerance);
        REQUIRE_FALSE(taken[static_cast<size_t>(nearest)]);
        taken[static_cast<size_t>(nearest)] = true;
        match[static_cast<size_t>(v)] = nearest;
    }
    return match;
}

// Imports `file` and compares every frame with Blender's; returns the largest error / diagonal.
double compareWithBlender(const std::string& file, const std::string& object, int vertices, int triangles) {
    const MeshSequence s = loadSequence(animation(file));
    REQUIRE(s.vertexCount() == vertices);
    REQUIRE(s.triangleCount() == triangles);
    CHECK(s.framesPerSecond == 24);
    const int firstFrame = kLastFrame - (s.frameCount() - 1);
    REQUIRE((firstFrame == 0 || firstFrame == 1));
    const Positions first = blenderFrame(object, firstFrame);
    const double diag = diagonal(first), tolerance = 1e-5 * diag;
    const std::vector<Eigen::Index> match = matchVertices(s.frames[0], first, tolerance);
    double worst = 0;
    for (int f = 0; f < s.frameCount(); ++f) {
        const Positions theirs = blenderFrame(object, firstFrame + f);
        for (Eigen::Index v = 0; v < s.vertexCount(); ++v)
            worst = std::max(worst, (s.frames[static_cast<size_t>(f)].row(v) - theirs.row(match[static_cast<size_t>(v)])).norm());
    }
    INFO(file << ": largest difference " << worst / diag << " of the diagonal over " << s.frameCount() << " frames");
    CHECK(worst <= tolerance);
    std::printf("%s: %d frames, largest difference %.2g of the bounding-box diagonal\n", file.c_str(), s.frameCount(), worst / diag);
    return worst / diag;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

// The cylinder: 12 rings of 16 and two cap centres; 11 x 16 quads and 2 x 16 cap triangles.
TEST_CASE("blender: the skinned cylinder from FBX, glTF and Collada matches Blender's frames", "[blender][assimp]") {
    for (const char* file : {"skin.fbx", "skin.gltf", "skin.glb", "skin.dae"}) {
        INFO(file);
        compareWithBlender(file, "skin", 12 * 16 + 2, 11 * 16 * 2 + 2 * 16);
    }
}

TEST_CASE("blender: the shape-key animation from FBX and glTF matches Blender's frames", "[blender][assimp]") {
    for (const char* file : {"morph.fbx", "morph.gltf", "morph.glb"}) {
        INFO(file);
        compareWithBlender(file, "morph", 81, 128);
    }
}

TEST_CASE("blender: bad input is a clear error (truncated .glb, FBX without animation)", "[blender][assimp]") {
    test::TempDir dir;
    std::ifstream in(animation("skin.glb"), std::ios::binary);
    const std::string glb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(glb.size() > 1000);
    test::writeText(dir.file("cut.glb"), glb.substr(0, glb.size() * 2 / 3));
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.file("cut.glb")); }), Catch::StartsWith(dir.file("cut.glb") + ": the glb header declares"));
    CHECK(test::inputErrorOf([&] { loadSequence(animation("still.fbx")); }) ==
          animation("still.fbx") + ": no animation (meshes 'Still' do not move)");
}

TEST_CASE("blender: the CLI decomposes, describes and converts a Blender FBX", "[blender][cli]") {
    test::TempDir dir;
    std::string out;
    REQUIRE(test::runCli("info " + quoted(animation("skin.fbx")), &out) == 0);
    CHECK_THAT(out, Catch::Contains("frames        20 at 24 fps"));
    CHECK_THAT(out, Catch::Contains("194 vertices, 384 triangles"));
    REQUIRE(test::runCli("decompose " + quoted(animation("skin.fbx")) + " -o " + quoted(dir.file("r.h5")) + " -K 3 --iterations 5 -q", &out) == 0);
    REQUIRE(test::runCli("info " + quoted(dir.file("r.h5")), &out) == 0);
    CHECK_THAT(out, Catch::Contains("194 vertices, 384 triangles; 20 frames"));
    // A folder of OBJ frames that reads back as the same sequence.
    REQUIRE(test::runCli("convert " + quoted(animation("skin.glb")) + " -o " + quoted(dir.file("frames")), &out) == 0);
    CHECK_THAT(out, Catch::Contains("21 frames, 194 vertices, 384 triangles at 24 fps"));
    const MeshSequence imported = loadSequence(animation("skin.glb")), converted = loadSequence(dir.file("frames"));
    REQUIRE(converted.frameCount() == 21);
    CHECK(converted.faces == imported.faces);
    CHECK(converted.frames[20] == imported.frames[20]);
    // Never into a folder that holds files.
    CHECK(test::runCli("convert " + quoted(animation("skin.glb")) + " -o " + quoted(dir.file("frames")), &out) != 0);
    CHECK_THAT(out, Catch::Contains("the folder is not empty"));
    // --fps resamples.
    REQUIRE(test::runCli("info " + quoted(animation("skin.glb")) + " --fps 48", &out) == 0);
    CHECK_THAT(out, Catch::Contains("frames        41 at 48 fps"));
}
