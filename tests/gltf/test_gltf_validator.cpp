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
