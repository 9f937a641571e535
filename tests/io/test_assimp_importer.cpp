// The Assimp importer on small hand-written glTF and Collada scenes with known answers: pieces
// merged and welded, frames sampled at the rate asked or found, morph weights and node motion,
// the choice among several meshes or animations, and clear errors for what cannot be read.
// (Blender-made files: tests/blender/test_blender_import.cpp.)
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "sparsedg/io/assimp_importer.h"
#include "sparsedg/io/importer.h"
#include "../support.h"

using namespace sdg;

namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned v = bytes[i] << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) | (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += digits[v >> 18 & 63];
        out += digits[v >> 12 & 63];
        out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

std::vector<unsigned char> floatBytes(const std::vector<float>& values) {
    std::vector<unsigned char> bytes(values.size() * sizeof(float));
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

// A unit square in z = 0 as two glTF primitives (one triangle each, no indices: the shared
// diagonal's corners are stored twice), one morph target lifting corner (1, 1) by 1 in both,
// and an animation over 0..1 s of the target's weight (0 -> 1) and the node's translation
// ((0,0,0) -> (2,0,0)). With `positions` false the second primitive has no POSITION; `lift` is
// the targets' lift and `lastKey` the time of the second key (damaged files: NaN, huge values).
std::string squareGltf(bool positions = true, float lift = 1, float lastKey = 1) {
    const std::vector<float> data = {
        0, 0, 0, 1, 0, 0, 1, 1, 0,  // primitive 0
        0, 0, 0, 1, 1, 0, 0, 1, 0,  // primitive 1
        0, 0, 0, 0, 0, 0, 0, 0, lift,  // target of primitive 0
        0, 0, 0, 0, 0, lift, 0, 0, 0,  // target of primitive 1
        0, lastKey,                 // key times
        0, 1,                       // weights
        0, 0, 0, 2, 0, 0,           // translations
    };
    const std::string second = positions ? R"("POSITION": 1)" : R"("NORMAL": 1)";
    return R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "Square", "mesh": 0}],
  "meshes": [{"name": "SquareMesh", "primitives": [
    {"attributes": {"POSITION": 0}, "targets": [{"POSITION": 2}]},
    {"attributes": {)" + second + R"(}, "targets": [{"POSITION": 3}]}]}],
  "animations": [{"name": "Lift", "channels": [
      {"sampler": 0, "target": {"node": 0, "path": "weights"}},
      {"sampler": 1, "target": {"node": 0, "path": "translation"}}],
    "samplers": [{"input": 4, "output": 5}, {"input": 4, "output": 6}]}],
  "buffers": [{"byteLength": 184, "uri": "data:application/octet-stream;base64,)" + base64(floatBytes(data)) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 144}, {"buffer": 0, "byteOffset": 144, "byteLength": 8},
                  {"buffer": 0, "byteOffset": 152, "byteLength": 8}, {"buffer": 0, "byteOffset": 160, "byteLength": 24}],
  "accessors": [
    {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 72, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 1]},
    {"bufferView": 0, "byteOffset": 108, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 1]},
    {"bufferView": 1, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
    {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR"},
    {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC3"}]
})";
}

