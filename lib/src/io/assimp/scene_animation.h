#pragma once
// Internal to the Assimp importer (io/assimp_importer.h): an Assimp scene's node hierarchy and
// morph weights at any time of one of its animations.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include <assimp/scene.h>

namespace sdg::assimp {

using Matrix = Eigen::Matrix4d;

class SceneAnimation {
public:
    // `animation` may be null: the scene at rest (every node at its own transform).
    SceneAnimation(const aiScene& scene, const aiAnimation* animation);

    // The animation's key times in seconds, sorted, each once.
    const std::vector<double>& keyTimes() const { return keyTimes_; }
    // Whether some key time of the animation was NaN or infinite (left out of keyTimes()).
    bool hasNonFiniteKeys() const { return nonFiniteKeys_; }
    // Seconds per tick of the animation's key times.
    double secondsPerTick() const { return secondsPerTick_; }

    // Poses every node at `seconds` (clamped to the keys).
    void setTime(double seconds);
    // The node's transform to the scene's root space at the time set (root's transform included).
    const Matrix& global(const aiNode* node) const;
    // The morph-target weights of mesh piece `piece` of `node` at the time set, one per anim
    // mesh of `mesh` (0 where no channel animates them).
    std::vector<double> morphWeights(const aiNode* node, unsigned piece, const aiMesh& mesh) const;

    // Whether a key of the animation changes the node's global transform over time (a channel
    // of the node or of an ancestor whose keys are not all equal).
    bool moves(const aiNode* node) const;
    // Whether a channel changes the morph weights of piece `piece` of `node` over time.
    bool morphs(const aiNode* node, unsigned piece) const;

private:
    void pose(const aiNode* node, const Matrix& parent);
    std::vector<const aiMeshMorphAnim*> morphChannelsOf(const aiNode* node, unsigned piece) const;

    const aiScene& scene_;
    const aiAnimation* animation_;
    double secondsPerTick_ = 1.0;
    double ticks_ = 0.0;
    bool nonFiniteKeys_ = false;
    std::vector<double> keyTimes_;
    std::map<const aiNode*, const aiNodeAnim*> channels_;
    std::map<const aiNode*, Matrix> globals_;
};

// The Assimp matrix (row-major, column vectors) as an Eigen one.
Matrix toEigen(const aiMatrix4x4& m);

}  // namespace sdg::assimp
