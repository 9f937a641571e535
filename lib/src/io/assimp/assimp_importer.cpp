#include "sparsedg/io/assimp_importer.h"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/postprocess.h>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <string_view>
#include <tuple>

#include "dae_check.h"
#include "fbx_check.h"
#include "gltf_check.h"
#include "scene_animation.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/vertex_welding.h"
#include "sparsedg/io/make_sequence.h"

namespace sdg {

namespace {

using assimp::Matrix;
using assimp::SceneAnimation;

// Vertices of a seam coincide to the float precision of the file: welded within this share of
// the first frame's bounding-box diagonal, in every frame.
constexpr double kWeldTolerance = 1e-6;

// Assimp's progress polls, passed on as cancellation checks. Cancelled is not thrown through
// Assimp: the poll returns false (Assimp stops) and the reader throws it afterwards.
class ProgressBridge : public Assimp::ProgressHandler {
public:
    ProgressBridge(const ProgressCallback& progress, const std::string& path) : progress_(progress), path_(path) {}
    bool Update(float) override {
        if (cancelled_) return false;  // Assimp may poll again before it stops
        try {
            reportProgress(progress_, {"loading", 0, 0, 0.0, path_, true});
        } catch (const Cancelled&) {
            cancelled_ = true;
        }
        return !cancelled_;
    }
    bool cancelled() const { return cancelled_; }

private:
    const ProgressCallback& progress_;
    std::string path_;
    bool cancelled_ = false;
};

std::string quoted(const std::string& name) { return "'" + name + "'"; }

std::string listed(const std::vector<std::string>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + quoted(names[i]);
    return out;
}

std::string nameOf(const aiNode* node) { return node->mName.C_Str(); }
std::string nameOf(const aiAnimation* animation) { return animation->mName.C_Str(); }

// The nodes that carry triangle meshes, depth first.
void collectMeshNodes(const aiScene& scene, const aiNode* node, std::vector<const aiNode*>* out) {
    bool triangles = false;
    for (unsigned i = 0; i < node->mNumMeshes; ++i)
        triangles = triangles || (scene.mMeshes[node->mMeshes[i]]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) != 0;
    if (triangles) out->push_back(node);
    for (unsigned i = 0; i < node->mNumChildren; ++i) collectMeshNodes(scene, node->mChildren[i], out);
}

const aiNode* boneNode(const aiScene& scene, const aiBone& bone, const aiMesh& mesh, const std::string& path) {
    const aiNode* node = scene.mRootNode->FindNode(bone.mName);
    if (!node) throw InputError(path, 0, "bone " + quoted(bone.mName.C_Str()) + " of mesh " + quoted(mesh.mName.C_Str()) + " has no node in the scene");
    return node;
}

bool isAnimatedBy(const aiScene& scene, const SceneAnimation& animation, const aiNode* node, const std::string& path) {
    if (animation.moves(node)) return true;
    for (unsigned p = 0; p < node->mNumMeshes; ++p) {
        const aiMesh& mesh = *scene.mMeshes[node->mMeshes[p]];
        if (mesh.mNumAnimMeshes > 0 && animation.morphs(node, p)) return true;
        for (unsigned b = 0; b < mesh.mNumBones; ++b)
            if (animation.moves(boneNode(scene, *mesh.mBones[b], mesh, path))) return true;
    }
    return false;
}

struct Choice {
    const aiAnimation* animation = nullptr;
    const aiNode* node = nullptr;
};

// The animation and the mesh node to read, as the options say or as the file allows.
Choice choose(const aiScene& scene, const ImportOptions& options, const std::string& path) {
    std::vector<const aiNode*> meshNodes;
    collectMeshNodes(scene, scene.mRootNode, &meshNodes);
    if (meshNodes.empty()) throw InputError(path, 0, "no mesh (the scene holds no triangles)");
    std::vector<std::string> meshNames;
    for (const aiNode* n : meshNodes) meshNames.push_back(nameOf(n));
    std::vector<std::string> animationNames;
    for (unsigned a = 0; a < scene.mNumAnimations; ++a) animationNames.push_back(nameOf(scene.mAnimations[a]));

    std::vector<const aiNode*> nodes = meshNodes;
    if (!options.mesh.empty()) {
        const auto it = std::find_if(meshNodes.begin(), meshNodes.end(), [&](const aiNode* n) { return nameOf(n) == options.mesh; });
        if (it == meshNodes.end()) throw InputError(path, 0, "no mesh named " + quoted(options.mesh) + " (meshes: " + listed(meshNames) + ")");
        nodes = {*it};
    }
    if (scene.mNumAnimations == 0) throw InputError(path, 0, "no animation (meshes " + listed(meshNames) + " do not move)");

    // Animations that move one of the candidate meshes; with a name, that one.
    std::vector<const aiAnimation*> animations;
    for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
        const aiAnimation* animation = scene.mAnimations[a];
        if (!options.animation.empty()) {
            if (nameOf(animation) == options.animation) animations = {animation};
            continue;
        }
        const SceneAnimation sampled(scene, animation);
        if (std::any_of(nodes.begin(), nodes.end(), [&](const aiNode* n) { return isAnimatedBy(scene, sampled, n, path); }))
            animations.push_back(animation);
    }
    if (!options.animation.empty() && animations.empty())
        throw InputError(path, 0, "no animation named " + quoted(options.animation) + " (animations: " + listed(animationNames) + ")");
    if (animations.empty())
        throw InputError(path, 0, "no animation moves " + (options.mesh.empty() ? "a mesh" : "mesh " + quoted(options.mesh)) +
                                      " (animations: " + listed(animationNames) + "; meshes: " + listed(meshNames) + ")");
    if (animations.size() > 1) {
        std::vector<std::string> names;
        for (const aiAnimation* a : animations) names.push_back(nameOf(a));
        throw ImportChoiceError(path, ImportChoiceError::Element::Animation, names,
                                std::to_string(names.size()) + " animations (" + listed(names) + "): choose one (--animation NAME)");
    }

