#include "sparsedg/pose_model.h"

#include <Eigen/Cholesky>
#include <mutex>
#include <optional>

#include "sparsedg/deformation_gradient.h"
#include "sparsedg/errors.h"
#include "sparsedg/pose_reconstructor.h"
#include "sparsedg/rotation_lifting.h"

namespace sdg {

struct PoseModel::Impl {
    const Decomposition& d;
    std::optional<PoseReconstructor> reconstructor;  // deformation gradients only
    std::optional<RotationLifting> lifting;          // for unseen frames, when the training was lifted
    // Incremental evaluation: the last weights and their features.
    mutable std::mutex mutex;
    mutable Eigen::VectorXd lastWeights;
    mutable Eigen::RowVectorXd lastFeatures;

    explicit Impl(const Decomposition& decomposition) : d(decomposition) {
        if (d.method() == Method::DeformationGradient) {
            reconstructor.emplace(d.reference, d.faces);
            if (d.rotationsLifted) lifting.emplace(d.faces);
        }
    }

    Eigen::RowVectorXd features(const Eigen::VectorXd& w) const {
        const Eigen::MatrixXd& C = d.solver.components;
        if (w.size() != C.rows())
            throw ParameterError("expected " + std::to_string(C.rows()) + " weights, got " + std::to_string(w.size()));
        std::lock_guard<std::mutex> lock(mutex);
        if (lastWeights.size() == w.size()) {
            // Only the components whose weight changed: a slider drag costs one component.
            const Eigen::VectorXd delta = w - lastWeights;
            const int changed = static_cast<int>((delta.array() != 0).count());
            if (changed * 4 < w.size()) {
                for (int k = 0; k < w.size(); ++k)
                    if (delta(k) != 0) lastFeatures.noalias() += delta(k) * C.row(k);
                lastWeights = w;
                return lastFeatures;
            }
        }
        lastFeatures.noalias() = w.transpose() * C;
        lastWeights = w;
        return lastFeatures;
    }
};

PoseModel::PoseModel(const Decomposition& decomposition) : impl_(std::make_unique<Impl>(decomposition)) {}
PoseModel::~PoseModel() = default;
PoseModel::PoseModel(PoseModel&&) noexcept = default;
PoseModel& PoseModel::operator=(PoseModel&&) noexcept = default;

const Decomposition& PoseModel::decomposition() const { return impl_->d; }

Eigen::RowVectorXd PoseModel::features(const Eigen::VectorXd& weights) const { return impl_->features(weights); }

Positions PoseModel::poseNormalised(const Eigen::VectorXd& weights, const Positions* target) const {
    const Decomposition& d = impl_->d;
    const Eigen::RowVectorXd q = features(weights);
    if (d.method() == Method::Vertex) {
        Positions p = d.reference + Eigen::Map<const Positions>(q.data(), d.reference.rows(), 3);
        if (target) {
            const Eigen::RowVector3d shift = target->colwise().mean() - p.colwise().mean();
            p.rowwise() += shift;
        }
        return p;
    }
    const Features f = Eigen::Map<const Features>(q.data(), d.faces.rows(), 9);
    return impl_->reconstructor->fromFeatures(f, target ? *target : d.reference, d.settings.stretch);
}

Positions PoseModel::pose(const Eigen::VectorXd& weights) const {
    return impl_->d.normalization.toInput(poseNormalised(weights));
}

Positions PoseModel::frame(int f) const {
    const Decomposition& d = impl_->d;
    if (f < 0 || f >= d.frameCount())
        throw ParameterError("frame " + std::to_string(f) + " is out of range (0.." + std::to_string(d.frameCount() - 1) + ")");
    const Positions aligned = d.normalization.toInput(poseNormalised(d.solver.weights.row(f).transpose()));
    // With global motion the frame goes back to where it was in the input.
    return d.globalMotion && !d.frameMotions.empty() ? d.frameMotions.at(f).applyInverse(aligned) : aligned;
}

Eigen::RowVectorXd PoseModel::featuresOfFrame(const Positions& frame) const {
    const Decomposition& d = impl_->d;
    if (frame.rows() != d.reference.rows())
        throw InputError("the frame has " + std::to_string(frame.rows()) + " vertices, the decomposition " +
                         std::to_string(d.reference.rows()));
    if (d.method() == Method::Vertex) {
        const Positions disp = frame - d.reference;
        return Eigen::Map<const Eigen::RowVectorXd>(disp.data(), disp.size());
    }
    const Features q = impl_->reconstructor->gradientOperator().features(frame, d.settings.stretch);
    Eigen::RowVectorXd row = Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
    if (impl_->lifting) impl_->lifting->liftFrame(row, nullptr);
    return row;
}

Eigen::VectorXd PoseModel::fitWeights(const Positions& frame, double ridge) const {
    const Decomposition& d = impl_->d;
    const double s = d.solver.dataScale;
    const Eigen::MatrixXd Cs = d.solver.components * s;  // the solver's scaled space
    const Eigen::RowVectorXd x = featuresOfFrame(frame) * s;
    Eigen::MatrixXd G = Cs * Cs.transpose();
    G.diagonal().array() += ridge;
    return G.ldlt().solve(Cs * x.transpose());
}

}  // namespace sdg
