#include "scene_animation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sdg::assimp {

namespace {

Eigen::Vector3d toEigen(const aiVector3D& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond toEigen(const aiQuaternion& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized(); }

// The key pair around `ticks` and the blend between them (clamped at the ends).
template <typename Key>
void bracket(const Key* keys, unsigned count, double ticks, unsigned* a, unsigned* b, double* s) {
    const Key* end = keys + count;
    const Key* after = std::upper_bound(keys, end, ticks, [](double t, const Key& k) { return t < k.mTime; });
    if (after == keys) {
        *a = *b = 0;
        *s = 0;
    } else if (after == end) {
        *a = *b = count - 1;
        *s = 0;
    } else {
        *b = static_cast<unsigned>(after - keys);
        *a = *b - 1;
        const double span = keys[*b].mTime - keys[*a].mTime;
        *s = span > 0 ? (ticks - keys[*a].mTime) / span : 0.0;
    }
}

Eigen::Vector3d vectorAt(const aiVectorKey* keys, unsigned count, double ticks, const Eigen::Vector3d& fallback) {
    if (count == 0) return fallback;
    unsigned a, b;
    double s;
    bracket(keys, count, ticks, &a, &b, &s);
    return (1 - s) * toEigen(keys[a].mValue) + s * toEigen(keys[b].mValue);
}

Eigen::Quaterniond rotationAt(const aiQuatKey* keys, unsigned count, double ticks, const Eigen::Quaterniond& fallback) {
    if (count == 0) return fallback;
    unsigned a, b;
    double s;
    bracket(keys, count, ticks, &a, &b, &s);
    return toEigen(keys[a].mValue).slerp(s, toEigen(keys[b].mValue));
}

template <typename Key>
bool allEqual(const Key* keys, unsigned count) {
    for (unsigned i = 1; i < count; ++i)
        if (!(keys[i].mValue == keys[0].mValue)) return false;
    return true;
}

bool isConstant(const aiNodeAnim& c) {
    return allEqual(c.mPositionKeys, c.mNumPositionKeys) && allEqual(c.mRotationKeys, c.mNumRotationKeys) &&
           allEqual(c.mScalingKeys, c.mNumScalingKeys);
}

bool isConstant(const aiMeshMorphAnim& c) {
    for (unsigned k = 1; k < c.mNumKeys; ++k) {
        const aiMeshMorphKey &a = c.mKeys[0], &b = c.mKeys[k];
        if (a.mNumValuesAndWeights != b.mNumValuesAndWeights) return false;
        for (unsigned i = 0; i < a.mNumValuesAndWeights; ++i)
            if (a.mValues[i] != b.mValues[i] || a.mWeights[i] != b.mWeights[i]) return false;
    }
    return true;
}

// The weights of one morph key, one per anim mesh.
std::vector<double> keyWeights(const aiMeshMorphKey& key, unsigned targets) {
    std::vector<double> w(targets, 0.0);
    for (unsigned i = 0; i < key.mNumValuesAndWeights; ++i)
        if (key.mValues[i] < targets) w[key.mValues[i]] = key.mWeights[i];
    return w;
}

}  // namespace

Matrix toEigen(const aiMatrix4x4& m) {
    Matrix out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out(r, c) = m[static_cast<unsigned>(r)][c];
    return out;
}

SceneAnimation::SceneAnimation(const aiScene& scene, const aiAnimation* animation) : scene_(scene), animation_(animation) {
    if (animation) {
        // Assimp's own fallback for files that do not say: 25 ticks per second.
        const double ticksPerSecond = animation->mTicksPerSecond;
        secondsPerTick_ = 1.0 / (ticksPerSecond > 0 && std::isfinite(ticksPerSecond) ? ticksPerSecond : 25.0);
        std::vector<double> ticks;
        for (unsigned c = 0; c < animation->mNumChannels; ++c) {
            const aiNodeAnim* channel = animation->mChannels[c];
            if (const aiNode* node = scene.mRootNode->FindNode(channel->mNodeName)) channels_[node] = channel;
            for (unsigned k = 0; k < channel->mNumPositionKeys; ++k) ticks.push_back(channel->mPositionKeys[k].mTime);
            for (unsigned k = 0; k < channel->mNumRotationKeys; ++k) ticks.push_back(channel->mRotationKeys[k].mTime);
            for (unsigned k = 0; k < channel->mNumScalingKeys; ++k) ticks.push_back(channel->mScalingKeys[k].mTime);
        }
        for (unsigned c = 0; c < animation->mNumMorphMeshChannels; ++c)
            for (unsigned k = 0; k < animation->mMorphMeshChannels[c]->mNumKeys; ++k)
                ticks.push_back(animation->mMorphMeshChannels[c]->mKeys[k].mTime);
        // A damaged file's key times can be NaN, which std::sort cannot order: non-finite times
        // are left out here (the importer refuses an animation with any, keyTimes() keeps one).
        const size_t total = ticks.size();
        ticks.erase(std::remove_if(ticks.begin(), ticks.end(), [](double t) { return !std::isfinite(t); }), ticks.end());
        nonFiniteKeys_ = ticks.size() != total;
        std::sort(ticks.begin(), ticks.end());
        for (double t : ticks) {
            const double seconds = t * secondsPerTick_;
            if (keyTimes_.empty() || seconds - keyTimes_.back() > 1e-9) keyTimes_.push_back(seconds);
        }
    }
    setTime(keyTimes_.empty() ? 0.0 : keyTimes_.front());
}

void SceneAnimation::setTime(double seconds) {
    ticks_ = seconds / secondsPerTick_;
    globals_.clear();
    pose(scene_.mRootNode, Matrix::Identity());
}

void SceneAnimation::pose(const aiNode* node, const Matrix& parent) {
    Matrix local = toEigen(node->mTransformation);
    const auto it = channels_.find(node);
    if (it != channels_.end()) {
        // A channel replaces the node's transform; a component without keys keeps the node's.
        aiVector3D scaling, position;
        aiQuaternion rotation;
        node->mTransformation.Decompose(scaling, rotation, position);
        const aiNodeAnim& c = *it->second;
        const Eigen::Vector3d t = vectorAt(c.mPositionKeys, c.mNumPositionKeys, ticks_, toEigen(position));
        const Eigen::Quaterniond r = rotationAt(c.mRotationKeys, c.mNumRotationKeys, ticks_, toEigen(rotation));
        const Eigen::Vector3d s = vectorAt(c.mScalingKeys, c.mNumScalingKeys, ticks_, toEigen(scaling));
        local.setIdentity();
        local.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
        local.topRightCorner<3, 1>() = t;
    }
    const Matrix global = parent * local;
    globals_[node] = global;
    for (unsigned i = 0; i < node->mNumChildren; ++i) pose(node->mChildren[i], global);
}

const Matrix& SceneAnimation::global(const aiNode* node) const { return globals_.at(node); }

bool SceneAnimation::moves(const aiNode* node) const {
    for (; node; node = node->mParent) {
        const auto it = channels_.find(node);
        if (it != channels_.end() && !isConstant(*it->second)) return true;
    }
    return false;
}

// Morph channels name their target: glTF by the node, FBX by the mesh piece as "NAME*INDEX".
std::vector<const aiMeshMorphAnim*> SceneAnimation::morphChannelsOf(const aiNode* node, unsigned piece) const {
    std::vector<const aiMeshMorphAnim*> found;
    if (!animation_) return found;
    const std::string nodeName = node->mName.C_Str();
    const std::string pieceName = scene_.mMeshes[node->mMeshes[piece]]->mName.C_Str();
    for (unsigned c = 0; c < animation_->mNumMorphMeshChannels; ++c) {
        const aiMeshMorphAnim* channel = animation_->mMorphMeshChannels[c];
        std::string name = channel->mName.C_Str();
        const size_t star = name.rfind('*');
        if (star != std::string::npos && star + 1 < name.size() &&
            std::all_of(name.begin() + static_cast<long>(star) + 1, name.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
            name.resize(star);
        }
        if (name == nodeName || name == pieceName) found.push_back(channel);
    }
    return found;
}

std::vector<double> SceneAnimation::morphWeights(const aiNode* node, unsigned piece, const aiMesh& mesh) const {
    std::vector<double> weights(mesh.mNumAnimMeshes, 0.0);
    for (const aiMeshMorphAnim* channel : morphChannelsOf(node, piece)) {
        if (channel->mNumKeys == 0) continue;
        unsigned a, b;
        double s;
        bracket(channel->mKeys, channel->mNumKeys, ticks_, &a, &b, &s);
        const std::vector<double> wa = keyWeights(channel->mKeys[a], mesh.mNumAnimMeshes),
                                  wb = keyWeights(channel->mKeys[b], mesh.mNumAnimMeshes);
        for (unsigned i = 0; i < mesh.mNumAnimMeshes; ++i) weights[i] = (1 - s) * wa[i] + s * wb[i];
    }
    return weights;
}

bool SceneAnimation::morphs(const aiNode* node, unsigned piece) const {
    for (const aiMeshMorphAnim* channel : morphChannelsOf(node, piece))
        if (!isConstant(*channel)) return true;
    return false;
}

}  // namespace sdg::assimp