    Choice choice;
    choice.animation = animations.front();
    const SceneAnimation sampled(scene, choice.animation);
    std::vector<const aiNode*> animated;
    for (const aiNode* n : nodes)
        if (isAnimatedBy(scene, sampled, n, path)) animated.push_back(n);
    if (animated.empty())
        throw InputError(path, 0, "animation " + quoted(nameOf(choice.animation)) + " moves no mesh" +
                                      (options.mesh.empty() ? " (meshes: " + listed(meshNames) + ")" : std::string(" named ") + quoted(options.mesh)));
    if (animated.size() > 1) {
        std::vector<std::string> names;
        for (const aiNode* n : animated) names.push_back(nameOf(n));
        throw ImportChoiceError(path, ImportChoiceError::Element::Mesh, names,
                                std::to_string(names.size()) + " animated meshes (" + listed(names) + "): choose one (--mesh NAME)");
    }
    choice.node = animated.front();
    return choice;
}

// The times to sample, in seconds: uniform at the rate asked, the file's (FBX: its ticks are
// frames), or the rate of the key times.
std::vector<double> frameTimes(const SceneAnimation& animation, const aiAnimation& source, const ImportOptions& options,
                               const std::string& path, double* rate) {
    const std::vector<double>& keys = animation.keyTimes();
    if (keys.empty()) throw InputError(path, 0, "animation " + quoted(nameOf(&source)) + " has no keys");
    if (animation.hasNonFiniteKeys() || !std::all_of(keys.begin(), keys.end(), [](double t) { return std::isfinite(t); }))
        throw InputError(path, 0, "animation " + quoted(nameOf(&source)) + " has a key time that is not a finite number");
    const double start = keys.front(), span = keys.back() - keys.front();
    if (options.framesPerSecond > 0) {
        *rate = options.framesPerSecond;
    } else if (lowerCaseExtension(path) == ".fbx" && source.mTicksPerSecond > 0) {
        *rate = source.mTicksPerSecond;
    } else if (keys.size() == 1) {
        *rate = 0;
    } else {
        double step = span;
        for (size_t i = 1; i < keys.size(); ++i) step = std::min(step, keys[i] - keys[i - 1]);
        *rate = 1.0 / step;
        if (std::abs(*rate - std::round(*rate)) < 1e-3 * *rate) *rate = std::round(*rate);
        for (double t : keys) {
            const double frame = (t - start) * *rate;
            if (std::abs(frame - std::round(frame)) > 1e-3)
                throw InputError(path, 0, "the keys of animation " + quoted(nameOf(&source)) + " lie on no uniform grid (a key at " +
                                              std::to_string(t) + " s, after " + std::to_string(start) +
                                              " s at " + std::to_string(*rate) + " fps): give the frame rate to sample at (--fps N)");
        }
    }
    // The count is checked as a double before it becomes an integer: a damaged file's key times
    // or rate can make it huge or NaN, and that cast would be undefined.
    constexpr double kMaxFrames = 1000000;
    const double steps = *rate > 0 ? std::floor(span * *rate + 1e-6) : 0.0;
    if (!(steps < kMaxFrames))
        throw InputError(path, 0, "animation " + quoted(nameOf(&source)) + " would be more than " + std::to_string(static_cast<long>(kMaxFrames)) +
                                      " frames (" + std::to_string(span) + " s at " + std::to_string(*rate) + " fps)");
    const long count = static_cast<long>(steps) + 1;
    std::vector<double> times;
    for (long f = 0; f < count; ++f) times.push_back(start + static_cast<double>(f) / (*rate > 0 ? *rate : 1.0));
    return times;
}

// One mesh piece: where its vertices are in the merged mesh, checked once.
struct Piece {
    const aiMesh* mesh;
    unsigned index;  // within the node
    Eigen::Index firstVertex;
    std::vector<const aiNode*> bones;
    Eigen::Index firstTriangle = 0, triangleCount = 0;  // its triangles in the merged list
};

std::vector<Piece> piecesOf(const aiScene& scene, const aiNode* node, const std::string& path, Triangles* faces) {
    std::vector<Piece> pieces;
    Eigen::Index vertices = 0;
    std::vector<Eigen::Vector3i> triangles;
    for (unsigned p = 0; p < node->mNumMeshes; ++p) {
        const aiMesh* mesh = scene.mMeshes[node->mMeshes[p]];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines
        const std::string what = "mesh " + quoted(mesh->mName.C_Str()) + " of node " + quoted(nameOf(node));
        if (!mesh->HasPositions() || mesh->mNumVertices == 0) throw InputError(path, 0, what + " has no vertex positions");
        Piece piece{mesh, p, vertices, {}, static_cast<Eigen::Index>(triangles.size()), 0};
        for (unsigned b = 0; b < mesh->mNumBones; ++b) piece.bones.push_back(boneNode(scene, *mesh->mBones[b], *mesh, path));
        for (unsigned a = 0; a < mesh->mNumAnimMeshes; ++a) {
            const aiAnimMesh* target = mesh->mAnimMeshes[a];
            if (!target->HasPositions() || target->mNumVertices != mesh->mNumVertices)
                throw InputError(path, 0, "morph target " + quoted(target->mName.C_Str()) + " of " + what + " has " +
                                              std::to_string(target->HasPositions() ? target->mNumVertices : 0) + " vertex positions, the mesh " +
                                              std::to_string(mesh->mNumVertices));
        }
        if (vertices + mesh->mNumVertices > std::numeric_limits<int>::max())
            throw InputError(path, 0, "node " + quoted(nameOf(node)) + " has more than " + std::to_string(std::numeric_limits<int>::max()) + " vertices");
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned c = 0; c < 3; ++c)
                if (face.mIndices[c] >= mesh->mNumVertices)
                    throw InputError(path, 0, what + ": face " + std::to_string(f) + " uses vertex " + std::to_string(face.mIndices[c]) +
                                                  " of " + std::to_string(mesh->mNumVertices));
            triangles.emplace_back(static_cast<int>(vertices + face.mIndices[0]), static_cast<int>(vertices + face.mIndices[1]),
                                   static_cast<int>(vertices + face.mIndices[2]));
        }
        vertices += mesh->mNumVertices;
        piece.triangleCount = static_cast<Eigen::Index>(triangles.size()) - piece.firstTriangle;
        pieces.push_back(std::move(piece));
    }
    faces->resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t f = 0; f < triangles.size(); ++f) faces->row(static_cast<Eigen::Index>(f)) = triangles[f].transpose();
    return pieces;
}

