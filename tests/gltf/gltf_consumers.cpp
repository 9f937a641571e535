#include "gltf_consumers.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sys/wait.h>

#include "../support.h"

namespace sdg::test {

std::string shellQuoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

int runCommand(const std::string& command, std::string* output) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string text;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) text.append(buffer.data(), n);
    const int status = pclose(pipe);
    if (output) *output = text;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double printedLinearisationErms(const std::string& printed) {
    const std::string key = "linearisation: E_rms ";
    const size_t at = printed.find(key);
    if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
    return std::stod(printed.substr(at + key.size()));
}

namespace {

// The tube bends at two joints and turns and slides as a whole, by more than global motion's
// 5 degrees threshold.
MeshSequence movingTube() {
    MeshSequence s = articulatedTube(10, 12, 24);
    for (int f = 0; f < s.frameCount(); ++f) {
        const Eigen::Matrix3d R = Eigen::AngleAxisd(0.12 * f, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
        const Eigen::RowVector3d t(0.04 * f, -0.02 * f, 0.03 * f);
        Positions& x = s.frames[static_cast<size_t>(f)];
        x = ((x * R.transpose()).rowwise() + t).eval();
    }
    return s;
}

struct Exports {
    TempDir dir;
    std::vector<ExportedGltf> files;

    Exports() {
        const std::string frames = dir.file("tube");
        writeObjFrames(movingTube(), frames);
        std::string out;
        const auto run = [&](const std::string& args) {
            INFO("sparsedg " << args);
            const int code = runCli(args, &out);
            INFO(out);
            REQUIRE(code == 0);
        };
        const std::string dg = dir.file("dg.h5"), vertex = dir.file("vertex.h5");
        const std::string dgSigned = dir.file("dg-signed.h5"), vertexSigned = dir.file("vertex-signed.h5");
        run("decompose " + shellQuoted(frames) + " -o " + shellQuoted(dg) + " -K 4 --iterations 15 --weight-constraint nonnegative -q");
        run("decompose " + shellQuoted(frames) + " -o " + shellQuoted(vertex) + " --method vertex --align -K 4 --iterations 15 -q");
        run("decompose " + shellQuoted(frames) + " -o " + shellQuoted(dgSigned) + " -K 4 --iterations 15 --weight-constraint signed -q");
        run("decompose " + shellQuoted(frames) + " -o " + shellQuoted(vertexSigned) +
            " --method vertex --align -K 4 --iterations 15 --weight-constraint signed -q");
        const auto exportAs = [&](const std::string& label, const std::string& result, const std::string& name, bool components) {
            const std::string path = dir.file(name);
            run("export " + shellQuoted(result) + " -o " + shellQuoted(path) + (components ? " --components" : " --animation") +
                " --fps " + std::to_string(kTestFramesPerSecond));
            files.push_back({label, path, result, components, out});
        };
        exportAs("dg --components", dg, "dg components.glb", true);  // a space: the .bin's URI is encoded
        exportAs("dg --animation", dg, "dg-animation.gltf", false);
        exportAs("vertex --components", vertex, "vertex components.gltf", true);
        exportAs("vertex --animation", vertex, "vertex-animation.glb", false);
        // Signed weights: components whose weights go below 0 (Blender's importer would clamp them).
        exportAs("dg signed --components", dgSigned, "dg-signed-components.glb", true);
        exportAs("vertex signed --components", vertexSigned, "vertex-signed-components.gltf", true);
    }
};

}  // namespace

const std::vector<ExportedGltf>& exportedGltfFiles() {
    static const std::unique_ptr<Exports> exports = std::make_unique<Exports>();
    return exports->files;
}

}  // namespace sdg::test