// Two quads (two triangles, four positions each) whose nodes move up by 1 and 2 over 0..1 s.
std::string twoQuadsCollada() {
    auto geometry = [](const std::string& id, int x) {
        const std::string a = std::to_string(x), b = std::to_string(x + 1);
        return "<geometry id=\"" + id + "-mesh\" name=\"" + id + "\"><mesh><source id=\"" + id + "-pos\"><float_array id=\"" + id +
               "-pos-array\" count=\"12\">" + a + " 0 0 " + b + " 0 0 " + b + " 1 0 " + a + " 1 0</float_array><technique_common>" +
               "<accessor source=\"#" + id + "-pos-array\" count=\"4\" stride=\"3\"><param name=\"X\" type=\"float\"/>" +
               "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>" +
               "<vertices id=\"" + id + "-vtx\"><input semantic=\"POSITION\" source=\"#" + id + "-pos\"/></vertices>" +
               "<triangles count=\"2\"><input semantic=\"VERTEX\" source=\"#" + id + "-vtx\" offset=\"0\"/><p>0 1 2 0 2 3</p></triangles>" +
               "</mesh></geometry>\n";
    };
    auto animation = [](const std::string& id, int up) {
        return "<animation id=\"" + id + "-move\"><source id=\"" + id + "-in\"><float_array id=\"" + id +
               "-in-array\" count=\"2\">0 1</float_array><technique_common><accessor source=\"#" + id +
               "-in-array\" count=\"2\" stride=\"1\"><param name=\"TIME\" type=\"float\"/></accessor></technique_common></source>" +
               "<source id=\"" + id + "-out\"><float_array id=\"" + id + "-out-array\" count=\"6\">0 0 0 0 " + std::to_string(up) +
               " 0</float_array><technique_common><accessor source=\"#" + id + "-out-array\" count=\"2\" stride=\"3\">" +
               "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor>" +
               "</technique_common></source><sampler id=\"" + id + "-sampler\"><input semantic=\"INPUT\" source=\"#" + id +
               "-in\"/><input semantic=\"OUTPUT\" source=\"#" + id + "-out\"/></sampler><channel source=\"#" + id +
               "-sampler\" target=\"" + id + "/location\"/></animation>\n";
    };
    auto node = [](const std::string& id) {
        return "<node id=\"" + id + "\" name=\"" + id + "\"><translate sid=\"location\">0 0 0</translate><instance_geometry url=\"#" + id +
               "-mesh\"/></node>\n";
    };
    return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
           "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
           "<asset><unit name=\"meter\" meter=\"1\"/><up_axis>Y_UP</up_axis></asset>\n"
           "<library_geometries>" + geometry("Left", 0) + geometry("Right", 3) + "</library_geometries>\n"
           "<library_animations>" + animation("Left", 1) + animation("Right", 2) + "</library_animations>\n"
           "<library_visual_scenes><visual_scene id=\"Scene\" name=\"Scene\">" + node("Left") + node("Right") +
           "</visual_scene></library_visual_scenes>\n<scene><instance_visual_scene url=\"#Scene\"/></scene>\n</COLLADA>\n";
}

// The vertex of `frame` at `p` (within 1e-9), or -1.
int vertexAt(const Positions& frame, const Eigen::RowVector3d& p) {
    for (Eigen::Index v = 0; v < frame.rows(); ++v)
        if ((frame.row(v) - p).norm() < 1e-9) return static_cast<int>(v);
    return -1;
}

}  // namespace

