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
#include <locale>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>
#include <unistd.h>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"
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

tinygltf::Value text(const std::string& s) { return tinygltf::Value(s); }

// The glTF vertices: a glTF vertex has one texture coordinate and one normal, so a mesh vertex
// whose corners have several (a UV seam, a hard edge) is several glTF vertices. The mesh's V
// vertices come first, in order, each with the attributes of its first corner (so that a mesh
// without seams keeps its vertex numbers), then one more for every other combination of
// (vertex, texture coordinate, normal slot) a corner has, in the order the corners meet them.
struct GltfVertices {
    std::vector<int> vertex;     // per glTF vertex: its mesh vertex
    std::vector<int> texcoord;   // row of surface.texcoords, -1: none
    std::vector<int> slot;       // its normal slot
    Triangles faces;             // M x 3 in glTF vertices
    Triangles cornerSlots;       // M x 3 normal slots: the surface's, else the vertex (smooth)
    int slotCount = 0;
};

GltfVertices splitVertices(const Triangles& faces, const Surface& surface, int V) {
    GltfVertices g;
    const Eigen::Index M = faces.rows();
    const bool uv = surface.hasTexcoords() && surface.cornerTexcoords.rows() == M;
    const bool normals = surface.hasNormals() && surface.cornerNormals.rows() == M;
    g.slotCount = normals ? surface.normalCount + V : V;
    g.cornerSlots.resize(M, 3);
    g.faces.resize(M, 3);
    g.vertex.resize(static_cast<size_t>(V));
    g.texcoord.assign(static_cast<size_t>(V), -1);
    g.slot.resize(static_cast<size_t>(V));
    std::vector<bool> seen(static_cast<size_t>(V), false);
    for (int v = 0; v < V; ++v) g.vertex[static_cast<size_t>(v)] = v, g.slot[static_cast<size_t>(v)] = normals ? surface.normalCount + v : v;
    std::map<std::tuple<int, int, int>, int> copies;
    for (Eigen::Index t = 0; t < M; ++t)
        for (int c = 0; c < 3; ++c) {
            const int v = faces(t, c);
            const int texcoord = uv ? surface.cornerTexcoords(t, c) : -1;
            const int given = normals ? surface.cornerNormals(t, c) : -1;
            const int slot = given >= 0 ? given : (normals ? surface.normalCount + v : v);
            g.cornerSlots(t, c) = slot;
            const size_t i = static_cast<size_t>(v);
            if (!seen[i]) {
                seen[i] = true;
                g.texcoord[i] = texcoord;
                g.slot[i] = slot;
                g.faces(t, c) = v;
            } else if (g.texcoord[i] == texcoord && g.slot[i] == slot) {
                g.faces(t, c) = v;
            } else {
                const auto key = std::make_tuple(v, texcoord, slot);
                auto it = copies.find(key);
                if (it == copies.end()) {
                    it = copies.emplace(key, static_cast<int>(g.vertex.size())).first;
                    g.vertex.push_back(v);
                    g.texcoord.push_back(texcoord);
                    g.slot.push_back(slot);
                }
                g.faces(t, c) = it->second;
            }
        }
    return g;
}

// Per glTF vertex, the position of its mesh vertex in `p` (V x 3), as floats.
std::vector<float> vertexFloats(const Positions& p, const GltfVertices& g) {
    std::vector<float> out(3 * g.vertex.size());
    for (size_t i = 0; i < g.vertex.size(); ++i)
        for (int c = 0; c < 3; ++c) out[3 * i + static_cast<size_t>(c)] = static_cast<float>(p(g.vertex[i], c));
    return out;
}

// Per glTF vertex, its slot's normal in the pose `p` (unit length in float, as glTF requires).
std::vector<float> normalFloats(const Positions& p, const Triangles& faces, const GltfVertices& g) {
    const Positions normals = slotNormals(p, faces, g.cornerSlots, g.slotCount);
    std::vector<float> out(3 * g.vertex.size());
    for (size_t i = 0; i < g.vertex.size(); ++i) {
        Eigen::Vector3f n = normals.row(g.slot[i]).transpose().cast<float>();
        n.normalize();
        for (int c = 0; c < 3; ++c) out[3 * i + static_cast<size_t>(c)] = n(c);
    }
    return out;
}

// The Kd colour of material `name` in the OBJ material libraries' texts, if one says it.
std::optional<Eigen::Vector3d> diffuseColour(const Surface& surface, const std::string& name) {
    for (const MaterialLibrary& library : surface.materialLibraries) {
        std::istringstream in(library.text);
        bool inside = false;
        for (std::string line; std::getline(in, line);) {
            std::istringstream fields(line);
            fields.imbue(std::locale::classic());
            std::string key;
            fields >> key;
            if (key == "newmtl") {
                std::string rest;
                std::getline(fields >> std::ws, rest);
                while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.pop_back();
                inside = rest == name;
            } else if (inside && key == "Kd") {
                Eigen::Vector3d kd;
                if (fields >> kd.x() >> kd.y() >> kd.z() && kd.allFinite()) return kd.cwiseMax(0.0).cwiseMin(1.0);
            }
        }
    }
    return std::nullopt;
}

