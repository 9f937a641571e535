// writeGltf (gltf/gltf_export.h): what a BlendShapeAnimation becomes in a .glb or a .gltf + .bin,
// read back with tinygltf's loader.
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <filesystem>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/gltf/gltf_export.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

// A 3 x 2 grid with two blend shapes, three frames, a turning and sliding node.
BlendShapeAnimation smallAnimation(bool withMotions) {
    const TriangleMesh grid = test::grid(2.0, 1.0, 3, 2);
    BlendShapeAnimation a;
    a.faces = grid.faces;
    a.rest = grid.vertices;
    a.rest.col(2).array() += 5.0;
    const Eigen::Index V = a.rest.rows();
    Positions up = Positions::Zero(V, 3), side = Positions::Zero(V, 3);
    up.col(2) = Eigen::VectorXd::LinSpaced(V, 0.0, 1.0);
    side.col(0) = Eigen::VectorXd::LinSpaced(V, -0.5, 0.25);
    a.targets = {{"lift", up}, {"slide", side}};
    a.weights.resize(3, 2);
    a.weights << 0.0, 0.0, 0.5, 0.25, 1.0, -0.75;
    a.framesPerSecond = 30.0;
    a.description = "test";
    a.linearisationErms = 1.25;
    if (withMotions)
        for (int f = 0; f < 3; ++f) {
            RigidMotion m;
            m.rotation = Eigen::AngleAxisd(1.3 * f, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
            m.translation = Eigen::RowVector3d(0.5 * f, -1.0, 2.0 * f);
            a.motions.push_back(m);
        }
    return a;
}

tinygltf::Model load(const std::string& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    const bool ok = path.size() > 4 && path.substr(path.size() - 4) == ".glb"
                        ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                        : loader.LoadASCIIFromFile(&model, &error, &warning, path);
    INFO(error << warning);
    REQUIRE(ok);
    return model;
}

std::vector<float> floatsOf(const tinygltf::Model& model, int accessorIndex) {
    const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(accessorIndex));
    REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
    const tinygltf::BufferView& v = model.bufferViews.at(static_cast<size_t>(a.bufferView));
    const size_t n = a.count * static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
    std::vector<float> out(n);
    std::memcpy(out.data(), model.buffers.at(static_cast<size_t>(v.buffer)).data.data() + v.byteOffset + a.byteOffset, n * sizeof(float));
    return out;
}

double maxDifference(const std::vector<float>& stored, const Positions& expected) {
    REQUIRE(stored.size() == static_cast<size_t>(expected.size()));
    double worst = 0;
    for (Eigen::Index i = 0; i < expected.rows(); ++i)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(stored[static_cast<size_t>(3 * i + c)] - expected(i, c)));
    return worst;
}

// Positions of frame f as a glTF viewer computes them: the weights' sampler at frame f, the
// morph targets, then the node's TRS samplers at frame f.
Positions viewerFrame(const tinygltf::Model& m, int f) {
    const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
    const std::vector<float> rest = floatsOf(m, p.attributes.at("POSITION"));
    const Eigen::Index V = static_cast<Eigen::Index>(rest.size() / 3);
    Positions x(V, 3);
    for (Eigen::Index i = 0; i < V; ++i)
        for (int c = 0; c < 3; ++c) x(i, c) = rest[static_cast<size_t>(3 * i + c)];
    const tinygltf::Animation& anim = m.animations.at(0);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Eigen::RowVector3d t = Eigen::RowVector3d::Zero();
    for (const tinygltf::AnimationChannel& c : anim.channels) {
        const std::vector<float> out = floatsOf(m, anim.samplers.at(static_cast<size_t>(c.sampler)).output);
        if (c.target_path == "weights") {
            const size_t K = p.targets.size();
            for (size_t k = 0; k < K; ++k) {
                const std::vector<float> delta = floatsOf(m, p.targets[k].at("POSITION"));
                for (Eigen::Index i = 0; i < V; ++i)
                    for (int col = 0; col < 3; ++col) x(i, col) += out[static_cast<size_t>(f) * K + k] * delta[static_cast<size_t>(3 * i + col)];
            }
        } else if (c.target_path == "rotation") {
            q = Eigen::Quaterniond(out[4 * f + 3], out[4 * f], out[4 * f + 1], out[4 * f + 2]);
        } else if (c.target_path == "translation") {
            t = Eigen::RowVector3d(out[3 * f], out[3 * f + 1], out[3 * f + 2]);
        }
    }
    return ((x * q.toRotationMatrix().transpose()).rowwise() + t).eval();
}

}  // namespace

