#include "sparsedg/fit/weight_fit.h"

#include "weight_fit_impl.h"

namespace sdg {

WeightFit::WeightFit(const PoseModel& model) : impl_(std::make_unique<Impl>(model)) {}
WeightFit::~WeightFit() = default;
WeightFit::WeightFit(WeightFit&&) noexcept = default;
WeightFit& WeightFit::operator=(WeightFit&&) noexcept = default;

void WeightFit::setTargets(const VertexTargets& targets, FitPlacement placement, JacobianMode mode) {
    impl_->setTargets(targets, placement, mode);
}

void WeightFit::setWholeFrame(const Positions& frame) {
    const int V = static_cast<int>(impl_->d.reference.rows());
    if (frame.rows() != V)
        throw InputError("the frame has " + std::to_string(frame.rows()) + " vertices, the decomposition " + std::to_string(V));
    VertexTargets t;
    t.vertices.resize(V);
    for (int v = 0; v < V; ++v) t.vertices[v] = v;
    t.positions = frame;
    t.normalised = true;
    impl_->setTargets(t, FitPlacement::FreeTranslation, JacobianMode::Forward);
}

WeightFitResult WeightFit::solve(const Eigen::VectorXd& start, const WeightFitOptions& options) const {
    return impl_->solve(start, options);
}

Positions WeightFit::targetPositions(const Eigen::VectorXd& weights, Eigen::MatrixXd* jacobian) const {
    return impl_->evaluate(weights, jacobian, nullptr);
}

double WeightFit::objective(const Eigen::VectorXd& weights, const Eigen::VectorXd& start,
                            const WeightFitOptions& options) const {
    Eigen::VectorXd r;
    return impl_->residuals(impl_->evaluate(weights, nullptr, nullptr), nullptr, r) +
           impl_->penalty(weights, options.anchor.size() ? options.anchor : start, options);
}

const Eigen::MatrixXd& WeightFit::stillnessMetric() const { return impl_->stillnessMetric(); }

WeightFitOptions handleFitOptions() {
    WeightFitOptions options;
    options.stillness = kHandleStillness;
    options.reach = kHandleReach;
    return options;
}

WeightFitOptions wholeFrameFitOptions() {
    WeightFitOptions options;
    options.maxIterations = 30;
    options.tolerance = 1e-6;
    return options;
}

Positions WeightFit::pose(const Eigen::VectorXd& weights) const { return impl_->model.pose(weights); }

Positions WeightFit::previewPose(const Eigen::VectorXd& weights) const {
    const Impl& m = *impl_;
    if (m.reconstructor) {
        std::lock_guard<std::mutex> lock(m.cacheMutex);
        if (m.placement == FitPlacement::Reference && m.anchoredWeights.size() == weights.size() &&
            m.anchoredWeights == weights)
            return m.d.normalization.toInput(m.anchoredPose);
        if (m.cachedWeights.size() == weights.size() && m.cachedWeights == weights && !m.cachedGradients.empty()) {
            Positions y = m.reconstructor->fromGradients(m.cachedGradients, m.d.reference);
            const Eigen::VectorXd a = anchorWeights(m.featuresAt(weights), m.d.faces, m.reconstructor->vertexComponentIds(),
                                                    m.reconstructor->componentCount(), m.placementRule);
            placeOnUndeformedRegions(y, m.d.reference, a, m.reconstructor->vertexComponentIds(), m.reconstructor->componentCount());
            return m.d.normalization.toInput(y);
        }
    }
    return m.model.previewPose(weights);
}

Eigen::RowVectorXd WeightFit::features(const Eigen::VectorXd& weights) const {
    const Impl& m = *impl_;
    if (!m.reconstructor) return m.model.featuresFromZero(weights);
    if (weights.size() != m.K) throw ParameterError("expected " + std::to_string(m.K) + " weights, got " + std::to_string(weights.size()));
    // Summed as PoseModel sums them (component order, from zero): a zero weight's term adds
    // nothing to a sum that starts at +0, so the numbers are the same.
    const bool kept = m.lastFeaturesAt.size() == weights.size() && m.lastFeaturesAt == weights;
    const Features q = kept ? m.lastFeatures : m.featuresAt(weights);
    return Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
}

}  // namespace sdg