tinygltf::Model buildModel(const BlendShapeAnimation& a) {
    const int V = static_cast<int>(a.rest.rows()), K = a.targetCount(), F = a.frameCount();
    if (V == 0 || a.faces.rows() == 0) throw ParameterError("glTF export: the mesh is empty");
    for (const BlendShape& t : a.targets)
        if (t.delta.rows() != V) throw ParameterError("glTF export: blend shape " + t.name + " has the wrong vertex count");
    if (a.weights.cols() != K) throw ParameterError("glTF export: the weights do not match the blend shapes");
    if (!a.motions.empty() && static_cast<int>(a.motions.size()) != F)
        throw ParameterError("glTF export: the motions do not match the frames");

    const std::string problem = surfaceInconsistency(a.surface, V, a.faces);
    if (!problem.empty()) throw ParameterError("glTF export: the surface does not fit the mesh: " + problem);

    tinygltf::Model model;
    ModelBuilder builder(model);
    // The vertex attributes, shared by every primitive (one per material group).
    const GltfVertices g = splitVertices(a.faces, a.surface, V);
    std::map<std::string, int> attributes;
    attributes["POSITION"] = builder.floats(vertexFloats(a.rest, g), TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    const std::vector<float> restNormals = normalFloats(a.rest, a.faces, g);
    attributes["NORMAL"] = builder.floats(restNormals, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (a.surface.hasTexcoords()) {
        // glTF's v runs down from the image's top; the surface's (OBJ's, Assimp's) up from its bottom.
        std::vector<float> uv(2 * g.vertex.size(), 0.0f);
        for (size_t i = 0; i < g.vertex.size(); ++i)
            if (g.texcoord[i] >= 0) {
                uv[2 * i] = static_cast<float>(a.surface.texcoords(g.texcoord[i], 0));
                uv[2 * i + 1] = static_cast<float>(1.0 - a.surface.texcoords(g.texcoord[i], 1));
            }
        attributes["TEXCOORD_0"] = builder.floats(uv, TINYGLTF_TYPE_VEC2, 2, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    std::vector<std::map<std::string, int>> targets;
    tinygltf::Value::Array names;
    for (const BlendShape& t : a.targets) {
        // Each target moves the normals too: the pose's normals minus the rest's.
        const Positions posed = a.rest + t.delta;
        std::vector<float> normalDelta = normalFloats(posed, a.faces, g);
        for (size_t i = 0; i < normalDelta.size(); ++i) normalDelta[i] -= restNormals[i];
        targets.push_back({{"POSITION", builder.floats(vertexFloats(t.delta, g), TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER)},
                           {"NORMAL", builder.floats(normalDelta, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER)}});
        names.push_back(text(t.name));
    }
    // One primitive per material group (in the order the triangles meet them), each a material
    // of the group's name; without materials one primitive without one.
    std::vector<int> groups;  // material of each primitive, -1: none
    std::vector<std::vector<Eigen::Index>> groupTriangles;
    for (Eigen::Index t = 0; t < g.faces.rows(); ++t) {
        const int m = a.surface.hasMaterials() ? a.surface.triangleMaterials[static_cast<size_t>(t)] : -1;
        auto it = std::find(groups.begin(), groups.end(), m);
        if (it == groups.end()) {
            groups.push_back(m);
            groupTriangles.emplace_back();
            it = groups.end() - 1;
        }
        groupTriangles[static_cast<size_t>(it - groups.begin())].push_back(t);
    }
    std::map<int, int> materialOf;  // surface material -> glTF material
    tinygltf::Mesh mesh;
    mesh.name = "SparseDG";
    for (size_t p = 0; p < groups.size(); ++p) {
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.attributes = attributes;
        primitive.targets = targets;
        Triangles faces(static_cast<Eigen::Index>(groupTriangles[p].size()), 3);
        for (size_t i = 0; i < groupTriangles[p].size(); ++i) faces.row(static_cast<Eigen::Index>(i)) = g.faces.row(groupTriangles[p][i]);
        primitive.indices = builder.indices(faces);
        if (groups[p] >= 0) {
            auto it = materialOf.find(groups[p]);
            if (it == materialOf.end()) {
                tinygltf::Material material;
                material.name = a.surface.materials[static_cast<size_t>(groups[p])];
                // Not metal (glTF's default metallicFactor is 1): OBJ and most scene materials are dielectrics.
                material.pbrMetallicRoughness.metallicFactor = 0.0;
                if (const auto kd = diffuseColour(a.surface, material.name))
                    material.pbrMetallicRoughness.baseColorFactor = {kd->x(), kd->y(), kd->z(), 1.0};
                model.materials.push_back(std::move(material));
                it = materialOf.emplace(groups[p], static_cast<int>(model.materials.size()) - 1).first;
            }
            primitive.material = it->second;
        }
        mesh.primitives.push_back(std::move(primitive));
    }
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
        {"kept", text("positions, normals recomputed from each pose (rest and morph targets), the input's first UV "
                      "channel (TEXCOORD_0) and one material per material group by name (OBJ: with the .mtl's Kd)")},
        {"dropped", text("skeletons, skin weights, cameras, textures (images) and material parameters other than the "
                         "name and the OBJ diffuse colour are not exported")}};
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
