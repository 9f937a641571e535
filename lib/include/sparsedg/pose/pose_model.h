#pragma once
// Poses from a decomposition: weights -> mesh. Factors the reconstruction once; a pose after a
// change of a few weights costs only those components (the weight sliders of the studio).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pose/pose_placement.h"

namespace sdg {

class PoseReconstructor;

// One component's non-zero blocks: the elements (ascending) where any of its blockSize numbers
// is non-zero, and those numbers, blockSize per element in the order of `elements`.
struct ComponentSupport {
    std::vector<int> elements;
    std::vector<double> values;
};

class PoseModel {
public:
    explicit PoseModel(const Decomposition& decomposition);  // keeps a reference: keep it alive
    // A model of another decomposition of the same mesh (reference and faces) and method, which
    // shares `sameMesh`'s factored reconstruction instead of factoring it again (local edits:
    // fit/local_editor.h). ParameterError when the mesh differs.
    PoseModel(const Decomposition& decomposition, const PoseModel& sameMesh);
    // The same, with the K components given by their supports instead of
    // `mesh.solution.components`, which is not read (it may be empty): a masked model (local
    // edits) is made without a dense K x (blockSize * elements) matrix. `mesh` gives the
    // reference, faces, settings and normalisation; K = mesh.componentCount(). ParameterError
    // when the mesh differs, K does not match, or an element is out of range or order, or a
    // block is missing or all zero.
    PoseModel(const Decomposition& mesh, const PoseModel& sameMesh, std::vector<ComponentSupport> supports);
    ~PoseModel();
    PoseModel(PoseModel&&) noexcept;
    PoseModel& operator=(PoseModel&&) noexcept;

    // Pose for K weights in input units, reference placement: for deformation gradients the
    // regions the weights leave undeformed stay where they are in frame 0 (pose_placement.h).
    // The undeformed triangles are stiff in the solve (stiffened_reconstruction.h): about five
    // times the cost of previewPose.
    Positions pose(const Eigen::VectorXd& weights) const;
    // The same placement on the plain least-squares solve: for interaction (a slider or a handle
    // being dragged), where the pose must follow at 30 frames per second or more; show pose()
    // when the interaction ends. Differs from pose() only where a blend is not integrable.
    // WeightFit fits this pose (its Jacobian is the plain solve's).
    Positions previewPose(const Eigen::VectorXd& weights) const;
    Positions previewPoseNormalised(const Eigen::VectorXd& weights) const;
    // The same in the decomposition's (normalised, aligned) space. With a centroid target (same
    // space), each connected component is translated to the target's centroid instead
    // (reproducing a frame: docs/method.md 7, 8).
    Positions poseNormalised(const Eigen::VectorXd& weights, const Positions* centroidTarget = nullptr) const;
    // The edited pose's placement rule and stiffness (pose_placement.h).
    const PosePlacement& placement() const;

    // Per-element features (F = 1 row of X, unscaled) of a pose from weights.
    Eigen::RowVectorXd features(const Eigen::VectorXd& weights) const;
    // The same summed from zero over the components' supports in component order: the same bits
    // whatever was posed before (features() adds the changes to the last pose's), and reading only
    // the supports, not all of C. ParameterError for a wrong weight count.
    Eigen::RowVectorXd featuresFromZero(const Eigen::VectorXd& weights) const;
    // Features of a frame given in the decomposition's space (vertex displacement or q).
    Eigen::RowVectorXd featuresOfFrame(const Positions& frameNormalised) const;
    // Weights of an unseen frame (decomposition space): unconstrained ridge least squares in the
    // solver's scaled feature space (docs/method.md 8).
    Eigen::VectorXd fitWeights(const Positions& frameNormalised, double ridge = 1e-5) const;

    const Decomposition& decomposition() const;
    // The components' non-zero blocks (one entry per component, in order).
    const std::vector<ComponentSupport>& supports() const;
    // The prefactored reconstruction (deformation gradients; null for vertex SPLOCS).
    const PoseReconstructor* reconstructor() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