TEST_CASE("assimp: a glTF mesh of two primitives is merged, welded and sampled at the rate asked", "[io][assimp]") {
    test::TempDir dir;
    test::writeText(dir.file("square.gltf"), squareGltf());
    ImportOptions options;
    options.framesPerSecond = 4;
    const MeshSequence s = loadSequence(dir.file("square.gltf"), {}, options);
    // Six stored corners, four places: the diagonal's copies coincide in every frame.
    REQUIRE(s.vertexCount() == 4);
    REQUIRE(s.triangleCount() == 2);
    REQUIRE(s.frameCount() == 5);
    CHECK(s.framesPerSecond == 4);
    for (int f = 0; f < 5; ++f) {
        const double t = f / 4.0;  // weight and translation both go linearly from 0 to 1 over 1 s
        const Positions& p = s.frames[static_cast<size_t>(f)];
        CHECK(vertexAt(p, {2 * t, 0, 0}) >= 0);
        CHECK(vertexAt(p, {2 * t + 1, 0, 0}) >= 0);
        CHECK(vertexAt(p, {2 * t + 1, 1, t}) >= 0);
        CHECK(vertexAt(p, {2 * t, 1, 0}) >= 0);
    }
    CHECK_THAT(s.frameNames[2], Catch::Contains("mesh 'Square'") && Catch::Contains("animation 'Lift'"));
    // Without a rate: the keys' own (two keys 1 s apart: 1 fps).
    const MeshSequence keys = loadSequence(dir.file("square.gltf"));
    CHECK(keys.frameCount() == 2);
    CHECK(keys.framesPerSecond == 1);
    CHECK((keys.frames[1] - s.frames[4]).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("assimp: several animated meshes need a choice, and the error lists them", "[io][assimp]") {
    test::TempDir dir;
    test::writeText(dir.file("two.dae"), twoQuadsCollada());
    try {
        loadSequence(dir.file("two.dae"));
        FAIL("no error");
    } catch (const ImportChoiceError& e) {
        CHECK(e.element == ImportChoiceError::Element::Mesh);
        CHECK(e.choices == std::vector<std::string>{"Left", "Right"});
        CHECK(std::string(e.what()) == dir.file("two.dae") + ": 2 animated meshes ('Left', 'Right'): choose one (--mesh NAME)");
    }
    ImportOptions options;
    options.mesh = "Right";
    options.framesPerSecond = 2;
    const MeshSequence right = loadSequence(dir.file("two.dae"), {}, options);
    REQUIRE(right.frameCount() == 3);
    REQUIRE(right.vertexCount() == 4);  // six corners of two triangles, welded
    CHECK(vertexAt(right.frames[0], {3, 0, 0}) >= 0);
    CHECK(vertexAt(right.frames[1], {3, 1, 0}) >= 0);  // half way up to 2
    CHECK(vertexAt(right.frames[2], {4, 3, 0}) >= 0);
    options.mesh = "Middle";
    CHECK(test::inputErrorOf([&] { loadSequence(dir.file("two.dae"), {}, options); }) ==
          dir.file("two.dae") + ": no mesh named 'Middle' (meshes: 'Left', 'Right')");
    options.mesh = "Left";
    options.animation = "Dance";
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.file("two.dae"), {}, options); }),
               Catch::StartsWith(dir.file("two.dae") + ": no animation named 'Dance' (animations: '"));
}

TEST_CASE("assimp: bad scenes fail with the file and the element named", "[io][assimp]") {
    test::TempDir dir;
    // A primitive without positions.
    test::writeText(dir.file("nopositions.gltf"), squareGltf(false));
    const std::string noPositions = test::inputErrorOf([&] { loadSequence(dir.file("nopositions.gltf")); });
    CHECK_THAT(noPositions, Catch::StartsWith(dir.file("nopositions.gltf") + ": "));
    CHECK_THAT(noPositions, Catch::Contains("position", Catch::CaseSensitive::No));
    // Not a scene at all, and a file cut short.
    test::writeText(dir.file("text.glb"), "hello");
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.file("text.glb")); }), Catch::StartsWith(dir.file("text.glb") + ": not a readable scene: "));
    const std::string gltf = squareGltf();
    test::writeText(dir.file("cut.gltf"), gltf.substr(0, gltf.size() / 2));
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.file("cut.gltf")); }), Catch::StartsWith(dir.file("cut.gltf") + ": not a readable scene: "));
    // Options that choose within a scene mean nothing to a folder of frames: refused, not ignored.
    test::writeObjFrames(test::articulatedTube(2, 8, 4), dir.file("frames"));
    ImportOptions options;
    options.mesh = "Tube";
    CHECK_THROWS_AS(loadSequence(dir.file("frames"), {}, options), ParameterError);
    options = {};
    options.framesPerSecond = 30;
    CHECK(loadSequence(dir.file("frames"), {}, options).framesPerSecond == 30);  // the rate they play at
}

TEST_CASE("assimp: a Collada morph controller, which Assimp 5.2 skips, is a clear error", "[io][assimp]") {
    // Assimp 5.2.5 keeps the '#' of <morph source="#..."> and finds no geometry: the scene has no mesh.
    test::TempDir dir;
    const std::string collada = twoQuadsCollada();
    std::string morph = collada.substr(0, collada.find("<library_animations>"));
    morph += "<library_controllers><controller id=\"Left-morph\"><morph source=\"#Left-mesh\" method=\"NORMALIZED\">"
             "<source id=\"t\"><IDREF_array id=\"t-array\" count=\"1\">Right-mesh</IDREF_array></source>"
             "<targets><input semantic=\"MORPH_TARGET\" source=\"#t\"/></targets></morph></controller></library_controllers>"
             "<library_visual_scenes><visual_scene id=\"Scene\"><node id=\"Left\" name=\"Left\"><instance_controller url=\"#Left-morph\"/>"
             "</node></visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#Scene\"/></scene></COLLADA>\n";
    test::writeText(dir.file("morph.dae"), morph);
    CHECK_THAT(test::inputErrorOf([&] { loadSequence(dir.file("morph.dae")); }), Catch::StartsWith(dir.file("morph.dae") + ": no mesh"));
}

