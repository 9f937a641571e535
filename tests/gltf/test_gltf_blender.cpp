// Blender (Debian's, in background mode) imports every glTF file `sparsedg export` writes as a
// user would (bpy.ops.import_scene.gltf, vertex merging off, the scene's frame rate set first):
// exactly V vertices and K shape keys plus the basis (--components: plus one for each component
// whose weights go below 0, its negative), and at every frame its evaluated mesh (world
// coordinates) equals what SparseDG says the file holds, to 1e-5 of the diagonal: the linearised
// blend (deformation gradients, --components) or the reconstruction itself (vertex --components,
// --animation); with signed weights too, which Blender 3.4.1's importer would clamp at 0. The
// deformation-gradient linearisation's E_rms is measured again on Blender's frames against the
// true reconstruction and compared with what the export printed.
#include <cmath>
#include <fstream>

#include "../support.h"
#include "gltf_consumers.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/blend_shape_animation.h"
#include "sparsedg/pose/frame_reproduction.h"

using namespace sdg;
using namespace sdg::test;

namespace {

struct BlenderScene {
    int objects = 0, vertices = 0, shapeKeys = 0, frames = 0;
    std::string names;           // the JSON array as written
    std::vector<Positions> meshes;  // evaluated, per frame, glTF axes
};

// The integer after "key": in the importer script's one-line JSON.
int jsonInt(const std::string& json, const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    REQUIRE(at != std::string::npos);
    return std::stoi(json.substr(at + key.size() + 4));
}

std::vector<BlenderScene> importInBlender(const std::vector<ExportedGltf>& files, const TempDir& dir) {
    std::string command = "blender -b --factory-startup --python " +
                          shellQuoted(SPARSEDG_GLTF_TEST_DIR "/blender_import.py") + " -- " +
                          std::to_string(kTestFramesPerSecond) + " " + shellQuoted(dir.file("scene"));
    for (const ExportedGltf& g : files) command += " " + shellQuoted(g.path);
    std::string log;
    const int code = runCommand(command, &log);
    INFO(log);
    REQUIRE(code == 0);
    std::vector<BlenderScene> scenes;
    for (size_t i = 0; i < files.size(); ++i) {
        const std::string json = readText(dir.file("scene" + std::to_string(i) + ".json"));
        BlenderScene s;
        s.objects = jsonInt(json, "objects");
        s.vertices = jsonInt(json, "vertices");
        s.shapeKeys = jsonInt(json, "shape_keys");
        s.frames = jsonInt(json, "frames");
        s.names = json.substr(json.find("\"names\""));
        std::ifstream in(dir.file("scene" + std::to_string(i) + ".f64"), std::ios::binary);
        for (int f = 0; f < s.frames; ++f) {
            Positions p(s.vertices, 3);
            in.read(reinterpret_cast<char*>(p.data()), static_cast<std::streamsize>(sizeof(double) * p.size()));
            REQUIRE(in.good());
            s.meshes.push_back(std::move(p));
        }
        scenes.push_back(std::move(s));
    }
    return scenes;
}

double diagonal(const Positions& p) { return (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm(); }

}  // namespace

TEST_CASE("Blender imports every exported glTF with SparseDG's vertices, shape keys and frames") {
    const std::vector<ExportedGltf>& files = exportedGltfFiles();
    TempDir dir;
    const std::vector<BlenderScene> scenes = importInBlender(files, dir);
    for (size_t i = 0; i < files.size(); ++i) {
        const ExportedGltf& g = files[i];
        const BlenderScene& s = scenes[i];
        INFO(g.label << ": " << g.path);
        const Decomposition d = loadDecomposition(g.result);
        const PoseModel model(d);
        const std::vector<Positions> reconstruction = reproduceFrames(model);
        const int V = static_cast<int>(d.reference.rows()), F = d.frameCount();
        // A component whose weights go below 0 is two targets, itself and its negative.
        int negatives = 0;
        for (int k = 0; k < d.componentCount(); ++k) negatives += d.solution.weights.col(k).minCoeff() < 0;
        if (g.label.find("signed") != std::string::npos) REQUIRE(negatives > 0);  // the split is exercised
        const int K = g.components ? d.componentCount() + negatives : F;
        CHECK(s.objects == 1);
        CHECK(s.vertices == V);
        CHECK(s.shapeKeys == K + 1);
        CHECK(s.names.find(g.components ? "\"component_00\"" : "\"frame_0000\"") != std::string::npos);
        CHECK((s.names.find(" (negative)\"") != std::string::npos) == (g.components && negatives > 0));
        REQUIRE(s.frames == F);

        // Every component export carries frame motions (global motion, --align): the node moves.
        if (g.components) CHECK(g.printed.find("node translation and rotation animated") != std::string::npos);
        const bool linearised = g.components && d.method() == Method::DeformationGradient;
        std::vector<Positions> expected = reconstruction;
        if (linearised) {
            const BlendShapeAnimation blend = componentBlendShapes(model, kTestFramesPerSecond);
            for (int f = 0; f < F; ++f) expected[static_cast<size_t>(f)] = blend.frame(f);
        }
        const double tolerance = 1e-5 * diagonal(d.normalization.toInput(d.reference));
        double worst = 0;
        for (int f = 0; f < F; ++f)
            worst = std::max(worst, (s.meshes[static_cast<size_t>(f)] - expected[static_cast<size_t>(f)]).rowwise().norm().maxCoeff());
        INFO("worst vertex distance " << worst << ", tolerance " << tolerance);
        CHECK(worst <= tolerance);

        if (linearised) {
            // The linearisation's cost, measured on what Blender shows, against the true frames.
            std::vector<Positions> blenderNormalised, truthNormalised;
            for (int f = 0; f < F; ++f) {
                blenderNormalised.push_back(s.meshes[static_cast<size_t>(f)] / d.normalization.scale);
                truthNormalised.push_back(reconstruction[static_cast<size_t>(f)] / d.normalization.scale);
            }
            const double measured = ermsError(truthNormalised, blenderNormalised);
            const double printed = printedLinearisationErms(g.printed);
            INFO(g.printed);
            REQUIRE(std::isfinite(printed));
            CHECK(printed > 0.01);  // the tube bends: a linearisation of it is not exact
            CHECK(measured == Approx(printed).epsilon(1e-3).margin(1e-5));
        }
    }
}

TEST_CASE("Blender renders an exported .glb with the Workbench engine (background mode, an X display)") {
    const ExportedGltf& g = exportedGltfFiles().front();
    TempDir dir;
    const std::string png = dir.file("render.png");
    std::string log;
    const int code = runCommand(shellQuoted(SPARSEDG_GUI_TEST_DIR "/run_with_display.sh") +
                                    " blender -b --factory-startup --python " + shellQuoted(SPARSEDG_GLTF_TEST_DIR "/blender_render.py") +
                                    " -- " + std::to_string(kTestFramesPerSecond) + " 5 " + shellQuoted(png) + " " +
                                    shellQuoted(g.path) + " 320 240",
                                &log);
    INFO(log);
    REQUIRE(code == 0);
    CHECK(readText(png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
    const size_t at = log.find("SPARSEDG_RENDER foreground ");
    REQUIRE(at != std::string::npos);
    const double share = std::stod(log.substr(at + 27));
    CHECK(share > 0.05);  // the mesh is in the picture
    CHECK(share < 0.95);  // and framed, not filling it
}
