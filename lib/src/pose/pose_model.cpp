#include "sparsedg/pose/pose_model.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/pose/pose_placement.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "sparsedg/geometry/stiffened_reconstruction.h"
#include "sparsedg/geometry/rotation_lifting.h"

namespace sdg {

struct PoseModel::Impl {
    const Decomposition& d;
    // Deformation gradients only; shared with the models of the same mesh made from this one.
    std::shared_ptr<const PoseReconstructor> reconstructor;
    std::optional<RotationLifting> lifting;          // for unseen frames, when the training was lifted
    PosePlacement placement;                         // of edited poses
    SliverGuard sliverGuard;                         // what the training features went through
    // Edited poses' solve (built on first use, under the mutex: its ordering costs a few ms).
    mutable std::optional<StiffenedReconstruction> stiffened;

    // Each component's non-zero blocks, copied out of C once (C's rows are strided by K and mostly
    // zero): a slider move then touches only the component's support, and a pose from scratch
    // reads the supports instead of all of C.
    std::vector<ComponentSupport> sparse;
    Eigen::Index featureCount = 0;  // blockSize per element

    // Incremental evaluation: the last weights, their features and (gradients) their J per triangle.
    mutable std::mutex mutex;
    mutable Eigen::VectorXd lastWeights;
    mutable Eigen::RowVectorXd lastFeatures;
    mutable Matrix3dList lastGradients;  // empty = not computed for lastFeatures
    mutable std::vector<int> changedElements;
    mutable std::vector<char> elementChanged;

    // Without `supports`, they are split out of the decomposition's components.
    Impl(const Decomposition& decomposition, std::shared_ptr<const PoseReconstructor> shared,
         std::optional<std::vector<ComponentSupport>> supports = std::nullopt)
        : d(decomposition), reconstructor(std::move(shared)), sliverGuard(decomposition.sliverGuard()),
          featureCount(static_cast<Eigen::Index>(decomposition.blockSize()) * decomposition.elementCount()) {
        if (!d.representation().posesAreDisplacements()) {
            if (!reconstructor) reconstructor = std::make_shared<const PoseReconstructor>(d.reference, d.faces);
            if (d.rotationsLifted) lifting.emplace(d.faces);
        }
        if (supports)
            sparse = std::move(*supports);
        else
            splitComponents();
    }

    int K() const { return static_cast<int>(sparse.size()); }

    // One pass over C in memory order (column-major: element blocks of all K components).
    void splitComponents() {
        const Eigen::MatrixXd& C = d.solution.components;
        const int K = static_cast<int>(C.rows()), b = d.blockSize(), n = d.elementCount();
        sparse.assign(static_cast<size_t>(K), {});
        // Element e's blocks are b columns of K numbers, contiguous: read them in memory order.
        std::vector<char> nonZero(static_cast<size_t>(K));
        for (int e = 0; e < n; ++e) {
            const double* block = C.data() + static_cast<Eigen::Index>(b) * e * K;
            std::fill(nonZero.begin(), nonZero.end(), 0);
            for (int j = 0; j < b; ++j)
                for (int k = 0; k < K; ++k) nonZero[static_cast<size_t>(k)] |= block[j * K + k] != 0.0;
            for (int k = 0; k < K; ++k) {
                if (!nonZero[static_cast<size_t>(k)]) continue;
                ComponentSupport& s = sparse[static_cast<size_t>(k)];
                s.elements.push_back(e);
                for (int j = 0; j < b; ++j) s.values.push_back(block[j * K + k]);
            }
        }
    }

    // lastFeatures += scale * component k; marks the touched elements when `mark`.
    void addComponent(int k, double scale, bool mark) const {
        const ComponentSupport& s = sparse[static_cast<size_t>(k)];
        const int b = d.blockSize();
        double* features = lastFeatures.data();
        for (size_t i = 0; i < s.elements.size(); ++i) {
            const int e = s.elements[i];
            const double* v = s.values.data() + static_cast<size_t>(b) * i;
            for (int j = 0; j < b; ++j) features[b * e + j] += scale * v[j];
            if (mark && !elementChanged[e]) {
                elementChanged[e] = 1;
                changedElements.push_back(e);
            }
        }
    }

    // Brings lastFeatures to w (caller holds the mutex). Returns true when only the elements in
    // changedElements changed, false when all may have.
    bool updateFeatures(const Eigen::VectorXd& w) const {
        checkWeights(w);
        changedElements.clear();
        if (lastWeights.size() == w.size()) {
            const Eigen::VectorXd delta = w - lastWeights;
            const int changed = static_cast<int>((delta.array() != 0).count());
            if (changed * 4 < w.size()) {
                elementChanged.assign(static_cast<size_t>(d.elementCount()), 0);
                for (int k = 0; k < w.size(); ++k)
                    if (delta(k) != 0) addComponent(k, delta(k), true);
                lastWeights = w;
                return true;
            }
        }
        lastFeatures = Eigen::RowVectorXd::Zero(featureCount);
        for (int k = 0; k < w.size(); ++k)
            if (w(k) != 0) addComponent(k, w(k), false);
        lastWeights = w;
        return false;
    }

