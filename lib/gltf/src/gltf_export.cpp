#include "sparsedg/gltf/gltf_export.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <unistd.h>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"

namespace sdg {

namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::u8path(path).extension().u8string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Builds the one buffer, its views and accessors. Every element is 4 bytes, so every view starts
// aligned.
class ModelBuilder {
public:
    explicit ModelBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

    // Floats, `components` per element, with the exact min/max of the stored floats (glTF
    // requires them for positions and animation inputs; they are cheap for the rest).
    int floats(const std::vector<float>& values, int type, int components, int target) {
        const size_t count = values.size() / static_cast<size_t>(components);
        tinygltf::Accessor accessor;
        accessor.bufferView = view(values.data(), values.size() * sizeof(float), target);
        accessor.byteOffset = 0;
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        accessor.count = count;
        accessor.type = type;
        accessor.minValues.assign(static_cast<size_t>(components), std::numeric_limits<double>::infinity());
        accessor.maxValues.assign(static_cast<size_t>(components), -std::numeric_limits<double>::infinity());
        for (size_t i = 0; i < count; ++i)
            for (size_t c = 0; c < static_cast<size_t>(components); ++c) {
                const double v = values[i * static_cast<size_t>(components) + c];
                accessor.minValues[c] = std::min(accessor.minValues[c], v);
                accessor.maxValues[c] = std::max(accessor.maxValues[c], v);
            }
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size()) - 1;
    }

    int indices(const Triangles& faces) {
        std::vector<uint32_t> values(static_cast<size_t>(faces.size()));
        for (Eigen::Index t = 0; t < faces.rows(); ++t)
            for (int c = 0; c < 3; ++c) values[static_cast<size_t>(3 * t + c)] = static_cast<uint32_t>(faces(t, c));
        tinygltf::Accessor accessor;
        accessor.bufferView = view(values.data(), values.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        accessor.byteOffset = 0;
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        accessor.count = values.size();
        accessor.type = TINYGLTF_TYPE_SCALAR;
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size()) - 1;
    }

private:
    int view(const void* data, size_t bytes, int target) {
        std::vector<unsigned char>& buffer = model_.buffers[0].data;
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.size();
        v.byteLength = bytes;
        v.target = target;
        const auto* begin = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), begin, begin + bytes);
        model_.bufferViews.push_back(std::move(v));
        return static_cast<int>(model_.bufferViews.size()) - 1;
    }

    tinygltf::Model& model_;
};

std::vector<float> floatsOf(const Positions& p) {
    std::vector<float> out(static_cast<size_t>(p.size()));
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        for (int c = 0; c < 3; ++c) out[static_cast<size_t>(3 * i + c)] = static_cast<float>(p(i, c));
    return out;
}

tinygltf::Value text(const std::string& s) { return tinygltf::Value(s); }