// The piece's vertices at the time `animation` is set to, in the scene's root space.
void deform(const Piece& piece, const aiNode* node, const SceneAnimation& animation, Positions* out) {
    const aiMesh& mesh = *piece.mesh;
    const Eigen::Index n = mesh.mNumVertices;
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> p(n, 3);
    for (Eigen::Index v = 0; v < n; ++v) p.row(v) << mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z;
    if (mesh.mNumAnimMeshes > 0) {
        const std::vector<double> weights = animation.morphWeights(node, piece.index, mesh);
        const Positions base = p;
        for (unsigned a = 0; a < mesh.mNumAnimMeshes; ++a) {
            if (weights[a] == 0.0) continue;
            const aiVector3D* target = mesh.mAnimMeshes[a]->mVertices;
            for (Eigen::Index v = 0; v < n; ++v)
                p.row(v) += weights[a] * (Eigen::RowVector3d(target[v].x, target[v].y, target[v].z) - base.row(v));
        }
    }
    if (mesh.mNumBones == 0) {
        const Matrix& m = animation.global(node);
        for (Eigen::Index v = 0; v < n; ++v)
            out->row(piece.firstVertex + v) = (m.topLeftCorner<3, 3>() * p.row(v).transpose() + m.topRightCorner<3, 1>()).transpose();
        return;
    }
    // Linear blend skinning, each vertex's weights normalised; unweighted vertices follow the node.
    std::vector<Matrix> blend(static_cast<size_t>(n), Matrix::Zero());
    std::vector<double> total(static_cast<size_t>(n), 0.0);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const aiBone& bone = *mesh.mBones[b];
        const Matrix m = animation.global(piece.bones[b]) * assimp::toEigen(bone.mOffsetMatrix);
        for (unsigned w = 0; w < bone.mNumWeights; ++w) {
            const aiVertexWeight& vw = bone.mWeights[w];
            if (vw.mVertexId >= mesh.mNumVertices || vw.mWeight == 0.0f) continue;
            blend[vw.mVertexId] += vw.mWeight * m;
            total[vw.mVertexId] += vw.mWeight;
        }
    }
    for (Eigen::Index v = 0; v < n; ++v) {
        const size_t i = static_cast<size_t>(v);
        const Matrix m = total[i] > 0 ? Matrix(blend[i] / total[i]) : animation.global(node);
        out->row(piece.firstVertex + v) = (m.topLeftCorner<3, 3>() * p.row(v).transpose() + m.topRightCorner<3, 1>()).transpose();
    }
}

