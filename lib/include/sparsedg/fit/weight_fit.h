#pragma once
// Weights from vertex targets: the weights whose pose best places chosen vertices at given
// positions (direct manipulation with handles; a whole unseen frame measured in vertex space).
// Vertex SPLOCS poses are linear in the weights (one bounded least-squares solve); deformation-
// gradient poses are not, and are fitted by Levenberg-Marquardt through the prefactored
// reconstruction with an analytic Jacobian (docs/method.md sections 4 and 7). Set the targets
// once (for few targets this costs one Laplacian solve per target), then solve many times.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/fit/handle_defaults.h"

namespace sdg {

class PoseModel;

// Where the pose sits while it is compared with the targets.
enum class FitPlacement {
    // As PoseModel::pose, the studio's edited pose: deformation-gradient poses with their
    // undeformed regions in place (pose_placement.h; the anchor weights' derivative is in the
    // Jacobian), vertex poses as reference + displacement.
    Reference,
    // Translated to fit the targets best: per connected component for deformation gradients, as a
    // whole for vertex SPLOCS (what PoseModel::poseNormalised does with a centroid target, so a
    // whole-frame fit minimises the error evaluate measures). A component without targets keeps
    // the reference placement.
    FreeTranslation,
};

// How the deformation-gradient Jacobian is formed: forward = one Laplacian solve per component
// and iteration (whole frames); adjoint = one solve per target vertex when the targets are set,
// none per iteration (a few handles). Automatic picks adjoint for fewer target vertices than K.
enum class JacobianMode { Automatic, Forward, Adjoint };

struct VertexTargets {
    std::vector<int> vertices;  // 0-based, distinct
    Positions positions;        // one row per target vertex
    Eigen::VectorXd weights;    // one per target, >= 0; empty = all 1
    // false: input units in the reference placement (what PoseModel::pose returns); true: the
    // decomposition's normalised space (what PoseModel::poseNormalised returns).
    bool normalised = false;
};

struct WeightFitOptions {
    // The objective is sum_t a_t |x_t(w) - target_t|^2 in normalised units (longest side of the
    // bounding box 1) + mu |w - w0|^2 + stillness (w - w0)^T M (w - w0), w0 the start.
    double mu = 0;
    // M (WeightFit::stillnessMetric) measures how much a change of the weights deforms the mesh
    // away from the targets: the change of each element's features (deformation gradients' q per
    // triangle, vertex SPLOCS' edge vectors) weighted by the element's area and by g, the fourth power
    // of its distance from the nearest target vertex (free near the handles, stiff far away). The stillness term asks for the change of weights
    // that moves the targets with the least deformation away from them ("move these points, leave
    // what I did not touch"): among the many weight changes that reach a few handles it picks
    // local ones, where |w - w0|^2 alone picks broad components whose large weights cancel at the
    // handles and not elsewhere. A part carried along rigidly costs nothing (it does not deform).
    double stillness = 0;
    // With stillness: when a target ends farther than this from its place (normalised units), the
    // fit goes on with a quarter of the stillness from where it ended, until every target is
    // within it (the stillest pose that reaches them), or until relaxing no longer brings them
    // closer by a tenth (out of reach: the stiffer pose stays). 0: one pass at `stillness`.
    double reach = 0;
    int reachStages = 12;  // relaxations at most (a drag update: 1, carrying the stillness on)
    // The weights w0 the penalties measure the change from; empty: the start. (A drag's updates
    // start from the last update's weights and measure from the weights before the gesture.)
    Eigen::VectorXd anchor;
    Eigen::VectorXd lower, upper;  // per weight; empty = unbounded (entries may be +-infinity)
    int maxIterations = 50;
    double tolerance = 1e-12;  // stop when an accepted step lowers the objective by less, relative
    // Interactive drags: after a step the Jacobian gets a rank-one (Broyden) update instead of a
    // new evaluation. When a step fails, the failed trial's positions give the Jacobian one more
    // rank-one (secant) correction and the step is formed again; the exact Jacobian is computed
    // only when that one fails too (once per solve; in a one-iteration solve's relaxation stage,
    // a drag update's, not at all: the stage ends there and is dropped), and at the start of the
    // next solve when the last accepted step lowered the objective by less than a quarter of
    // what its model predicted. Each step then costs the decode of the trial pose only. (Not for
    // whole frames: those use the exact Jacobian.)
    bool rankOneUpdates = false;
};

// What a fit to a few handles uses (`sparsedg fit --handles`, the studio's drag tool, evaluate's
// drag measure): the stillness term from kHandleStillness, relaxed until the handles are within
// kHandleReach (fit/handle_defaults.h); no pull towards the start otherwise.
WeightFitOptions handleFitOptions();

// What a whole unseen frame's fit uses where it is measured (evaluate's held-out frames, the
// validation frames of the lambda choice): at most 30 Gauss-Newton iterations, relative tolerance
// 1e-6 (it converges linearly on large residuals; E_rms is printed to 4 digits).
WeightFitOptions wholeFrameFitOptions();

struct WeightFitResult {
    Eigen::VectorXd weights;
    double startObjective = 0;  // at the start (clamped into the bounds)
    double objective = 0;       // never above startObjective
    int iterations = 0;         // exact Jacobian evaluations
    int rejectedSteps = 0;      // trial steps that did not lower the objective
    double stillness = 0;       // the stillness the fit ended with (below the options' after relaxing)
    double worstTargetDistance = 0;  // the largest target distance at `weights` (normalised units, as placed)
};

class WeightFit {
public:
    explicit WeightFit(const PoseModel& model);  // keeps a reference: keep the model alive
    ~WeightFit();
    WeightFit(WeightFit&&) noexcept;
    WeightFit& operator=(WeightFit&&) noexcept;