    void checkWeights(const Eigen::VectorXd& w) const {
        if (w.size() != K()) throw ParameterError("expected " + std::to_string(K()) + " weights, got " + std::to_string(w.size()));
    }

    Eigen::RowVectorXd features(const Eigen::VectorXd& w) const {
        std::lock_guard<std::mutex> lock(mutex);
        if (!updateFeatures(w)) lastGradients.clear();
        else if (!lastGradients.empty()) decodeChanged();
        return lastFeatures;
    }

    // Positions for w (deformation gradients): only the triangles whose features changed since
    // the last call are decoded again; the solve is global.
    // Without a centroid target (an edited pose) the undeformed regions stay in place
    // (pose_placement.h); with one (a frame) each component goes to the target's centroid.
    // `preview`: an edited pose from the plain solve (previewPose).
    Positions reconstruct(const Eigen::VectorXd& w, const Positions* centroidTarget, bool preview = false) const {
        std::lock_guard<std::mutex> lock(mutex);
        const bool incremental = updateFeatures(w);
        if (incremental && !lastGradients.empty())
            decodeChanged();
        else
            lastGradients = reconstructor->gradientOperator().gradientsFromFeatures(lastFeaturesPerTriangle(), d.settings.stretch);
        if (centroidTarget) return reconstructor->fromGradients(lastGradients, *centroidTarget);
        Positions p;
        if (preview || placement.undeformedStiffness <= 0) {
            p = reconstructor->fromGradients(lastGradients, d.reference);
        } else {
            if (!stiffened) stiffened.emplace(*reconstructor);
            p = stiffened->solve(lastGradients, lastFeaturesPerTriangle(), placement.undeformedStiffness, placement.sigma,
                                 d.reference);
        }
        const std::vector<int>& component = reconstructor->vertexComponentIds();
        const int components = reconstructor->componentCount();
        placeOnUndeformedRegions(p, d.reference,
                                 anchorWeights(lastFeaturesPerTriangle(), d.faces, component, components, placement),
                                 component, components);
        return p;
    }

    void decodeChanged() const {
        reconstructor->gradientOperator().updateGradientsFromFeatures(lastFeaturesPerTriangle(), changedElements,
                                                                      d.settings.stretch, lastGradients);
    }