// What the pieces say about the welded mesh's surface (core/surface.h): texture coordinates of
// the first UV channel, one row per distinct (welded vertex, uv); normal slots, a welded
// vertex's copies whose normals agree (to 0.8 degrees) sharing one; each triangle's material by
// name (Assimp's own default material is none); the split vertices' welded vertex.
Surface sceneSurface(const aiScene& scene, const std::vector<Piece>& pieces, const Triangles& splitFaces, const WeldedFrames& welded,
                     const std::string& path) {
    Surface surface;
    const Eigen::Index M = welded.faces.rows();
    std::vector<const Piece*> pieceOfVertex, pieceOfTriangle;
    for (const Piece& piece : pieces) {
        pieceOfVertex.insert(pieceOfVertex.end(), piece.mesh->mNumVertices, &piece);
        pieceOfTriangle.insert(pieceOfTriangle.end(), static_cast<size_t>(piece.triangleCount), &piece);
    }
    const auto splitVertex = [&](Eigen::Index t, int c) { return splitFaces(welded.keptFaces[static_cast<size_t>(t)], c); };

    const bool anyUv = std::any_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.mesh->HasTextureCoords(0); });
    if (anyUv) {
        std::map<std::tuple<int, double, double>, int> rowOf;
        std::vector<double> uv;
        surface.cornerTexcoords.resize(M, 3);
        for (Eigen::Index t = 0; t < M; ++t)
            for (int c = 0; c < 3; ++c) {
                const int s = splitVertex(t, c);
                const Piece& piece = *pieceOfVertex[static_cast<size_t>(s)];
                if (!piece.mesh->HasTextureCoords(0)) {
                    surface.cornerTexcoords(t, c) = -1;
                    continue;
                }
                const aiVector3D& x = piece.mesh->mTextureCoords[0][s - piece.firstVertex];
                const double u = x.x, v = piece.mesh->mNumUVComponents[0] >= 2 ? x.y : 0.0;
                if (!std::isfinite(u) || !std::isfinite(v))
                    throw InputError(path, 0, "mesh " + quoted(piece.mesh->mName.C_Str()) + ": the texture coordinate of vertex " +
                                                  std::to_string(s - piece.firstVertex) + " is not a finite number");
                const auto key = std::make_tuple(welded.newIndexOf[static_cast<size_t>(s)], u, v);
                auto it = rowOf.find(key);
                if (it == rowOf.end()) {
                    it = rowOf.emplace(key, static_cast<int>(uv.size() / 2)).first;
                    uv.push_back(u);
                    uv.push_back(v);
                }
                surface.cornerTexcoords(t, c) = it->second;
            }
        surface.texcoords.resize(static_cast<Eigen::Index>(uv.size() / 2), 2);
        std::copy(uv.begin(), uv.end(), surface.texcoords.data());
    }

    const bool anyNormal = std::any_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.mesh->HasNormals(); });
    if (anyNormal) {
        // Per welded vertex: its slots so far and their normals (zero: a piece without normals).
        std::vector<std::vector<std::pair<Eigen::Vector3d, int>>> slots(welded.frames[0].rows());
        surface.cornerNormals.resize(M, 3);
        for (Eigen::Index t = 0; t < M; ++t)
            for (int c = 0; c < 3; ++c) {
                const int s = splitVertex(t, c);
                const Piece& piece = *pieceOfVertex[static_cast<size_t>(s)];
                Eigen::Vector3d n = Eigen::Vector3d::Zero();
                if (piece.mesh->HasNormals()) {
                    const aiVector3D& x = piece.mesh->mNormals[s - piece.firstVertex];
                    n = Eigen::Vector3d(x.x, x.y, x.z);
                    const double length = n.norm();
                    n = length > 0 && std::isfinite(length) ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
                }
                auto& candidates = slots[static_cast<size_t>(welded.newIndexOf[static_cast<size_t>(s)])];
                int slot = -1;
                for (const auto& [normal, index] : candidates)
                    if ((normal.isZero() && n.isZero()) || normal.dot(n) >= 0.9999) slot = index;
                if (slot < 0) {
                    slot = surface.normalCount++;
                    candidates.emplace_back(n, slot);
                }
                surface.cornerNormals(t, c) = slot;
            }
    }

    std::vector<std::string> names;
    std::vector<int> materials(static_cast<size_t>(M), -1);
    for (Eigen::Index t = 0; t < M; ++t) {
        const aiMesh& mesh = *pieceOfTriangle[static_cast<size_t>(welded.keptFaces[static_cast<size_t>(t)])]->mesh;
        if (mesh.mMaterialIndex >= scene.mNumMaterials) continue;
        const std::string name = scene.mMaterials[mesh.mMaterialIndex]->GetName().C_Str();
        if (name.empty() || name == AI_DEFAULT_MATERIAL_NAME) continue;
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) it = names.insert(names.end(), name);
        materials[static_cast<size_t>(t)] = static_cast<int>(it - names.begin());
    }
    if (!names.empty()) {
        surface.materials = std::move(names);
        surface.triangleMaterials = std::move(materials);
    }
    surface.sourceVertices = welded.newIndexOf;
    return surface;
}

