// A drag gesture as a local edit (see the header).
#include "sparsedg/fit/local_drag.h"

#include "local_editor_impl.h"

#include "sparsedg/fit/handle_defaults.h"

#include <algorithm>

namespace sdg {

struct LocalDrag::Impl {
    const LocalEditor::Impl& editor;
    std::vector<int> centres, holds;
    std::vector<int> fitted;   // the vertices the weight fit aims: the centres, then the holds inside the falloff
    std::vector<int> fittedRow;  // their rows in update()'s targets
    std::vector<int> points;     // the centres, then the holds: the offsets' rows
    double radius = 0;
    std::vector<int> reached;  // the components the falloff leaves non-zero (rows 1.. of the local model)
    std::unique_ptr<Decomposition> local;
    std::unique_ptr<PoseModel> localModel;
    std::unique_ptr<WeightFit> weightFit;
    Positions earlier;       // the offsets of the edits before (every vertex, input units)
    std::vector<char> still;  // the vertices neither the edits before nor this one reach
    Positions alonePreview, aloneSettled;  // the weights' own pose (LocalEditor::Impl::aloneOf), made when first needed
    Positions correction;  // per fitted vertex: the held pose minus the fit's (global) one at the last update
    EditedPose beforeEdits;
    std::shared_ptr<const EditShape> shape;  // this edit's falloff, region and the carry of its offsets
    Eigen::VectorXd last;    // the local model's weights of the last update (row 0 fixed at 1)
    Positions beforePose;    // the pose before (plain solve), for componentShare
    int K = 0;

    Impl(const LocalEditor::Impl& e, const EditedPose& before, const std::vector<int>& c, double r, const std::vector<int>& h)
        : editor(e), centres(c), holds(h), radius(r), K(e.K()) {
        e.checkPose(before);
        const Decomposition& d = e.d;
        shape = e.shape(centres, holds, radius);  // checks the centres, the holds and the radius
        const Eigen::VectorXd& f = shape->falloff;
        // Row 0: the pose before the edit (its weight fixed at 1); then every component that the
        // falloff leaves non-zero, masked. Made from the components' supports (their non-zero
        // blocks), as sparse as they are: a dense (m + 1) x (b elements) matrix is hundreds of
        // MB at K = 100 on ict-facehead, and filling and scanning it was most of a press.
        const std::vector<ComponentSupport>& supports = e.model.supports();
        const int b = d.blockSize();
        const auto blockIsZero = [b](const double* block) { return std::all_of(block, block + b, [](double x) { return x == 0.0; }); };
        for (int k = 0; k < K; ++k) {
            const std::vector<int>& elements = supports[static_cast<size_t>(k)].elements;
            if (std::any_of(elements.begin(), elements.end(), [&f](int el) { return f(el) > 0; })) reached.push_back(k);
        }
        const int m = static_cast<int>(reached.size());
        std::vector<ComponentSupport> masked(static_cast<size_t>(m) + 1);
        const Eigen::RowVectorXd q = e.features(before);
        for (int el = 0; el < d.elementCount(); ++el) {
            const double* block = q.data() + static_cast<Eigen::Index>(b) * el;
            if (blockIsZero(block)) continue;
            masked[0].elements.push_back(el);
            masked[0].values.insert(masked[0].values.end(), block, block + b);
        }
        std::vector<double> product(static_cast<size_t>(b));
        for (int i = 0; i < m; ++i) {
            const ComponentSupport& s = supports[static_cast<size_t>(reached[static_cast<size_t>(i)])];
            ComponentSupport& out = masked[static_cast<size_t>(i) + 1];
            for (size_t j = 0; j < s.elements.size(); ++j) {
                const int el = s.elements[j];
                if (!(f(el) > 0)) continue;
                for (int c = 0; c < b; ++c) product[static_cast<size_t>(c)] = f(el) * s.values[static_cast<size_t>(b) * j + static_cast<size_t>(c)];
                if (blockIsZero(product.data())) continue;  // an underflow: C's dense mask left no block either
                out.elements.push_back(el);
                out.values.insert(out.values.end(), product.begin(), product.end());
            }
        }
        local = std::make_unique<Decomposition>(meshOf(d, m + 1));
        if (d.representation().posesAreDisplacements()) {
            // WeightFit's vertex SPLOCS path reads the components' columns: the dense matrix too
            // (3 numbers per vertex, not 9 per triangle).
            Eigen::MatrixXd& rows = local->solution.components;
            rows = Eigen::MatrixXd::Zero(m + 1, static_cast<Eigen::Index>(b) * d.elementCount());
            for (int i = 0; i <= m; ++i) {
                const ComponentSupport& s = masked[static_cast<size_t>(i)];
                for (size_t j = 0; j < s.elements.size(); ++j)
                    for (int c = 0; c < b; ++c) rows(i, static_cast<Eigen::Index>(b) * s.elements[j] + c) = s.values[static_cast<size_t>(b) * j + static_cast<size_t>(c)];
            }
        }
        localModel = std::make_unique<PoseModel>(*local, e.model, std::move(masked));
        weightFit = std::make_unique<WeightFit>(*localModel);
        earlier = e.offsets(before);
        beforePose = e.pose(before, true);
        beforeEdits = before;
        still = e.untouched(before.edits, shape.get());
        for (size_t i = 0; i < centres.size(); ++i) fitted.push_back(centres[i]), fittedRow.push_back(static_cast<int>(i));
        // A hold outside the falloff cannot move: the fit need not aim it.
        for (size_t i = 0; i < holds.size(); ++i)
            if (shape->region[static_cast<size_t>(holds[i])]) fitted.push_back(holds[i]), fittedRow.push_back(static_cast<int>(centres.size() + i));
        correction = Positions::Zero(static_cast<Eigen::Index>(fitted.size()), 3);
        points = centres;
        points.insert(points.end(), holds.begin(), holds.end());
        last = Eigen::VectorXd::Zero(m + 1);
        last(0) = 1.0;
    }