    // lastFeatures as one row of 9 per triangle (no copy).
    Eigen::Map<const Features> lastFeaturesPerTriangle() const {
        return Eigen::Map<const Features>(lastFeatures.data(), d.faces.rows(), 9);
    }
};

PoseModel::PoseModel(const Decomposition& decomposition) : impl_(std::make_unique<Impl>(decomposition, nullptr)) {}

namespace {

void checkSameMesh(const Decomposition& decomposition, const PoseModel& sameMesh) {
    const Decomposition& other = sameMesh.decomposition();
    if (decomposition.method() != other.method() || decomposition.faces != other.faces ||
        decomposition.reference != other.reference)
        throw ParameterError("a pose model can share the reconstruction only of the same mesh and method");
}

// Supports as the header asks for them: K entries, ascending elements in range, blockSize
// numbers each, no block all zero.
void checkSupports(const Decomposition& mesh, const std::vector<ComponentSupport>& supports) {
    if (static_cast<int>(supports.size()) != mesh.componentCount())
        throw ParameterError("expected the supports of " + std::to_string(mesh.componentCount()) + " components, got " +
                             std::to_string(supports.size()));
    const int b = mesh.blockSize(), n = mesh.elementCount();
    for (size_t k = 0; k < supports.size(); ++k) {
        const ComponentSupport& s = supports[k];
        const std::string which = "component " + std::to_string(k) + "'s support: ";
        if (s.values.size() != static_cast<size_t>(b) * s.elements.size())
            throw ParameterError(which + std::to_string(s.elements.size()) + " elements but " + std::to_string(s.values.size()) +
                                 " numbers (" + std::to_string(b) + " each)");
        for (size_t i = 0; i < s.elements.size(); ++i) {
            const int e = s.elements[i];
            if (e < 0 || e >= n || (i > 0 && e <= s.elements[i - 1]))
                throw ParameterError(which + "element " + std::to_string(e) + " is out of range (0.." + std::to_string(n - 1) +
                                     ") or not after the one before");
            if (std::all_of(s.values.begin() + static_cast<std::ptrdiff_t>(b * i), s.values.begin() + static_cast<std::ptrdiff_t>(b * (i + 1)),
                            [](double x) { return x == 0.0; }))
                throw ParameterError(which + "the block of element " + std::to_string(e) + " is all zero");
        }
    }
}

}  // namespace

PoseModel::PoseModel(const Decomposition& decomposition, const PoseModel& sameMesh)
    : impl_(std::make_unique<Impl>(decomposition, sameMesh.impl_->reconstructor)) {
    checkSameMesh(decomposition, sameMesh);
}

PoseModel::PoseModel(const Decomposition& mesh, const PoseModel& sameMesh, std::vector<ComponentSupport> supports) {
    checkSameMesh(mesh, sameMesh);
    checkSupports(mesh, supports);
    impl_ = std::make_unique<Impl>(mesh, sameMesh.impl_->reconstructor, std::move(supports));
}
PoseModel::~PoseModel() = default;
PoseModel::PoseModel(PoseModel&&) noexcept = default;
PoseModel& PoseModel::operator=(PoseModel&&) noexcept = default;

const Decomposition& PoseModel::decomposition() const { return impl_->d; }

const std::vector<ComponentSupport>& PoseModel::supports() const { return impl_->sparse; }

const PoseReconstructor* PoseModel::reconstructor() const {
    return impl_->reconstructor.get();
}

Eigen::RowVectorXd PoseModel::features(const Eigen::VectorXd& weights) const { return impl_->features(weights); }

Eigen::RowVectorXd PoseModel::featuresFromZero(const Eigen::VectorXd& weights) const {
    const Impl& m = *impl_;
    m.checkWeights(weights);
    Eigen::RowVectorXd out = Eigen::RowVectorXd::Zero(m.featureCount);
    const int b = m.d.blockSize();
    for (int k = 0; k < weights.size(); ++k) {
        const double w = weights(k);
        if (w == 0) continue;
        const ComponentSupport& s = m.sparse[static_cast<size_t>(k)];
        for (size_t i = 0; i < s.elements.size(); ++i) {
            double* q = out.data() + static_cast<Eigen::Index>(b) * s.elements[i];
            const double* v = s.values.data() + static_cast<size_t>(b) * i;
            for (int j = 0; j < b; ++j) q[j] += w * v[j];
        }
    }
    return out;
}

Positions PoseModel::poseNormalised(const Eigen::VectorXd& weights, const Positions* target) const {
    const Decomposition& d = impl_->d;
    if (d.representation().posesAreDisplacements()) {
        const Eigen::RowVectorXd q = features(weights);
        Positions p = d.reference + Eigen::Map<const Positions>(q.data(), d.reference.rows(), 3);
        if (target) {
            const Eigen::RowVector3d shift = target->colwise().mean() - p.colwise().mean();
            p.rowwise() += shift;
        }
        return p;
    }
    return impl_->reconstruct(weights, target);
}

Positions PoseModel::pose(const Eigen::VectorXd& weights) const {
    return impl_->d.normalization.toInput(poseNormalised(weights));
}

Positions PoseModel::previewPose(const Eigen::VectorXd& weights) const {
    return impl_->d.normalization.toInput(previewPoseNormalised(weights));
}

Positions PoseModel::previewPoseNormalised(const Eigen::VectorXd& weights) const {
    if (impl_->d.representation().posesAreDisplacements()) return poseNormalised(weights);
    return impl_->reconstruct(weights, nullptr, true);
}

const PosePlacement& PoseModel::placement() const { return impl_->placement; }

Eigen::RowVectorXd PoseModel::featuresOfFrame(const Positions& frame) const {
    const Decomposition& d = impl_->d;
    if (frame.rows() != d.reference.rows())
        throw InputError("the frame has " + std::to_string(frame.rows()) + " vertices, the decomposition " +
                         std::to_string(d.reference.rows()));
    if (d.representation().posesAreDisplacements()) {
        const Positions disp = frame - d.reference;
        return Eigen::Map<const Eigen::RowVectorXd>(disp.data(), disp.size());
    }
    const Features q = impl_->reconstructor->gradientOperator().features(frame, d.settings.stretch);
    Eigen::RowVectorXd row = Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
    if (impl_->lifting) impl_->lifting->liftFrame(row, nullptr);
    if (!impl_->sliverGuard.empty()) {  // as the training frames were
        Eigen::MatrixXd rows = row;
        impl_->sliverGuard.apply(rows);
        row = rows;
    }
    return row;
}

Eigen::VectorXd PoseModel::fitWeights(const Positions& frame, double ridge) const {
    const Decomposition& d = impl_->d;
    if (d.solution.components.rows() != impl_->K())
        throw ParameterError("fitting an unseen frame needs the decomposition's components (this model has only their supports)");
    const double s = d.solution.dataScale;
    const Eigen::MatrixXd Cs = d.solution.components * s;  // the solver's scaled space
    const Eigen::RowVectorXd x = featuresOfFrame(frame) * s;
    Eigen::MatrixXd G = Cs * Cs.transpose();
    G.diagonal().array() += ridge;
    return G.ldlt().solve(Cs * x.transpose());
}

}  // namespace sdg