tinygltf::Model buildModel(const BlendShapeAnimation& a) {
    const int V = static_cast<int>(a.rest.rows()), K = a.targetCount(), F = a.frameCount();
    if (V == 0 || a.faces.rows() == 0) throw ParameterError("glTF export: the mesh is empty");
    for (const BlendShape& t : a.targets)
        if (t.delta.rows() != V) throw ParameterError("glTF export: blend shape " + t.name + " has the wrong vertex count");
    if (a.weights.cols() != K) throw ParameterError("glTF export: the weights do not match the blend shapes");
    if (!a.motions.empty() && static_cast<int>(a.motions.size()) != F)
        throw ParameterError("glTF export: the motions do not match the frames");

    tinygltf::Model model;
    ModelBuilder builder(model);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = builder.floats(floatsOf(a.rest), TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.indices = builder.indices(a.faces);
    tinygltf::Value::Array names;
    for (const BlendShape& t : a.targets) {
        primitive.targets.push_back(
            {{"POSITION", builder.floats(floatsOf(t.delta), TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER)}});
        names.push_back(text(t.name));
    }
    tinygltf::Mesh mesh;
    mesh.name = "SparseDG";
    mesh.primitives.push_back(std::move(primitive));
    if (K > 0) {
        mesh.weights.assign(static_cast<size_t>(K), 0.0);
        if (F > 0)
            for (int k = 0; k < K; ++k) mesh.weights[static_cast<size_t>(k)] = a.weights(0, k);
        mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
    }
    model.meshes.push_back(std::move(mesh));

    tinygltf::Node node;
    node.name = "SparseDG";
    node.mesh = 0;
    // The node rests in frame 0's placement, for viewers that do not play the animation.
    std::vector<Eigen::Quaterniond> rotations;
    if (!a.motions.empty()) {
        for (const RigidMotion& m : a.motions) {
            Eigen::Quaterniond q(m.rotation);
            q.normalize();
            // q and -q are one rotation: keep neighbours in one hemisphere so that interpolation
            // between frames takes the short way.
            if (!rotations.empty() && rotations.back().dot(q) < 0) q.coeffs() = -q.coeffs();
            rotations.push_back(q);
        }
        const Eigen::Quaterniond& q0 = rotations.front();
        if (a.rotates()) node.rotation = {q0.x(), q0.y(), q0.z(), q0.w()};
        const Eigen::RowVector3d& t0 = a.motions.front().translation;
        if (a.translates()) node.translation = {t0(0), t0(1), t0(2)};
    }
    model.nodes.push_back(std::move(node));
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;

    if (F > 1 && (K > 0 || a.rotates() || a.translates())) {
        tinygltf::Animation animation;
        animation.name = "SparseDG";
        std::vector<float> times(static_cast<size_t>(F));
        for (int f = 0; f < F; ++f) times[static_cast<size_t>(f)] = static_cast<float>(f / a.framesPerSecond);
        const int input = builder.floats(times, TINYGLTF_TYPE_SCALAR, 1, 0);
        const auto channel = [&](const std::vector<float>& output, int type, int components, const char* path,
                                 const char* interpolation) {
            tinygltf::AnimationSampler sampler;
            sampler.input = input;
            sampler.output = builder.floats(output, type, components, 0);
            sampler.interpolation = interpolation;
            animation.samplers.push_back(std::move(sampler));
            tinygltf::AnimationChannel c;
            c.sampler = static_cast<int>(animation.samplers.size()) - 1;
            c.target_node = 0;
            c.target_path = path;
            animation.channels.push_back(std::move(c));
        };
        if (K > 0) {
            std::vector<float> weights(static_cast<size_t>(F) * static_cast<size_t>(K));
            for (int f = 0; f < F; ++f)
                for (int k = 0; k < K; ++k) weights[static_cast<size_t>(f) * K + k] = static_cast<float>(a.weights(f, k));
            channel(weights, TINYGLTF_TYPE_SCALAR, 1, "weights", a.steppedWeights ? "STEP" : "LINEAR");
        }
        const char* interpolation = a.steppedWeights ? "STEP" : "LINEAR";
        if (a.translates()) {
            std::vector<float> translation;
            for (const RigidMotion& m : a.motions)
                for (int c = 0; c < 3; ++c) translation.push_back(static_cast<float>(m.translation(c)));
            channel(translation, TINYGLTF_TYPE_VEC3, 3, "translation", interpolation);
        }
        if (a.rotates()) {
            std::vector<float> rotation;
            for (const Eigen::Quaterniond& q : rotations) {
                Eigen::Vector4f r(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                                  static_cast<float>(q.w()));
                r.normalize();  // unit length in float, as validators check
                for (int c = 0; c < 4; ++c) rotation.push_back(r(c));
            }
            channel(rotation, TINYGLTF_TYPE_VEC4, 4, "rotation", interpolation);
        }
        model.animations.push_back(std::move(animation));
    }

    model.asset.version = "2.0";
    model.asset.generator = "SparseDG " SPARSEDG_GLTF_VERSION " (tinygltf)";
    tinygltf::Value::Object sparsedg{
        {"description", text(a.description)},
        {"exact", tinygltf::Value(a.exact)},
        {"linearisation_erms", tinygltf::Value(a.linearisationErms)},
        {"erms_units", text("1000 ||A - A~||_F / sqrt(3 V F), the decomposition's normalised units "
                            "(longest bounding-box side = 1)")},
        {"frames_per_second", tinygltf::Value(a.framesPerSecond)},
        {"dropped", text("normals, UVs, materials and skeletons are not exported")}};
    // Which targets are negations of which (splitNegativeWeights), for tools that want the signed
    // weights back: w = weight(negative_of) - weight(target).
    tinygltf::Value::Array negatives;
    for (int k = 0; k < K; ++k) {
        const BlendShape& t = a.targets[static_cast<size_t>(k)];
        if (t.negativeOf < 0) continue;
        if (t.negativeOf >= K) throw ParameterError("glTF export: blend shape " + t.name + " negates a missing target");
        negatives.push_back(tinygltf::Value(tinygltf::Value::Object{
            {"target", tinygltf::Value(k)},
            {"name", text(t.name)},
            {"negative_of", tinygltf::Value(t.negativeOf)},
            {"negative_of_name", text(a.targets[static_cast<size_t>(t.negativeOf)].name)}}));
    }
    if (!negatives.empty()) {
        sparsedg.emplace("negative_targets", tinygltf::Value(negatives));
        sparsedg.emplace("negative_targets_rule",
                         text("target = -(target negative_of); a signed weight w is max(w, 0) on negative_of and "
                              "max(-w, 0) on target: the same blend, every weight >= 0 (importers such as "
                              "Blender 3.4's clamp shape keys at 0)"));
    }
    model.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"sparsedg", tinygltf::Value(std::move(sparsedg))}});
    return model;
}

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read back " + path.u8string());
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A percent-encoded relative URI for a file name (spaces and non-ASCII are not valid in a URI).
std::string uriOf(const std::string& fileName) {
    std::string out;
    for (unsigned char c : fileName) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
            out += static_cast<char>(c);
        } else {
            static const char* hex = "0123456789ABCDEF";
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

// A private temporary folder, removed with everything in it.
struct ScratchFolder {
    fs::path path;
    ScratchFolder() {
        static int counter = 0;
        path = fs::temp_directory_path() / ("sparsedg-gltf-" + std::to_string(::getpid()) + "-" + std::to_string(++counter));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

}  // namespace

bool isGltfPath(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".glb" || ext == ".gltf";
}

void writeGltf(const std::string& path, const BlendShapeAnimation& animation) {
    const std::string ext = lowerExtension(path);
    if (ext != ".glb" && ext != ".gltf")
        throw ParameterError("a glTF file ends in .glb (binary) or .gltf (JSON + .bin), got " + path);
    tinygltf::Model model = buildModel(animation);
    tinygltf::TinyGLTF writer;
    if (ext == ".glb") {
        std::ostringstream bytes;
        if (!writer.WriteGltfSceneToStream(&model, bytes, false, true)) throw Error("cannot write the glTF file " + path);
        writeFileAtomically(path, bytes.str());
        return;
    }
    // tinygltf writes the .bin itself, beside the .gltf and by the buffer's URI: let it write
    // both into a private folder, then move each into place atomically, the .bin first so that
    // no .gltf ever names a missing buffer.
    const fs::path target = fs::u8path(path);
    const std::string binName = target.stem().u8string() + ".bin";
    model.buffers[0].uri = uriOf(binName);
    ScratchFolder scratch;
    const fs::path scratchGltf = scratch.path / "scene.gltf";
    if (!writer.WriteGltfSceneToFile(&model, scratchGltf.string(), false, false, true, false))
        throw Error("cannot write the glTF file " + path);
    writeFileAtomically((target.parent_path() / fs::u8path(binName)).u8string(), readBytes(scratch.path / model.buffers[0].uri));
    writeFileAtomically(path, readBytes(scratchGltf));
}

}  // namespace sdg