TEST_CASE("a .glb holds the rest mesh, named morph targets, the weights' and the node's animation") {
    test::TempDir dir;
    const BlendShapeAnimation a = smallAnimation(true);
    const std::string path = dir.file("out.glb");
    writeGltf(path, a);
    const tinygltf::Model m = load(path);
    REQUIRE(m.meshes.size() == 1);
    const tinygltf::Primitive& p = m.meshes[0].primitives.at(0);
    CHECK(p.mode == TINYGLTF_MODE_TRIANGLES);
    CHECK(maxDifference(floatsOf(m, p.attributes.at("POSITION")), a.rest) < 1e-6);
    CHECK(p.attributes.count("TEXCOORD_0") == 0);
    CHECK(m.materials.empty());
    CHECK(m.skins.empty());
    REQUIRE(p.targets.size() == 2);
    CHECK(maxDifference(floatsOf(m, p.targets[1].at("POSITION")), a.targets[1].delta) < 1e-6);
    const tinygltf::Value& names = m.meshes[0].extras.Get("targetNames");
    REQUIRE(names.ArrayLen() == 2);
    CHECK(names.Get(0).Get<std::string>() == "lift");
    CHECK(names.Get(1).Get<std::string>() == "slide");
    const tinygltf::Accessor& indices = m.accessors.at(static_cast<size_t>(p.indices));
    CHECK(indices.count == static_cast<size_t>(a.faces.size()));

    REQUIRE(m.animations.size() == 1);
    const tinygltf::Animation& anim = m.animations[0];
    REQUIRE(anim.channels.size() == 3);  // weights, translation, rotation
    const std::vector<float> times = floatsOf(m, anim.samplers.at(0).input);
    REQUIRE(times.size() == 3);
    CHECK(times[2] == Approx(2.0 / 30.0));
    CHECK(anim.samplers.at(0).interpolation == "LINEAR");
    const std::vector<float> weights = floatsOf(m, anim.samplers.at(0).output);
    REQUIRE(weights.size() == 6);
    CHECK(weights[3] == 0.25f);  // frame 1, target 1
    CHECK(weights[5] == -0.75f);
    double worst = 0;
    for (int f = 0; f < 3; ++f) worst = std::max(worst, (viewerFrame(m, f) - a.frame(f)).rowwise().norm().maxCoeff());
    CHECK(worst < 1e-5);
    const tinygltf::Value& extras = m.asset.extras.Get("sparsedg");
    CHECK(extras.Get("linearisation_erms").GetNumberAsDouble() == 1.25);
    CHECK(extras.Get("exact").Get<bool>() == false);
    CHECK(extras.Get("frames_per_second").GetNumberAsDouble() == 30.0);
    CHECK(extras.Get("description").Get<std::string>() == "test");
}