    // Throws InputError for an unknown or repeated vertex, a row count or weight that does not fit.
    void setTargets(const VertexTargets& targets, FitPlacement placement = FitPlacement::Reference,
                    JacobianMode mode = JacobianMode::Automatic);
    // All vertices of a frame in the decomposition's space, free translation: evaluate's fit.
    void setWholeFrame(const Positions& frameNormalised);

    WeightFitResult solve(const Eigen::VectorXd& start, const WeightFitOptions& options = {}) const;

    // The target vertices' positions at w (n x 3, normalised units, Reference placement) and,
    // when asked, their Jacobian (3n x K, row 3 t + axis).
    Positions targetPositions(const Eigen::VectorXd& weights, Eigen::MatrixXd* jacobian = nullptr) const;
    // The objective of `options` at w, with w0 = start.
    double objective(const Eigen::VectorXd& weights, const Eigen::VectorXd& start, const WeightFitOptions& options) const;
    // M of the stillness term for the current targets (K x K, symmetric positive semi-definite):
    // (1/A) sum_i a_i g_i c_i^T c_i over the triangles (c_i the 9 x K features of triangle i per
    // unit weight, a_i its area, A the total, g_i the fourth power of its centroid's distance to
    // the nearest target at rest, normalised units) for deformation gradients; (1/E) sum over the edges of
    // g_e |change of the edge vector|^2 for vertex SPLOCS. Formed when first needed after the
    // target vertices changed (a pass over the triangles, no solve).
    const Eigen::MatrixXd& stillnessMetric() const;
    // The pose of w in input units, Reference placement: PoseModel::pose.
    Positions pose(const Eigen::VectorXd& weights) const;
    // PoseModel::previewPose (shown while a handle is dragged); for deformation gradients it
    // reuses the gradients of the last solve's result when w is that result.
    Positions previewPose(const Eigen::VectorXd& weights) const;
    // PoseModel::featuresFromZero, bit for bit; for deformation gradients a copy of the last
    // evaluation's when it was at w (after a solve, usually its result).
    Eigen::RowVectorXd features(const Eigen::VectorXd& weights) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