// The bytes of the file at `path` (for checks before Assimp reads it).
std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the file");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The file at `path`, or with `data` the `size` bytes there (Assimp's memory import; the format
// is the extension of `path`, which then only names them).
const aiScene* readScene(Assimp::Importer& importer, const std::string& path, const ProgressCallback& progress,
                         const void* data = nullptr, size_t size = 0) {
    const std::string extension = lowerCaseExtension(path);
    if (extension == ".dae" || extension == ".fbx" || extension == ".gltf" || extension == ".glb") {
        const std::string file = data ? std::string() : fileBytes(path);
        const std::string_view bytes = data ? std::string_view(static_cast<const char*>(data), size) : std::string_view(file);
        if (extension == ".dae") assimp::checkDae(bytes, path);
        else if (extension == ".fbx") assimp::checkFbx(bytes, path);
        else assimp::checkGltf(bytes, path);
    }
    ProgressBridge bridge(progress, path);
    importer.SetProgressHandler(&bridge);
    // Points and lines are dropped; polygons become triangles; FBX's unit scale is applied.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_GlobalScale | aiProcess_ValidateDataStructure;
    std::string hint = lowerCaseExtension(path);
    if (!hint.empty()) hint.erase(0, 1);  // "glb": Assimp's hint has no dot
    const aiScene* scene = data ? importer.ReadFileFromMemory(data, size, flags, hint.c_str()) : importer.ReadFile(path, flags);
    importer.SetProgressHandler(nullptr);  // the bridge is ours: Assimp must not delete it
    if (bridge.cancelled()) throw Cancelled();
    if (!scene) throw InputError(path, 0, std::string("not a readable scene: ") + importer.GetErrorString());
    // Assimp flags a scene without meshes as incomplete (a skeleton, or geometry it skipped such as
    // a Collada morph controller, which Assimp 5.2 cannot resolve).
    if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mNumMeshes == 0)
        throw InputError(path, 0, "no mesh that Assimp could read (an empty scene, only a skeleton, or geometry it skips, such as "
                                  "a Collada morph controller)");
    return scene;
}

}  // namespace

