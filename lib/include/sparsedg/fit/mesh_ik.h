#pragma once
// Mesh-based inverse kinematics (Sumner, Zwicker, Gotsman & Popovic 2005) in the space of a
// decomposition's components: the pose that puts handle vertices exactly on their targets and
// whose deformation gradients come as close as they can to a blend of the components.
//
// Unknowns: the vertex positions x, the weights w and a rotation R of the whole blend. Objective
//     (1/A) sum_f A_f |(grad_f x - R J_f(w)) P_f|_F^2  +  prior (w - m)^T S^-1 (w - m)
// subject to x_h = target_h for every handle h (hard constraints). J_f(w) is the blend's gradient
// of triangle f: exp(u) P(p) of q_f = sum_k w_k c_f^k for deformation gradients, the gradient of
// reference + sum_k w_k c^k for vertex SPLOCS (linear); P_f = I - n_f n_f^T keeps the tangent part
// (the only part a mesh's gradient has). m and S are the mean and covariance of the training
// frames' weights (a Gaussian prior: the weights vary as they varied together in the data).
//
// For given w and R, x is the prefactored reconstruction (geometry/pose_reconstructor.h) with the
// handles added as constraints: x = y + d, y the plain solve of R J(w), d the carry of the
// handles' misfit g = target - y_h (d = g at the handles; one adjoint solve per handle, made once
// per handle set). Since y's residual is orthogonal to every mesh gradient, the objective splits
// into y's gradient misfit and the carry's energy d^T L d / A = g^T S g / A (the Dirichlet
// energy; a biharmonic carry is an option). The pose is not confined to the components' span:
// what the blend does not reach is carried smoothly over the whole surface (no falloff, no
// bulge), and the handles land exactly. w (and R) are fitted by Levenberg-Marquardt with x
// eliminated (variable projection: the Gauss-Newton matrix of y's misfit is D^T A D - B^T L^-1 B,
// D the blend's derivative, B the right-hand sides it makes). Starts: the prior's mean and the
// training frames whose handle vertices fit the targets best (after a rigid fit), a few
// iterations each; the lowest objective goes on (ties to the earlier candidate). Every sum is in
// fixed chunks: the same bits at any thread count.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

class PoseModel;

// How the handles' misfit (what the blend's own pose leaves between the handles and their
// targets) is carried over the surface: harmonically (MeshIK's own: x free, the Dirichlet energy;
// no vertex moves farther than the handles where the cotangent weights are positive) or
// biharmonically (L M^-1 L: smoother, C1 at the handles, overshoots a little). Measured on the
// marker measure (docs/method.md section 9): harmonic at weight 1 without reach is the default.
enum class MeshIkCarry { Harmonic, Biharmonic };

struct MeshIkOptions {
    MeshIkCarry carry = MeshIkCarry::Harmonic;
    // The carry's energy weight (Harmonic at 1 is MeshIK's objective exactly; the biharmonic carry
    // measured best at about 1e-3 with reachWeight 30).
    double carryWeight = 1.0;
    // The weights' reach: reachWeight |y_h - target|^2 / n (normalised units, each component's
    // mean removed), y the blend's own pose: the components take the handles as far as they can
    // before the carry does the rest. 0: the carry's energy alone (MeshIK).
    double reachWeight = 0.0;
    // The prior's weight (per unit of squared Mahalanobis distance, over K).
    double prior = 1e-4;
    // The prior's centre: the rest (w = 0, the second moments of the training weights about it)
    // or the training weights' mean (their covariance).
    bool priorAtRest = false;
    // The whole blend's rotation R is fitted too (needs 3 handles or more; fewer: R = I). Off by
    // default: handles are in the reference placement (a drag, markers of a frame laid rigidly
    // onto the reference), where the rotation only trades off against components that turn large
    // parts (on the marker measure with the biharmonic carry, 12 markers: cloth-figure 1.01%
    // free against 0.78% fixed; dembones-bone, 4 markers, 0.99% against 0.54%). The translation
    // is always free: the handles set it.
    bool freeRotation = false;
    // With freeRotation: R is fitted with the weights (true), or stays each start's rotation, the
    // one that takes the start's own handles onto the targets (Kabsch).
    bool refineRotation = true;
    // Candidate starts: the prior's mean, then the training frames whose handles fit best.
    int starts = 3;
    int maxIterations = 40;      // Gauss-Newton linearisations per start
    double tolerance = 1e-6;     // stop when an accepted step lowers the objective by less, relative
};

struct MeshIkResult {
    Eigen::VectorXd weights;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R (normalised space = input's orientation)
    Positions pose;              // input units, the targets' placement (the handles exactly on them)
    double objective = 0;        // data + prior at the result
    double dataTerm = 0;         // the gradient misfit (mean squared, area-weighted)
    int iterations = 0;          // linearisations, over all starts
    int start = -1;              // the winning start: -1 the prior's mean, else a training frame
    double worstHandleDistance = 0;  // input units (0 up to rounding: the constraints are hard)
};

class MeshIk {
public:
    explicit MeshIk(const PoseModel& model);  // keeps a reference: keep the model alive
    ~MeshIk();
    MeshIk(MeshIk&&) noexcept;
    MeshIk& operator=(MeshIk&&) noexcept;

    // The handle vertices (0-based, distinct): one adjoint solve each. InputError for a vertex out
    // of range or repeated, or none.
    void setHandles(const std::vector<int>& vertices, MeshIkCarry carry = MeshIkCarry::Harmonic);
    // The handles' targets (one row per handle, input units): the candidates' starts, each fitted.
    // `progress` hears of every linearisation (stage "mesh IK", step counting them over all starts,
    // total 0: unknown) and cancels by returning false (sdg::Cancelled); the result does not
    // depend on it.
    MeshIkResult solve(const Positions& targets, const MeshIkOptions& options = {}, const ProgressCallback& progress = {}) const;
    // From one start (weights, rotation).
    MeshIkResult solveFrom(const Positions& targets, const Eigen::VectorXd& weights, const Eigen::Matrix3d& rotation,
                           const MeshIkOptions& options = {}, const ProgressCallback& progress = {}) const;
    // The objective at (w, R) with x solved, for the current handles.
    double objective(const Positions& targets, const Eigen::VectorXd& weights, const Eigen::Matrix3d& rotation,
                     const MeshIkOptions& options = {}) const;

    const Eigen::VectorXd& priorMean() const;
    const Eigen::MatrixXd& priorPrecision() const;  // S^-1 (K x K), S with a small ridge

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// `sparsedg fit --handles`' default: MeshIk with `options`; `start` (optional) replaces the
// candidate starts. targets.normalised must be false; targets.weights are ignored. `progress` as
// MeshIk::solve's.
HandleFit fitHandlesMeshIk(const PoseModel& model, const VertexTargets& targets, const MeshIkOptions& options = {},
                           const Eigen::VectorXd* start = nullptr, const ProgressCallback& progress = {});

}  // namespace sdg