TEST_CASE("assimp: a long import can be cancelled", "[io][assimp]") {
    test::TempDir dir;
    test::writeText(dir.file("square.gltf"), squareGltf());
    int calls = 0;
    CHECK_THROWS_AS(loadSequence(dir.file("square.gltf"), [&](const ProgressInfo&) { return ++calls < 3; }), Cancelled);
    CHECK(calls == 3);
    CHECK(ImporterRegistry::global().hasExtension("a/walk.FBX"));
    CHECK(ImporterRegistry::global().hasExtension("a/walk.glb"));
    CHECK_THAT(ImporterRegistry::global().fileDialogFilter("All"), Catch::Contains("FBX, glTF or Collada scene (*.fbx *.gltf *.glb *.dae)"));
}

TEST_CASE("assimp importer: NaN or infinite positions and key times are clear errors, never reach the weld", "[assimp]") {
    // A damaged file's morph target (or bone matrix) made frames NaN, and NaN reached the weld
    // grid's integer cell index (UBSan, issue 23); a NaN or huge key time made the frame count's
    // float-to-integer cast undefined. Each is now an InputError naming the file.
    test::TempDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const float lift : {nan, inf}) {
        const std::string path = dir.file("lift.gltf");
        test::writeText(path, squareGltf(true, lift));
        const std::string message = test::inputErrorOf([&] { loadAssimpAnimation(path); });
        CHECK_THAT(message, Catch::Contains(path) && Catch::Contains("NaN or infinite coordinate"));
    }
    for (const float key : {nan, inf, 3e38f}) {
        const std::string path = dir.file("key.gltf");
        test::writeText(path, squareGltf(true, 1, key));
        ImportOptions options;
        options.framesPerSecond = 1e6;  // with the huge key: 3e44 frames, refused as a number before any cast
        try {
            loadAssimpAnimation(path, options);
            FAIL("loaded a square with key time " << key);
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains(path));
        }
    }
}

TEST_CASE("assimp importer: a scene's bytes load from memory as from the file, the format by the name's extension", "[assimp]") {
    test::TempDir dir;
    const std::string text = squareGltf();
    test::writeText(dir.file("square.gltf"), text);
    const MeshSequence fromFile = loadAssimpAnimation(dir.file("square.gltf"));
    const MeshSequence fromMemory = loadAssimpAnimationFromMemory(text.data(), text.size(), "square.gltf");
    REQUIRE(fromMemory.frameCount() == fromFile.frameCount());
    for (int f = 0; f < fromFile.frameCount(); ++f) CHECK(fromMemory.frames[static_cast<size_t>(f)] == fromFile.frames[static_cast<size_t>(f)]);
    CHECK(fromMemory.faces == fromFile.faces);
    CHECK(fromMemory.surface == fromFile.surface);
    CHECK_THAT(fromMemory.frameNames[0], Catch::Contains("square.gltf"));
    CHECK_THROWS_AS(loadAssimpAnimationFromMemory(text.data(), 0, "empty.gltf"), InputError);
    CHECK_THAT(test::inputErrorOf([&] { loadAssimpAnimationFromMemory(text.data(), text.size() / 2, "half.gltf"); }), Catch::Contains("half.gltf"));
}