TEST_CASE("a surface becomes TEXCOORD_0, NORMAL (rest and targets) and a primitive per material, vertices split at UV seams") {
    BlendShapeAnimation a = smallAnimation(false);
    const Eigen::Index V = a.rest.rows(), M = a.faces.rows();
    REQUIRE(M == 12);
    // Triangles 0..5 are material "Skin", 6..11 "Cloth"; each half has its own UVs (a seam
    // between them: the vertices both halves use are split, once).
    Surface& s = a.surface;
    s.texcoords.resize(2 * V, 2);
    for (Eigen::Index v = 0; v < V; ++v) {
        s.texcoords.row(v) << a.rest(v, 0) / 2, a.rest(v, 1);
        s.texcoords.row(V + v) << 0.5 + a.rest(v, 0) / 4, 0.25 * a.rest(v, 1);
    }
    s.cornerTexcoords.resize(M, 3);
    s.materials = {"Skin", "Cloth"};
    for (Eigen::Index t = 0; t < M; ++t) {
        for (int c = 0; c < 3; ++c) s.cornerTexcoords(t, c) = static_cast<int>(a.faces(t, c) + (t >= 6 ? V : 0));
        s.triangleMaterials.push_back(t >= 6 ? 1 : 0);
    }
    std::vector<int> halves(static_cast<size_t>(V), 0);
    for (Eigen::Index t = 0; t < M; ++t)
        for (int c = 0; c < 3; ++c) halves[static_cast<size_t>(a.faces(t, c))] |= t >= 6 ? 2 : 1;
    const long shared = std::count(halves.begin(), halves.end(), 3);
    REQUIRE(shared > 0);

    test::TempDir dir;
    writeGltf(dir.file("surface.glb"), a);
    const tinygltf::Model m = load(dir.file("surface.glb"));
    REQUIRE(m.meshes.size() == 1);
    REQUIRE(m.meshes[0].primitives.size() == 2);
    REQUIRE(m.materials.size() == 2);
    CHECK(m.materials[0].name == "Skin");
    CHECK(m.materials[1].name == "Cloth");
    CHECK(m.materials[0].pbrMetallicRoughness.metallicFactor == 0.0);
    const tinygltf::Primitive& first = m.meshes[0].primitives[0];
    const std::vector<float> position = floatsOf(m, first.attributes.at("POSITION")), uv = floatsOf(m, first.attributes.at("TEXCOORD_0")),
                             normal = floatsOf(m, first.attributes.at("NORMAL"));
    const size_t count = position.size() / 3;
    CHECK(static_cast<long>(count) == V + shared);
    REQUIRE(first.targets.size() == 2);
    const std::vector<float> lift = floatsOf(m, first.targets[0].at("POSITION")), liftNormal = floatsOf(m, first.targets[0].at("NORMAL"));
    const Positions posed = a.rest + a.targets[0].delta;
    Triangles smooth = a.faces;  // no normal slots in the surface: one per vertex
    const Positions restNormals = slotNormals(a.rest, a.faces, smooth, static_cast<int>(V)),
                    posedNormals = slotNormals(posed, a.faces, smooth, static_cast<int>(V));
    Eigen::Index t = 0;
    for (size_t p = 0; p < 2; ++p) {
        const tinygltf::Primitive& primitive = m.meshes[0].primitives[p];
        CHECK(primitive.material == static_cast<int>(p));
        CHECK(primitive.attributes == first.attributes);  // one set of vertex data
        const tinygltf::Accessor& indices = m.accessors.at(static_cast<size_t>(primitive.indices));
        REQUIRE(indices.count == 18);
        const tinygltf::BufferView& view = m.bufferViews.at(static_cast<size_t>(indices.bufferView));
        const auto* index = reinterpret_cast<const uint32_t*>(m.buffers[0].data.data() + view.byteOffset + indices.byteOffset);
        for (size_t k = 0; k < 18; ++k) {
            const Eigen::Index tri = t + static_cast<Eigen::Index>(k / 3);
            const int c = static_cast<int>(k % 3), v = a.faces(tri, c), i = static_cast<int>(index[k]);
            REQUIRE(i < static_cast<int>(count));
            INFO("triangle " << tri << " corner " << c << ": glTF vertex " << i << " of mesh vertex " << v);
            for (int x = 0; x < 3; ++x) {
                CHECK(position[3 * i + x] == static_cast<float>(a.rest(v, x)));
                CHECK(lift[3 * i + x] == static_cast<float>(a.targets[0].delta(v, x)));
                CHECK(std::abs(normal[3 * i + x] - restNormals(v, x)) < 1e-6);
                CHECK(std::abs(normal[3 * i + x] + liftNormal[3 * i + x] - posedNormals(v, x)) < 1e-6);
            }
            const Eigen::RowVector2d expected = s.texcoords.row(s.cornerTexcoords(tri, c));
            CHECK(uv[2 * i] == static_cast<float>(expected(0)));
            CHECK(uv[2 * i + 1] == static_cast<float>(1.0 - expected(1)));  // glTF's v runs down
        }
        t += 6;
    }
    // The lift bends the grid: the targets' normals are not zero.
    double largest = 0;
    for (float x : liftNormal) largest = std::max(largest, static_cast<double>(std::abs(x)));
    CHECK(largest > 0.01);
}

