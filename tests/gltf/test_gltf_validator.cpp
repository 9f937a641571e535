// Every glTF file `sparsedg export` writes passes the Khronos glTF validator with no error (and
// no warning). The validator is the npm package pinned in tests/gltf/validator, installed there by
// ./setup.sh (npm ci); nothing is downloaded at test time.
#include <filesystem>
#include <fstream>

#include "../support.h"
#include "gltf_consumers.h"

using namespace sdg;
using namespace sdg::test;

namespace {

const std::string kValidatorDir = SPARSEDG_GLTF_TEST_DIR "/validator";

int validate(const std::string& file, std::string* output) {
    INFO("the validator is installed by ./setup.sh (npm ci in " << kValidatorDir << ")");
    REQUIRE(std::filesystem::exists(kValidatorDir + "/node_modules/gltf-validator/package.json"));
    return runCommand("node " + shellQuoted(kValidatorDir + "/validate.js") + " " + shellQuoted(file), output);
}

}  // namespace

TEST_CASE("every exported glTF passes the Khronos validator with no error or warning") {
    for (const ExportedGltf& g : exportedGltfFiles()) {
        std::string report;
        INFO(g.label << ": " << g.path);
        const int code = validate(g.path, &report);
        INFO(report);
        CHECK(code == 0);
        CHECK(report.find("errors 0, warnings 0") != std::string::npos);
    }
}

TEST_CASE("a glTF of a textured OBJ (UVs with a seam, flat and smooth normals, two materials, quads) passes the validator") {
    // A 6 x 4 grid folded along x = 0.5: vt per corner with a seam at the fold, the left half
    // smooth (vn per vertex) in material "Left", the right half flat (one vn) in "Right".
    TempDir dir;
    const std::string frames = dir.file("grid");
    std::filesystem::create_directories(frames);
    const int nx = 6, ny = 4;
    for (int f = 0; f < 3; ++f) {
        std::string obj = "mtllib grid.mtl\n";
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const double x = 0.2 * i, z = i > 2 ? 0.15 * f * (i - 2) : 0.0;
                obj += "v " + std::to_string(x) + " " + std::to_string(0.25 * j) + " " + std::to_string(z) + "\n";
            }
        for (int side = 0; side < 2; ++side)
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i) obj += "vt " + std::to_string(0.5 * side + 0.08 * i) + " " + std::to_string(0.3 * j) + "\n";
        for (int v = 0; v < nx * ny; ++v) obj += "vn 0 0 1\n";
        obj += "vn 0 0 1\n";
        for (int side = 0; side < 2; ++side) {
            obj += side == 0 ? "usemtl Left\n" : "usemtl Right\n";
            for (int j = 0; j + 1 < ny; ++j)
                for (int i = 0; i + 1 < nx; ++i) {
                    if ((i < 2) != (side == 0)) continue;
                    const int a = j * nx + i + 1, corners[4] = {a, a + 1, a + nx + 1, a + nx};
                    obj += "f";
                    for (int c : corners) {
                        const int vt = c + side * nx * ny, vn = side == 0 ? c : nx * ny + 1;
                        obj += " " + std::to_string(c) + "/" + std::to_string(vt) + "/" + std::to_string(vn);
                    }
                    obj += "\n";
                }
        }
        writeText(frames + "/frame_" + std::to_string(f) + ".obj", obj);
    }
    writeText(frames + "/grid.mtl", "newmtl Left\nKd 0.9 0.1 0.1\nnewmtl Right\nKd 0.1 0.1 0.9\n");
    std::string out;
    REQUIRE(runCli("decompose " + shellQuoted(frames) + " -o " + shellQuoted(dir.file("r.h5")) + " -K 2 --iterations 5 -q", &out) == 0);
    for (const std::string& name : {std::string("components.glb"), std::string("animation.gltf")}) {
        const std::string path = dir.file(name);
        REQUIRE(runCli("export " + shellQuoted(dir.file("r.h5")) + " -o " + shellQuoted(path) +
                           (name[0] == 'c' ? " --components" : " --animation"), &out) == 0);
        std::string report;
        INFO(path);
        CHECK(validate(path, &report) == 0);
        INFO(report);
        CHECK(report.find("errors 0, warnings 0") != std::string::npos);
        // The glb has its two materials and UVs.
        const std::string bytes = readText(path);
        CHECK(bytes.find("TEXCOORD_0") != std::string::npos);
        CHECK(bytes.find("\"Left\"") != std::string::npos);
        CHECK(bytes.find("\"Right\"") != std::string::npos);
    }
}

TEST_CASE("the validator reports a damaged file (it is not a rubber stamp)") {
    const ExportedGltf& g = exportedGltfFiles().front();
    std::ifstream in(g.path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    TempDir dir;
    const std::string damaged = dir.file("truncated.glb");
    writeText(damaged, bytes.substr(0, bytes.size() / 2));
    std::string report;
    CHECK(validate(damaged, &report) == 1);
    CHECK(report.find("errors 0,") == std::string::npos);
}