TEST_CASE("assimp importer: a damaged Collada count or a byte that is no XML character is refused before Assimp reads it", "[assimp]") {
    // Assimp 5.2.5 allocated 1.6 GB (and took minutes) for such files (fuzzing, issue 23).
    test::TempDir dir;
    const std::string good = twoQuadsCollada();
    REQUIRE(good.find("count=\"12\"") != std::string::npos);
    const auto errorOf = [&](const std::string& text) {
        test::writeText(dir.file("bad.dae"), text);
        return test::inputErrorOf([&] { loadAssimpAnimation(dir.file("bad.dae"), ImportOptions{0, "Left", ""}); });
    };
    std::string huge = good;
    huge.replace(huge.find("count=\"12\""), 10, "count=\"268435456\"");
    CHECK_THAT(errorOf(huge), Catch::Contains("bad.dae:") && Catch::Contains("count of 268435456 is more than the file's"));
    std::string longer = good;
    longer.replace(longer.find("stride=\"3\""), 10, "stride=\"00000000000000000000000000000000000000000000000000099999999999999999999999\"");
    CHECK_THAT(errorOf(longer), Catch::Contains("stride of 99999999999999999999...") && Catch::Contains("a damaged file"));
    std::string binary = good;
    binary[binary.find("<p>") + 4] = '\xff';
    CHECK_THAT(errorOf(binary), Catch::Contains("bad.dae:") && Catch::Contains("not XML text"));
    // The same checks on bytes in memory; a count of the file's size or less is Assimp's to judge.
    CHECK_THROWS_AS(loadAssimpAnimationFromMemory(binary.data(), binary.size(), "bad.dae"), InputError);
    std::string fits = good;
    fits.replace(fits.find("count=\"12\""), 10, "count=\"0012\"");
    test::writeText(dir.file("fits.dae"), fits);
    CHECK(loadAssimpAnimation(dir.file("fits.dae"), ImportOptions{0, "Left", ""}).vertexCount() == 4);
}