TEST_CASE("without a surface the glTF mesh keeps its vertices, one primitive, smooth normals, no UVs") {
    test::TempDir dir;
    const BlendShapeAnimation a = smallAnimation(false);
    writeGltf(dir.file("plain.glb"), a);
    const tinygltf::Model m = load(dir.file("plain.glb"));
    REQUIRE(m.meshes[0].primitives.size() == 1);
    const tinygltf::Primitive& p = m.meshes[0].primitives[0];
    CHECK(p.material == -1);
    CHECK(p.attributes.count("TEXCOORD_0") == 0);
    CHECK(maxDifference(floatsOf(m, p.attributes.at("POSITION")), a.rest) < 1e-6);
    const std::vector<float> normal = floatsOf(m, p.attributes.at("NORMAL"));
    REQUIRE(normal.size() == static_cast<size_t>(3 * a.rest.rows()));
    for (size_t i = 0; i < normal.size(); i += 3) CHECK(std::abs(normal[i + 2] - 1.0f) < 1e-6);  // the grid lies in z = 5
}

TEST_CASE("negated targets (negative weights split) are named and listed in asset.extras.sparsedg.negative_targets") {
    test::TempDir dir;
    const std::string plainPath = dir.file("plain.glb");
    writeGltf(plainPath, smallAnimation(false));
    CHECK_FALSE(load(plainPath).asset.extras.Get("sparsedg").Has("negative_targets"));  // nothing negated

    BlendShapeAnimation a = smallAnimation(true);  // "slide" goes to -0.75
    splitNegativeWeights(a);
    REQUIRE(a.targetCount() == 3);
    const std::string path = dir.file("split.glb");
    writeGltf(path, a);
    const tinygltf::Model m = load(path);
    const tinygltf::Value& names = m.meshes.at(0).extras.Get("targetNames");
    REQUIRE(names.ArrayLen() == 3);
    CHECK(names.Get(2).Get<std::string>() == "slide (negative)");
    const tinygltf::Value& negatives = m.asset.extras.Get("sparsedg").Get("negative_targets");
    REQUIRE(negatives.ArrayLen() == 1);
    CHECK(negatives.Get(0).Get("target").GetNumberAsInt() == 2);
    CHECK(negatives.Get(0).Get("name").Get<std::string>() == "slide (negative)");
    CHECK(negatives.Get(0).Get("negative_of").GetNumberAsInt() == 1);
    CHECK(negatives.Get(0).Get("negative_of_name").Get<std::string>() == "slide");
    const std::vector<float> weights = floatsOf(m, m.animations.at(0).samplers.at(0).output);
    REQUIRE(weights.size() == 9);
    CHECK(*std::min_element(weights.begin(), weights.end()) >= 0.0f);
    CHECK(weights[8] == 0.75f);  // frame 2, the negation of "slide"
    const BlendShapeAnimation signedOriginal = smallAnimation(true);
    double worst = 0;
    for (int f = 0; f < 3; ++f) worst = std::max(worst, (viewerFrame(m, f) - signedOriginal.frame(f)).rowwise().norm().maxCoeff());
    CHECK(worst < 1e-5);

    a.targets[2].negativeOf = 7;  // a negation of a target that is not there
    CHECK_THROWS_AS(writeGltf(dir.file("broken.glb"), a), ParameterError);
}

