// The asset's surface through SparseDG and back into Blender (issue 23): Blender's skinned,
// textured, two-material tube (make_animations.py, the fixture before this) is decomposed from
// its FBX and its .glb, exported as glTF (--components .glb, --animation .gltf), and imported into
// Blender again (tests/gltf/blender_import.py). Blender must find the source's UV map: every
// corner of our mesh, (rest position, uv), is one of the source's corners at the animation's
// first frame as Blender evaluated it (the result's reference), and every source corner is one
// of ours, to 1e-4 of the diagonal (positions) and 1e-4 (uv); the two materials come back by
// name. The Khronos validator reports no error and no warning on these files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../gltf/gltf_consumers.h"
#include "../support.h"
#include "sparsedg/io/result_file.h"

using namespace sdg;
using namespace sdg::test;

namespace {

const std::string kAnimations = SPARSEDG_BLENDER_ANIMATIONS;

struct Corner {
    Eigen::Vector3d position;
    Eigen::Vector2d uv;
};

std::vector<Corner> readCorners(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    std::vector<Corner> corners;
    Corner c;
    while (in >> c.position.x() >> c.position.y() >> c.position.z() >> c.uv.x() >> c.uv.y()) corners.push_back(c);
    return corners;
}

// The largest distance from a corner of `from` to its nearest corner of `to` with a uv within
// `uvTolerance` (infinite when some corner has none).
double worstNearest(const std::vector<Corner>& from, const std::vector<Corner>& to, double uvTolerance) {
    double worst = 0;
    for (const Corner& a : from) {
        double best = std::numeric_limits<double>::infinity();
        for (const Corner& b : to)
            if ((a.uv - b.uv).cwiseAbs().maxCoeff() <= uvTolerance) best = std::min(best, (a.position - b.position).norm());
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace

TEST_CASE("blender surface: our glTF of Blender's textured tube has the source's UV map and materials") {
    const std::vector<Corner> source = readCorners(kAnimations + "/skin_blender/corners.txt");
    REQUIRE(source.size() == 11 * 16 * 4 + 2 * 16 * 3);  // the quads' and the caps' corners
    Eigen::Vector3d low = source[0].position, high = low;
    for (const Corner& c : source) low = low.cwiseMin(c.position), high = high.cwiseMax(c.position);
    const double diagonal = (high - low).norm();

    TempDir dir;
    std::vector<std::string> exported;
    for (const std::string input : {"skin.fbx", "skin.glb"}) {
        const std::string result = dir.file(input + ".h5");
        std::string out;
        INFO(input);
        REQUIRE(runCli("decompose " + shellQuoted(kAnimations + "/" + input) + " -o " + shellQuoted(result) + " -K 3 --iterations 5 -q", &out) == 0);
        const Decomposition d = loadDecomposition(result);
        CHECK(d.surface.hasTexcoords());
        CHECK(d.surface.materials == std::vector<std::string>{"Lower", "Upper"});
        // The file's own vertices (Assimp's split pieces: README "Importing FBX, glTF and
        // Collada") each map to one of Blender's 194, which all have one.
        CHECK(d.surface.sourceVertices.size() == (input == std::string("skin.fbx") ? 800u : 606u));
        std::vector<int> used(194, 0);
        for (int v : d.surface.sourceVertices) {
            REQUIRE(v >= 0);
            REQUIRE(v < 194);
            used[static_cast<size_t>(v)] = 1;
        }
        CHECK(std::count(used.begin(), used.end(), 1) == 194);
        const std::string components = dir.file(input + "-components.glb"), animation = dir.file(input + "-animation.gltf");
        REQUIRE(runCli("export " + shellQuoted(result) + " -o " + shellQuoted(components) + " --components --fps 24", &out) == 0);
        REQUIRE(runCli("export " + shellQuoted(result) + " -o " + shellQuoted(animation) + " --animation --fps 24", &out) == 0);
        exported.push_back(components);
        exported.push_back(animation);
    }

    for (const std::string& file : exported) {
        std::string report;
        INFO(file);
        CHECK(runCommand("node " + shellQuoted(SPARSEDG_GLTF_TEST_DIR "/validator/validate.js") + " " + shellQuoted(file), &report) == 0);
        INFO(report);
        CHECK(report.find("errors 0, warnings 0") != std::string::npos);
    }

    std::string command = "blender -b --factory-startup --python " + shellQuoted(SPARSEDG_GLTF_TEST_DIR "/blender_import.py") +
                          " -- 24 " + shellQuoted(dir.file("scene"));
    for (const std::string& file : exported) command += " " + shellQuoted(file);
    std::string log;
    const int code = runCommand(command, &log);
    INFO(log);
    REQUIRE(code == 0);
    for (size_t i = 0; i < exported.size(); ++i) {
        INFO(exported[i]);
        const std::string json = readText(dir.file("scene" + std::to_string(i) + ".json"));
        CHECK(json.find("\"uv_layers\": 1") != std::string::npos);
        CHECK(json.find("\"materials\": [\"Lower\", \"Upper\"]") != std::string::npos);
        const std::vector<Corner> ours = readCorners(dir.file("scene" + std::to_string(i) + ".corners"));
        CHECK(ours.size() == 3 * (11 * 16 * 2 + 2 * 16));  // triangles
        const double oursToSource = worstNearest(ours, source, 1e-4), sourceToOurs = worstNearest(source, ours, 1e-4);
        INFO("worst corner distance to the source's, as a share of the diagonal: " << oursToSource / diagonal << " (ours to source), "
                                                                                  << sourceToOurs / diagonal << " (source to ours)");
        CHECK(oursToSource <= 1e-4 * diagonal);
        CHECK(sourceToOurs <= 1e-4 * diagonal);
        // And the UVs are not all equal (a constant UV map would match trivially only if the source's were).
        double spread = 0;
        for (const Corner& c : ours) spread = std::max(spread, (c.uv - ours[0].uv).norm());
        CHECK(spread > 0.5);
    }
}