namespace {

// Blender's skinned FBX of the fuzz corpus (its first byte is the fuzz target's format byte).
std::string skinFbx() { return test::readText(test::sourcePath("tests/fuzz/corpus/scene_import/skin-fbx.seed")).substr(1); }

// Where the first array property of the first record called `name` starts in a binary FBX (its
// type code), and a uint32 or float there.
size_t firstArrayOf(const std::string& fbx, const std::string& name) {
    const size_t at = fbx.find(std::string(1, static_cast<char>(name.size())) + name);
    REQUIRE(at != std::string::npos);
    return at + 1 + name.size();
}
uint32_t word(const std::string& bytes, size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

}  // namespace

TEST_CASE("assimp importer: a glTF skin without inverse bind matrices is refused before Assimp reads it", "[assimp]") {
    // Fuzzing renamed "inverseBindMatrices" in a Blender export (the seed skin-glb): Assimp 5.2.5's
    // glTF 2 importer then read a null accessor and crashed. The key is optional in glTF 2.0.
    const std::string seed = test::readText(test::sourcePath("tests/fuzz/corpus/scene_import/skin-no-inverse-bind-glb.seed"));
    REQUIRE(seed.size() > 20);
    const std::string glb = seed.substr(1);  // the fuzzer's format byte first
    REQUIRE(glb.substr(0, 4) == "glTF");
    CHECK_THAT(test::inputErrorOf([&] { loadAssimpAnimationFromMemory(glb.data(), glb.size(), "renamed.glb"); }),
               Catch::Contains("renamed.glb") && Catch::Contains("glTF skin 0 has no inverseBindMatrices"));
    // A chunk length the file cannot hold (fuzzing: 2.7e9, which Assimp allocates) is refused.
    std::string longChunk = glb;
    longChunk[15] = static_cast<char>(0xa1);
    CHECK_THAT(test::inputErrorOf([&] { loadAssimpAnimationFromMemory(longChunk.data(), longChunk.size(), "long.glb"); }),
               Catch::Contains("long.glb") && Catch::Contains("first chunk declares"));
    // The seed it came from, with the key, still loads.
    const std::string original = test::readText(test::sourcePath("tests/fuzz/corpus/scene_import/skin-glb.seed")).substr(1);
    CHECK(loadAssimpAnimationFromMemory(original.data(), original.size(), "skin.glb").frameCount() > 1);
    // Text glTF: the same rule (the skin's name holds escaped quotes, which the reader steps over).
    std::string text = squareGltf();
    const size_t open = text.find('{');
    REQUIRE(open != std::string::npos);
    const std::string withSkin = text.substr(0, open + 1) + "\"skins\":[{\"joints\":[0],\"name\":\"a \\\"quoted\\\" skin\"}]," + text.substr(open + 1);
    CHECK_THAT(test::inputErrorOf([&] { loadAssimpAnimationFromMemory(withSkin.data(), withSkin.size(), "skin.gltf"); }),
               Catch::Contains("glTF skin 0 has no inverseBindMatrices"));
}

TEST_CASE("assimp importer: an FBX curve that travels absurdly far, or an array its bytes cannot hold, is refused before Assimp reads it",
          "[assimp]") {
    // A fuzzed KeyValueFloat of -5.2e10 made Assimp 5.2.5's converter insert a key per 180 degrees:
    // `sparsedg info` took 24 GB and was killed after three minutes.
    test::TempDir dir;
    const std::string good = skinFbx();
    const auto errorOf = [&](const std::string& bytes) {
        test::writeText(dir.file("bad.fbx"), bytes);
        return test::inputErrorOf([&] { loadAssimpAnimation(dir.file("bad.fbx")); });
    };
    REQUIRE(loadAssimpAnimationFromMemory(good.data(), good.size(), "skin.fbx").frameCount() == 20);

    const size_t curve = firstArrayOf(good, "KeyValueFloat");
    REQUIRE(good[curve] == 'f');
    REQUIRE(word(good, curve + 5) == 0);  // stored, not compressed
    REQUIRE(word(good, curve + 1) >= 2);
    std::string far = good;
    const float jump = -5.2e10f;
    std::memcpy(far.data() + curve + 13 + 4, &jump, 4);  // the second key
    CHECK_THAT(errorOf(far), Catch::Contains("bad.fbx:") && Catch::Contains("(KeyValueFloat): an animation curve whose") &&
                                 Catch::Contains("between their keys, more than 1.8e+08 (a damaged file)"));
    CHECK_THROWS_AS(loadAssimpAnimationFromMemory(far.data(), far.size(), "far.fbx"), InputError);
    const float infinite = std::numeric_limits<float>::infinity();
    std::memcpy(far.data() + curve + 13 + 4, &infinite, 4);
    CHECK_THAT(errorOf(far), Catch::Contains("travel inf"));

    // A compressed array (Blender compresses vertices) whose count its bytes cannot inflate to,
    // and a stored one whose length is not its count's.
    const size_t vertices = firstArrayOf(good, "Vertices");
    REQUIRE(good[vertices] == 'd');
    REQUIRE(word(good, vertices + 5) == 1);
    std::string compressed = good;
    const uint32_t huge = 0x40000000;
    std::memcpy(compressed.data() + vertices + 1, &huge, 4);
    CHECK_THAT(errorOf(compressed), Catch::Contains("(Vertices): an array of 1073741824 values in") &&
                                        Catch::Contains("compressed bytes (a damaged file)"));
    std::string stored = good;
    const uint32_t more = word(good, curve + 1) + 1;
    std::memcpy(stored.data() + curve + 1, &more, 4);
    CHECK_THAT(errorOf(stored), Catch::Contains("(KeyValueFloat): an array of " + std::to_string(more) + " values in"));

    // ASCII FBX: the same curve travel and a declared count larger than the file.
    CHECK_THAT(errorOf("; FBX 7.4.0 project file\nKeyValueFloat: *3 {\n\ta: 0,1e12,0\n}\n"),
               Catch::Contains("bad.fbx:2: KeyValueFloat: an animation curve whose 3 values travel 2e+12"));
    CHECK_THAT(errorOf("; FBX 7.4.0 project file\nVertices: *99999999999 {\n\ta: 0\n}\n"),
               Catch::Contains("bad.fbx:2: an array of 99999999999 values, more than the file's"));
    // A curve that turns a few times is fine (Assimp's to read: not an FBX it can use here).
    CHECK_THAT(errorOf("; FBX 7.4.0 project file\nKeyValueFloat: *3 {\n\ta: 0,720,-1e3\n}\n"), !Catch::Contains("travel"));
}

namespace {

// Where the KTime value of the stack's binary P record `name` ("LocalStart", "LocalStop") starts:
// after its strings name, "KTime", "Time", "" comes the 'L' type code. The last such record: the
// first is the stack template's in Definitions.
size_t stackTimeOf(const std::string& fbx, const std::string& name) {
    const size_t at = fbx.rfind(std::string(1, 'S') + std::string(1, static_cast<char>(name.size())) + std::string(3, '\0') + name);
    REQUIRE(at != std::string::npos);
    const size_t value = fbx.find(std::string("S\0\0\0\0L", 6), at);
    REQUIRE(value != std::string::npos);
    return value + 6;
}

}  // namespace

TEST_CASE("assimp importer: FBX animation times that Assimp's converter cannot take are refused before it reads them", "[assimp]") {
    // Fuzzing raised a stack's LocalStart past its LocalStop and cut the rotation curves from its
    // layer: Assimp 5.2.5 kept no key of the node's curves and aborted on an assertion.
    const std::string fuzzed = test::readText(test::sourcePath("tests/fuzz/corpus/scene_import/inverted-stack-fbx.seed")).substr(1);
    CHECK_THAT(test::inputErrorOf([&] { loadAssimpAnimationFromMemory(fuzzed.data(), fuzzed.size(), "inverted.fbx"); }),
               Catch::StartsWith("inverted.fbx: byte ") &&
                   Catch::EndsWith("(AnimationStack): an animation stack whose LocalStart (47.65 s) is after its LocalStop (0.8333 s) "
                                   "(a damaged file)"));
    // Fuzzing again: the type of the stack's LocalStop became "KThme", which Assimp does not read
    // as a time; the template's LocalStop, 0, stood in for it.
    const std::string retyped = test::readText(test::sourcePath("tests/fuzz/corpus/scene_import/retyped-stop-fbx.seed")).substr(1);
    CHECK_THAT(test::inputErrorOf([&] { loadAssimpAnimationFromMemory(retyped.data(), retyped.size(), "retyped.fbx"); }),
               Catch::Contains("(AnimationStack): an animation stack whose LocalStart (0.04167 s) is after its LocalStop (0 s) (its "
                               "LocalStop is no KTime value: the template's, or 0)"));
    // Blender's skin: one stack, frames 1-20 at 24 per second, its keys within the range.
    const std::string good = skinFbx();
    const auto withTimes = [&](int64_t start, int64_t stop) {
        std::string bytes = good;
        std::memcpy(bytes.data() + stackTimeOf(good, "LocalStart"), &start, 8);
        std::memcpy(bytes.data() + stackTimeOf(good, "LocalStop"), &stop, 8);
        return bytes;
    };
    const auto errorOf = [](const std::string& bytes) {
        return test::inputErrorOf([&] { loadAssimpAnimationFromMemory(bytes.data(), bytes.size(), "skin.fbx"); });
    };
    const int64_t second = 46186158000;
    CHECK(loadAssimpAnimationFromMemory(good.data(), good.size(), "skin.fbx").frameCount() == 20);
    CHECK_THAT(errorOf(withTimes(second, second / 2)), Catch::Contains("LocalStart (1 s) is after its LocalStop (0.5 s)"));
    // A range before every key: each curve is named.
    CHECK_THAT(errorOf(withTimes(1, 2)), Catch::Contains("(KeyTime): an animation curve whose 20 keys, from 0.04167 s to 0.8333 s, "
                                                         "all lie outside the time range of every animation stack"));
    CHECK_THAT(errorOf(withTimes(0, int64_t(1) << 62 | 1)), Catch::Contains("(AnimationStack): an animation stack whose time") &&
                                                                Catch::Contains("is beyond any animation"));
    // A range that holds some of the keys (the first half second) is Assimp's to read.
    CHECK(loadAssimpAnimationFromMemory(withTimes(0, second / 2).data(), good.size(), "half.fbx").frameCount() >= 1);
}