TEST_CASE("a .gltf names its .bin beside it (URI-encoded), both written atomically") {
    test::TempDir dir;
    BlendShapeAnimation a = smallAnimation(false);
    a.steppedWeights = true;
    const std::string path = dir.file("my mesh.gltf");
    writeGltf(path, a);
    CHECK(fs::exists(dir.file("my mesh.bin")));
    CHECK(test::readText(path).find("\"uri\": \"my%20mesh.bin\"") != std::string::npos);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir.path())) {
        (void)entry;
        ++files;
    }
    CHECK(files == 2);  // no temporary left behind
    const tinygltf::Model m = load(path);
    REQUIRE(m.animations.size() == 1);
    CHECK(m.animations[0].channels.size() == 1);  // no motion: no node animation
    CHECK(m.animations[0].samplers.at(0).interpolation == "STEP");
    CHECK(m.nodes.at(0).rotation.empty());
    CHECK((viewerFrame(m, 2) - a.frame(2)).rowwise().norm().maxCoeff() < 1e-5);

    // Written again over the old files: replaced, not appended.
    a.targets[0].delta *= 2.0;
    writeGltf(path, a);
    const tinygltf::Model again = load(path);
    CHECK(maxDifference(floatsOf(again, again.meshes[0].primitives[0].targets[0].at("POSITION")), a.targets[0].delta) < 1e-6);
}

TEST_CASE("the glTF container follows the extension, anything else is refused before writing") {
    test::TempDir dir;
    CHECK(isGltfPath("a.GLB"));
    CHECK(isGltfPath("b.gltf"));
    CHECK_FALSE(isGltfPath("c.obj"));
    CHECK_THROWS_AS(writeGltf(dir.file("out.obj"), smallAnimation(false)), ParameterError);
    CHECK_FALSE(fs::exists(dir.file("out.obj")));
    BlendShapeAnimation broken = smallAnimation(false);
    broken.targets[0].delta.resize(2, 3);
    CHECK_THROWS_AS(writeGltf(dir.file("broken.glb"), broken), ParameterError);
    CHECK_FALSE(fs::exists(dir.file("broken.glb")));
}

TEST_CASE("sparsedg export: glTF by the output's extension, its options checked, what is dropped said in --help") {
    std::string out;
    REQUIRE(test::runCli("export --help", &out) == 0);
    CHECK(out.find("OUT.glb|OUT.gltf") != std::string::npos);
    CHECK(out.find("skeletons, skin weights, cameras and texture images are not exported") != std::string::npos);
    CHECK(out.find("\"<name> (negative)\", its negation, with max(-w, 0)") != std::string::npos);
    CHECK(out.find("the same blend (the E_rms unchanged)") != std::string::npos);

    test::TempDir dir;
    const MeshSequence tube = test::articulatedTube(4, 8, 10);
    test::writeObjFrames(tube, dir.file("tube"));
    const std::string result = dir.file("r.h5");
    REQUIRE(test::runCli("decompose '" + dir.file("tube") + "' -o '" + result + "' --method vertex -K 2 --iterations 3 -q", &out) == 0);
    CHECK(test::runCli("export '" + result + "' -o '" + dir.file("a.glb") + "' --components --weight 2", &out) == 2);
    CHECK(out.find("--weight") != std::string::npos);
    CHECK(test::runCli("export '" + result + "' -o '" + dir.file("a.glb") + "' --splocs", &out) == 2);
    CHECK(test::runCli("export '" + result + "' -o '" + dir.file("objs") + "' --components --fps 30", &out) == 2);
    CHECK(out.find("--fps") != std::string::npos);
    CHECK(test::runCli("export '" + result + "' -o '" + dir.file("a.glb") + "' --components --fps 0", &out) == 2);
    CHECK_FALSE(fs::exists(dir.file("a.glb")));
    REQUIRE(test::runCli("export '" + result + "' -o '" + dir.file("a.glb") + "' --components --fps 30", &out) == 0);
    CHECK(out.find("2 morph targets, 4 frames at 30 fps") != std::string::npos);
    CHECK(out.find("linearisation") == std::string::npos);  // vertex components are exact
}