namespace {

// The animated mesh of a scene Assimp has read (the importer owns it).
MeshSequence sceneAnimation(const aiScene& scene, const std::string& path, const ImportOptions& options, const ProgressCallback& progress) {
    const Choice choice = choose(scene, options, path);
    SceneAnimation animation(scene, choice.animation);
    double rate = 0;
    const std::vector<double> times = frameTimes(animation, *choice.animation, options, path, &rate);

    Triangles faces;
    const std::vector<Piece> pieces = piecesOf(scene, choice.node, path, &faces);
    const Eigen::Index vertexCount = pieces.empty() ? 0 : pieces.back().firstVertex + pieces.back().mesh->mNumVertices;
    std::vector<Positions> frames;
    for (size_t f = 0; f < times.size(); ++f) {
        reportProgress(progress, {"loading", static_cast<int>(f + 1), static_cast<int>(times.size()), 0.0, path});
        animation.setTime(times[f]);
        Positions frame(vertexCount, 3);
        for (const Piece& piece : pieces) deform(piece, choice.node, animation, &frame);
        // Finite positions before anything measures or welds them (a damaged file's vertices, bone
        // matrices or morph targets can be NaN or infinite; they would reach the weld grid's
        // indices), checked as each frame is made: a damaged file with many keys fails at its
        // first bad frame instead of after posing them all (a fuzzed glb: 4.3 s under ASan).
        for (Eigen::Index v = 0; v < frame.rows(); ++v)
            if (!frame.row(v).allFinite())
                throw InputError(path, 0, "frame " + std::to_string(f) + ": vertex " + std::to_string(v) +
                                              " of mesh " + quoted(nameOf(choice.node)) + " has a NaN or infinite coordinate");
        frames.push_back(std::move(frame));
    }
    const double diagonal = (frames[0].colwise().maxCoeff() - frames[0].colwise().minCoeff()).norm();
    WeldedFrames welded = weldCoincidentVertices(faces, frames, std::max(kWeldTolerance * diagonal, 1e-300));
    std::vector<std::string> names;
    const std::string element = path + " (mesh " + quoted(nameOf(choice.node)) + ", animation " + quoted(nameOf(choice.animation)) + ")";
    for (size_t f = 0; f < times.size(); ++f) names.push_back(element + " frame " + std::to_string(f));
    Surface surface = sceneSurface(scene, pieces, faces, welded, path);
    MeshSequence sequence = makeSequence(std::move(welded.faces), std::move(welded.frames), std::move(names));
    sequence.framesPerSecond = rate;
    sequence.surface = std::move(surface);
    return sequence;
}

}  // namespace

MeshSequence loadAssimpAnimation(const std::string& path, const ImportOptions& options, const ProgressCallback& progress) {
    reportProgress(progress, {"loading", 0, 0, 0.0, path});
    Assimp::Importer importer;
    return sceneAnimation(*readScene(importer, path, progress), path, options, progress);
}

MeshSequence loadAssimpAnimationFromMemory(const void* data, size_t size, const std::string& name, const ImportOptions& options,
                                           const ProgressCallback& progress) {
    reportProgress(progress, {"loading", 0, 0, 0.0, name});
    if (!data || size == 0) throw InputError(name, 0, "empty file");
    Assimp::Importer importer;
    return sceneAnimation(*readScene(importer, name, progress, data, size), name, options, progress);
}

Importer assimpImporter() {
    Importer importer;
    importer.name = "FBX, glTF or Collada scene";
    importer.extensions = {".fbx", ".gltf", ".glb", ".dae"};
    importer.readsScenes = true;
    importer.canRead = [](const std::string&) { return true; };  // by extension: Assimp names what is wrong
    importer.read = [](const std::string& path, const ImportOptions& options, const ProgressCallback& progress) {
        return loadAssimpAnimation(path, options, progress);
    };
    return importer;
}

}  // namespace sdg
