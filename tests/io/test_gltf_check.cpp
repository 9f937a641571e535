// The glTF pre-check (lib/src/io/assimp/gltf_check.h), called on bytes directly: a skin without
// inverseBindMatrices and glb lengths the file cannot hold are refused; anything else, including
// JSON the check cannot parse, is left to Assimp. (Through the importer, on Blender's files:
// tests/io/test_assimp_importer.cpp.)
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "io/assimp/gltf_check.h"
#include "sparsedg/core/errors.h"
#include "../support.h"

using namespace sdg;
using sdg::assimp::checkGltf;

namespace {

void putLittleEndian32(std::string& bytes, size_t at, uint32_t v) {
    for (int b = 0; b < 4; ++b) bytes[at + static_cast<size_t>(b)] = static_cast<char>((v >> (8 * b)) & 0xff);
}

// A glb of one JSON chunk holding `json` (padded with spaces to 4 bytes, as the format asks).
std::string glb(std::string json) {
    while (json.size() % 4) json += ' ';
    std::string bytes = "glTF" + std::string(16, '\0') + json;
    putLittleEndian32(bytes, 4, 2);
    putLittleEndian32(bytes, 8, static_cast<uint32_t>(bytes.size()));
    putLittleEndian32(bytes, 12, static_cast<uint32_t>(json.size()));
    bytes.replace(16, 4, "JSON");
    return bytes;
}

const std::string kSkinned = R"({"asset":{"version":"2.0"},"skins":[{"joints":[0],"inverseBindMatrices":3}]})";
const std::string kUnskinned = R"({"asset":{"version":"2.0"},"nodes":[{"name":"a \"skins\" node"}]})";
const std::string kWithout = R"({"asset":{"version":"2.0"},"skins":[{"joints":[0],"inverseBindMatrices":3},{"joints":[1],"name":"b"}]})";

}  // namespace

TEST_CASE("gltf check: skins with inverse bind matrices, or none, pass in text and glb", "[gltf_check]") {
    CHECK_NOTHROW(checkGltf(kSkinned, "skin.gltf"));
    CHECK_NOTHROW(checkGltf(kUnskinned, "plain.gltf"));
    CHECK_NOTHROW(checkGltf(glb(kSkinned), "skin.glb"));
    // Not JSON the check can walk: Assimp's to refuse, not ours.
    CHECK_NOTHROW(checkGltf("{\"skins\":[{\"joints\":", "cut.gltf"));
    CHECK_NOTHROW(checkGltf("", "empty.gltf"));
}

TEST_CASE("gltf check: a skin without inverseBindMatrices is refused, naming the file and the skin", "[gltf_check]") {
    const std::string expected =
        "skin.gltf: glTF skin 1 has no inverseBindMatrices, which Assimp 5.2 cannot read (it crashes); export the skin with its "
        "inverse bind matrices (Blender's glTF exporter writes them)";
    CHECK(test::inputErrorOf([&] { checkGltf(kWithout, "skin.gltf"); }) == expected);
    CHECK_THAT(test::inputErrorOf([&] { checkGltf(glb(kWithout), "skin.glb"); }), Catch::StartsWith("skin.glb: glTF skin 1 has no"));
}

TEST_CASE("gltf check: glb header and chunk lengths the file cannot hold are refused", "[gltf_check]") {
    const std::string good = glb(kSkinned);
    std::string total = good;
    putLittleEndian32(total, 8, static_cast<uint32_t>(good.size() + 1));
    CHECK(test::inputErrorOf([&] { checkGltf(total, "total.glb"); }) ==
          "total.glb: the glb header declares " + std::to_string(good.size() + 1) + " bytes, the file holds " +
              std::to_string(good.size()) + " (a damaged or cut file)");
    std::string chunk = good;
    putLittleEndian32(chunk, 12, 2700000000u);  // the fuzzer's find: Assimp allocated 2.7 GB
    CHECK(test::inputErrorOf([&] { checkGltf(chunk, "chunk.glb"); }) ==
          "chunk.glb: the glb's first chunk declares 2700000000 bytes, the file holds " + std::to_string(good.size() - 20) +
              " after it (a damaged or cut file)");
    // A first chunk that is not JSON is Assimp's to refuse.
    std::string binaryFirst = glb(kWithout);
    binaryFirst.replace(16, 4, std::string("BIN\0", 4));
    CHECK_NOTHROW(checkGltf(binaryFirst, "bin.glb"));
}