    // Back to the press: no change, no aim correction.
    void restart() {
        last.setZero();
        last(0) = 1.0;
        correction.setZero();
    }

    LocalEditFit update(const Positions& targets, const WeightFitOptions& options, bool preview) {
        const int n = static_cast<int>(centres.size() + holds.size()), m = static_cast<int>(reached.size());
        if (targets.rows() != n)
            throw InputError(std::to_string(centres.size()) + " centres and " + std::to_string(holds.size()) + " holds but " +
                             std::to_string(targets.rows()) + " targets");
        const int nf = static_cast<int>(fitted.size());
        // The earlier edits' offsets come on top of the features' pose: the features aim short of them.
        VertexTargets aimed;
        aimed.vertices = fitted;
        aimed.positions.resize(nf, 3);
        // The fit models the global solve; the pose is held (LocalEditor::Impl::reconstructHeld):
        // it aims short by the last update's difference between them at the centres.
        for (int i = 0; i < nf; ++i)
            aimed.positions.row(i) = targets.row(fittedRow[i]) - earlier.row(fitted[i]) - correction.row(i);
        weightFit->setTargets(aimed);
        WeightFitOptions o = options;
        const double inf = std::numeric_limits<double>::infinity();
        o.lower = Eigen::VectorXd::Constant(m + 1, -inf);
        o.upper = Eigen::VectorXd::Constant(m + 1, inf);
        o.lower(0) = o.upper(0) = 1.0;
        o.mu = std::max(o.mu, kLocalEditPull);     // no cancelling runaway of alike masked components
        o.anchor = Eigen::VectorXd::Zero(m + 1);  // the change is measured from none
        o.anchor(0) = 1.0;
        LocalEditFit out;
        out.fit = weightFit->solve(last, o);
        last = out.fit.weights;
        const Positions global = preview ? weightFit->previewPose(last) : weightFit->pose(last);
        Positions& alone = preview ? alonePreview : aloneSettled;
        if (alone.rows() == 0) alone = editor.aloneOf(beforeEdits.weights, preview);
        // Vertex SPLOCS' settle is the global pose: it reads no features.
        const bool displacements = editor.d.representation().posesAreDisplacements();
        out.pose = editor.settle(displacements ? Eigen::RowVectorXd() : weightFit->features(last), global, alone, still);
        for (int i = 0; i < nf; ++i) correction.row(i) = out.pose.row(fitted[i]) - global.row(fitted[i]);
        out.pose += earlier;
        out.edit.centres = centres;
        out.edit.holds = holds;
        out.edit.radius = radius;
        out.edit.change = Eigen::VectorXd::Zero(K);
        for (int i = 0; i < m; ++i) out.edit.change(reached[i]) = last(i + 1);
        out.fit.weights = out.edit.change;
        // The rest of the way: the offsets, what is missing at each centre and hold inside the
        // region, carried over it (EditShape::field); a hold outside it cannot move (offset 0).
        out.edit.offsets = Positions::Zero(n, 3);
        for (const int row : shape->carriedRows) out.edit.offsets.row(row) = targets.row(row) - out.pose.row(points[static_cast<size_t>(row)]);
        const Positions added = shape->field(out.edit.offsets);
        out.pose += added;
        double way = 0, offset = 0;
        for (int i = 0; i < n; ++i) {
            way += (targets.row(i) - beforePose.row(points[i])).norm();
            offset += added.row(points[i]).norm();
        }
        out.componentShare = way > 0 ? 1.0 - offset / way : std::numeric_limits<double>::quiet_NaN();
        return out;
    }
};

LocalDrag::LocalDrag(const LocalEditor& editor, const EditedPose& before, const std::vector<int>& centres, double radius,
                     const std::vector<int>& holds)
    : impl_(std::make_unique<Impl>(*editor.impl_, before, centres, radius, holds)) {}
LocalDrag::~LocalDrag() = default;
LocalDrag::LocalDrag(LocalDrag&&) noexcept = default;
LocalDrag& LocalDrag::operator=(LocalDrag&&) noexcept = default;

LocalEditFit LocalDrag::update(const Positions& targets, const WeightFitOptions& options, bool preview) {
    return impl_->update(targets, options, preview);
}
LocalEditFit LocalDrag::settle(const Positions& targets, const WeightFitOptions& options) {
    impl_->restart();
    // The second update aims with the first one's difference between the held and the global pose.
    impl_->update(targets, options, false);
    return impl_->update(targets, options, false);
}
const std::vector<int>& LocalDrag::centres() const { return impl_->centres; }
const std::vector<int>& LocalDrag::holds() const { return impl_->holds; }
double LocalDrag::radius() const { return impl_->radius; }

// A one-shot fit is a drag of two updates: defined here, beside LocalDrag, so that the editor
// does not depend on its drags.
LocalEditFit LocalEditor::fit(const VertexTargets& targets, const EditedPose& before, double radius,
                              const WeightFitOptions& options) const {
    if (targets.normalised) throw ParameterError("local edit targets are in input units");
    // A target where its vertex already is holds it (a pin); the others are the edit's centres.
    // (All of them centres when none moves.)
    const Positions now = impl_->pose(before, false);
    const double diagonal = (now.colwise().maxCoeff() - now.colwise().minCoeff()).norm();
    std::vector<int> centres, holds;
    std::vector<Eigen::Index> centreRows, holdRows;
    for (size_t i = 0; i < targets.vertices.size(); ++i) {
        const int v = targets.vertices[i];
        if (v < 0 || v >= now.rows()) throw ParameterError("target vertex " + std::to_string(v) + " is out of range");
        const bool still = (targets.positions.row(static_cast<Eigen::Index>(i)) - now.row(v)).norm() <= 1e-9 * diagonal;
        (still ? holds : centres).push_back(v);
        (still ? holdRows : centreRows).push_back(static_cast<Eigen::Index>(i));
    }
    if (centres.empty()) {
        centres.swap(holds);
        centreRows.swap(holdRows);
    }
    Positions ordered(targets.positions.rows(), 3);
    Eigen::Index row = 0;
    for (Eigen::Index r : centreRows) ordered.row(row++) = targets.positions.row(r);
    for (Eigen::Index r : holdRows) ordered.row(row++) = targets.positions.row(r);
    LocalDrag drag(*this, before, centres, radius, holds);
    return drag.settle(ordered, options);
}

}  // namespace sdg
