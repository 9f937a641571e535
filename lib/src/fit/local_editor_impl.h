#pragma once
// LocalEditor's state, shared by the editor (local_editor.cpp) and its drags (local_drag.cpp).
// Internal: not a public header.

#include "sparsedg/fit/local_editor.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/cotangent_laplacian.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/geometry/region_carry.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/geometry/pose_reconstructor.h"

namespace sdg {
namespace local_edit_detail {

inline double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

// A decomposition of the same mesh with K components that it does not hold: what a pose model of
// masked or summed features is built on (PoseModel's constructor from supports). Only what
// posing reads is copied.
inline Decomposition meshOf(const Decomposition& d, int K) {
    Decomposition out;
    out.settings = d.settings;
    out.settings.sliverGuard = 0;  // the guard acts on frames' features; these are poses'
    out.faces = d.faces;
    out.reference = d.reference;
    out.normalization = d.normalization;
    out.solution.weights = Eigen::MatrixXd::Zero(1, K);
    out.solution.dataScale = d.solution.dataScale;
    return out;
}

// The same holding `components` (rows).
inline Decomposition withComponents(const Decomposition& d, Eigen::MatrixXd components) {
    Decomposition out = meshOf(d, static_cast<int>(components.rows()));
    out.solution.components = std::move(components);
    return out;
}

}  // namespace local_edit_detail

// What an edit's centres, holds and radius make (LocalEditor::Impl::shape keeps the last few):
// the falloff of its weight change, the region it reaches and the carry of its offsets.
struct EditShape {
    std::vector<int> centres, holds;
    double radius = 0;
    Eigen::VectorXd falloff;   // per element (vertices or triangles)
    std::vector<char> region;  // per vertex: nearer the centres than the radius (falloff > 0)
    // The offsets' rows (centres, then holds) the carry takes: those inside the region, each
    // vertex once (a hold outside the region cannot move; its offset is 0).
    std::vector<int> carriedRows;
    std::unique_ptr<RegionCarry> carry;

    // The offsets' field at every vertex (input units): the carried rows' values at their points.
    Positions field(const Positions& offsets) const {
        Positions values(static_cast<Eigen::Index>(carriedRows.size()), 3);
        for (size_t i = 0; i < carriedRows.size(); ++i) values.row(static_cast<Eigen::Index>(i)) = offsets.row(carriedRows[i]);
        return carry->carry(values);
    }
};

using local_edit_detail::smoothstep;
using local_edit_detail::meshOf;
using local_edit_detail::withComponents;

struct LocalEditor::Impl {
    const PoseModel& model;
    const Decomposition& d;
    double diagonal = 0;  // of the reference, normalised units
    mutable std::mutex mutex;
    mutable std::optional<HeatGeodesics> geodesics;  // built on first use
    // reconstructHeld's factorisation of the free vertices' Laplacian, for the mask `heldFor`.
    mutable std::mutex heldMutex;
    mutable std::vector<char> heldFor;
    mutable std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> held;
    mutable std::vector<int> heldFaces;
    // The offsets' carry: the clamped cotangent Laplacian at rest (built on first use) and the
    // shapes of the last few edits (a pose is evaluated on every slider move).
    static constexpr size_t kShapesKept = 32;
    // Bounded biharmonic: no vertex moves farther than the farthest handle's offset (the maximum
    // principle, as the harmonic carry), without the harmonic carry's tent at each handle and
    // crease at the border; the plain biharmonic carry overshoots (docs/quality.md, "Posing from
    // markers").
    static constexpr CarryOrder carryOrder = CarryOrder::BoundedBiharmonic;
    mutable std::mutex shapeMutex;
    mutable std::optional<CotangentLaplacian> laplacian;
    mutable std::vector<std::shared_ptr<const EditShape>> shapes;  // the most recent last

    explicit Impl(const PoseModel& m) : model(m), d(m.decomposition()) {
        if (d.reference.rows()) diagonal = (d.reference.colwise().maxCoeff() - d.reference.colwise().minCoeff()).norm();
    }

    int K() const { return d.componentCount(); }

    void checkCentres(const std::vector<int>& centres, double radius) const {
        const int V = static_cast<int>(d.reference.rows());
        if (centres.empty()) throw ParameterError("a local edit needs at least one centre vertex");
        if (!(radius > 0) || !std::isfinite(radius))
            throw ParameterError("the falloff radius must be > 0 (a share of the diagonal), got " + std::to_string(radius));
        for (int c : centres)
            if (c < 0 || c >= V)
                throw ParameterError("the local edit's centre vertex " + std::to_string(c) + " is out of range (0.." +
                                     std::to_string(V - 1) + ")");
    }

    void prepareGeodesics() const {
        std::lock_guard<std::mutex> lock(mutex);
        if (!geodesics) geodesics.emplace(d.reference, d.faces);
    }
    void prepareLaplacian() const {
        std::lock_guard<std::mutex> lock(shapeMutex);
        if (!laplacian) laplacian = clampedCotangentLaplacian(d.reference, d.faces);
    }
    void prepare() const {
        prepareGeodesics();
        prepareLaplacian();
    }

    // Geodesic distance of every vertex from `centre` at rest (normalised units).
    Eigen::VectorXd distancesFrom(int centre) const {
        prepareGeodesics();
        Eigen::VectorXd distance = geodesics->distancesFrom(centre);
        distance(centre) = 0;  // the heat method's distance at its source is not exactly 0
        return distance;
    }

    Eigen::VectorXd vertexFalloff(const Eigen::VectorXd& distance, double radius) const {
        const double r = radius * diagonal;
        return distance.unaryExpr([r](double x) { return std::isfinite(x) ? smoothstep(1.0 - x / r) : 0.0; });
    }

    Eigen::VectorXd nearestDistance(const std::vector<int>& centres) const {
        Eigen::VectorXd distance = Eigen::VectorXd::Constant(d.reference.rows(), std::numeric_limits<double>::infinity());
        for (int c : centres) distance = distance.cwiseMin(distancesFrom(c));
        return distance;
    }

    Eigen::VectorXd falloff(const std::vector<int>& centres, double radius) const {
        checkCentres(centres, radius);
        return elementFalloff(nearestDistance(centres), radius);
    }

    // f per element from the vertices' distance to the nearest centre.
    Eigen::VectorXd elementFalloff(const Eigen::VectorXd& distance, double radius) const {
        if (!d.representation().elementsAreTriangles()) return vertexFalloff(distance, radius);
        // A triangle's distance is the mean of its corners'.
        const Eigen::Index T = d.faces.rows();
        Eigen::VectorXd mean(T);
        for (Eigen::Index t = 0; t < T; ++t)
            mean(t) = (distance(d.faces(t, 0)) + distance(d.faces(t, 1)) + distance(d.faces(t, 2))) / 3.0;
        return vertexFalloff(mean, radius);
    }

    Eigen::MatrixXd vertexFalloffs(const std::vector<int>& centres, double radius) const {
        checkCentres(centres, radius);
        Eigen::MatrixXd f(d.reference.rows(), static_cast<Eigen::Index>(centres.size()));
        for (size_t j = 0; j < centres.size(); ++j) f.col(static_cast<Eigen::Index>(j)) = vertexFalloff(distancesFrom(centres[j]), radius);
        return f;
    }

    void checkPose(const EditedPose& p) const {
        if (p.weights.size() != K())
            throw ParameterError("expected " + std::to_string(K()) + " weights, got " + std::to_string(p.weights.size()));
        for (size_t i = 0; i < p.edits.size(); ++i) {
            const std::string problem = localEditProblem(p.edits[i], K());
            if (!problem.empty()) throw ParameterError("local edit " + std::to_string(i) + ": " + problem);
        }
    }

    // The shape of an edit (see EditShape), made once per centres, holds and radius and kept for
    // the last kShapesKept: its falloff, its region and the carry's factorisation.
    std::shared_ptr<const EditShape> shape(const std::vector<int>& centres, const std::vector<int>& holds, double radius) const {
        checkCentres(centres, radius);
        const int V = static_cast<int>(d.reference.rows());
        for (int h : holds)
            if (h < 0 || h >= V)
                throw ParameterError("the local edit's held vertex " + std::to_string(h) + " is out of range (0.." + std::to_string(V - 1) + ")");
        {
            std::lock_guard<std::mutex> lock(shapeMutex);
            for (const auto& kept : shapes)
                if (kept->centres == centres && kept->holds == holds && kept->radius == radius) return kept;
        }
        auto made = std::make_shared<EditShape>();
        made->centres = centres;
        made->holds = holds;
        made->radius = radius;
        const Eigen::VectorXd distance = nearestDistance(centres);
        made->falloff = elementFalloff(distance, radius);
        const double r = radius * diagonal;
        made->region.resize(static_cast<size_t>(V));
        for (int v = 0; v < V; ++v) made->region[static_cast<size_t>(v)] = std::isfinite(distance(v)) && distance(v) < r;
        std::vector<int> points;
        std::vector<char> taken(static_cast<size_t>(V), 0);
        const auto take = [&](int v, int row) {
            if (!made->region[static_cast<size_t>(v)] || taken[static_cast<size_t>(v)]) return;
            taken[static_cast<size_t>(v)] = 1;
            points.push_back(v);
            made->carriedRows.push_back(row);
        };
        for (size_t i = 0; i < centres.size(); ++i) take(centres[i], static_cast<int>(i));
        for (size_t i = 0; i < holds.size(); ++i) take(holds[i], static_cast<int>(centres.size() + i));
        prepareLaplacian();
        made->carry = std::make_unique<RegionCarry>(*laplacian, made->region, std::move(points), carryOrder);
        std::lock_guard<std::mutex> lock(shapeMutex);
        shapes.push_back(made);
        if (shapes.size() > kShapesKept) shapes.erase(shapes.begin());
        return made;
    }
    std::shared_ptr<const EditShape> shape(const LocalEdit& edit) const { return shape(edit.centres, edit.holds, edit.radius); }

    // Row = the features of change c masked by f (f per element, blockSize numbers each).
    Eigen::RowVectorXd masked(const Eigen::RowVectorXd& features, const Eigen::VectorXd& f) const {
        const int b = d.blockSize();
        Eigen::RowVectorXd out = features;
        for (Eigen::Index e = 0; e < f.size(); ++e) out.segment(b * e, b) *= f(e);
        return out;
    }

    // The features of the last pose asked for, kept: a drag's press asks for the features of the
    // pose on screen, which the editor has just computed (w^T C reads all of C).
    mutable std::mutex featuresMutex;
    mutable std::optional<EditedPose> featuresOf;
    mutable Eigen::RowVectorXd lastFeatures;

    Eigen::RowVectorXd features(const EditedPose& p) const {
        checkPose(p);
        {
            std::lock_guard<std::mutex> lock(featuresMutex);
            if (featuresOf && *featuresOf == p) return lastFeatures;
        }
        // From the components' supports (a dense w^T C reads all of C: 160 MB at K = 100 on ict-facehead).
        Eigen::RowVectorXd q = model.featuresFromZero(p.weights);
        for (const LocalEdit& edit : p.edits) q += masked(model.featuresFromZero(edit.change), shape(edit)->falloff);
        std::lock_guard<std::mutex> lock(featuresMutex);
        featuresOf = p;
        lastFeatures = q;
        return q;
    }

    // The edits' offsets at every vertex (input units): each edit's carried over its region.
    Positions offsets(const EditedPose& p) const {
        Positions out = Positions::Zero(d.reference.rows(), 3);
        for (const LocalEdit& edit : p.edits)
            if (edit.offsets.rows()) out += shape(edit)->field(edit.offsets);
        return out;
    }

    // The global solve of features q (input units, the edited pose's placement; no offsets).
    Positions componentPose(const Eigen::RowVectorXd& q, bool preview) const {
        const Decomposition one = withComponents(d, q);
        const PoseModel single(one, model);
        const Eigen::VectorXd unit = Eigen::VectorXd::Ones(1);
        return preview ? single.previewPose(unit) : single.pose(unit);
    }

    // Vertices no edit reaches (outside every edit's region), nor `extra` when given.
    std::vector<char> untouched(const std::vector<LocalEdit>& edits, const EditShape* extra = nullptr) const {
        std::vector<char> out(static_cast<size_t>(d.reference.rows()), 1);
        auto mark = [&](const EditShape& shape) {
            for (size_t v = 0; v < out.size(); ++v)
                if (shape.region[v]) out[v] = 0;
        };
        for (const LocalEdit& edit : edits) mark(*shape(edit));
        if (extra) mark(*extra);
        return out;
    }

    int componentOf(Eigen::Index v) const {
        const PoseReconstructor* r = model.reconstructor();
        return r ? r->vertexComponentIds()[static_cast<size_t>(v)] : 0;
    }
    int componentCount() const { return model.reconstructor() ? model.reconstructor()->componentCount() : 1; }

    // The reconstruction of an edited pose (deformation gradients): the least-squares fit of the
    // features' gradients (section 7 of docs/method.md) over the vertices an edit reaches, with
    // the untouched ones held where the weights alone put them (`alone`, normalised units). An
    // edit changes no feature there, but the global solve would spread the fading band's
    // compromise over the whole mesh, and the placement (pose_placement.h) may follow the edit
    // (from a posed frame, with no undeformed region, it centres the whole mesh): a large drag
    // then moved the far body by several percent of the diagonal. A connected component without
    // untouched vertices keeps `global`. The factorisation is kept for the last mask.
    Positions reconstructHeld(const Eigen::RowVectorXd& features, const Positions& alone, const Positions& global,
                              const std::vector<char>& still) const {
        const PoseReconstructor& r = *model.reconstructor();
        const Eigen::Index V = d.reference.rows(), T = d.faces.rows();
        std::vector<char> anchored(static_cast<size_t>(componentCount()), 0);
        for (Eigen::Index v = 0; v < V; ++v)
            if (still[static_cast<size_t>(v)]) anchored[static_cast<size_t>(componentOf(v))] = 1;
        std::vector<int> index(static_cast<size_t>(V), -1);  // into the free vertices
        int n = 0;
        for (Eigen::Index v = 0; v < V; ++v)
            if (!still[static_cast<size_t>(v)] && anchored[static_cast<size_t>(componentOf(v))]) index[static_cast<size_t>(v)] = n++;
        Positions x = global;
        for (Eigen::Index v = 0; v < V; ++v)
            if (still[static_cast<size_t>(v)]) x.row(v) = alone.row(v);
        if (n == 0) return x;
        // The Laplacian's entry for corners a, b of triangle f: A_f grad phi_a . grad phi_b.
        const auto coupling = [&r](int f, int a, int b) {
            const Eigen::Matrix3d& w = r.weightedGradient(f);
            return w.row(a).dot(w.row(b)) / r.area(f);
        };
        std::lock_guard<std::mutex> lock(heldMutex);
        if (heldFor != still || !held) {
            heldFaces.clear();  // the triangles with a free corner: the only ones the solve reads
            for (Eigen::Index f = 0; f < T; ++f)
                if (index[static_cast<size_t>(d.faces(f, 0))] >= 0 || index[static_cast<size_t>(d.faces(f, 1))] >= 0 ||
                    index[static_cast<size_t>(d.faces(f, 2))] >= 0)
                    heldFaces.push_back(static_cast<int>(f));
            std::vector<Eigen::Triplet<double>> entries;
            for (const int f : heldFaces)
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b) {
                        const int ia = index[static_cast<size_t>(d.faces(f, a))], ib = index[static_cast<size_t>(d.faces(f, b))];
                        if (ia >= 0 && ib >= 0) entries.emplace_back(ia, ib, coupling(f, a, b));
                    }
            Eigen::SparseMatrix<double> l(n, n);
            l.setFromTriplets(entries.begin(), entries.end());
            held = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>(l);
            heldFor = still;
        }
        Matrix3dList j(static_cast<size_t>(T));
        r.gradientOperator().updateGradientsFromFeatures(Eigen::Map<const Features>(features.data(), T, 9), heldFaces,
                                                         d.settings.stretch, j);
        // rhs_u = sum_f J_f w_f,k^T - sum over held neighbours of L_uv x_v.
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
        for (const int f : heldFaces) {
            for (int a = 0; a < 3; ++a) {
                const int ia = index[static_cast<size_t>(d.faces(f, a))];
                if (ia < 0) continue;
                rhs.row(ia) += (j[static_cast<size_t>(f)] * r.weightedGradient(f).row(a).transpose()).transpose();
                for (int b = 0; b < 3; ++b) {
                    const Eigen::Index vb = d.faces(f, b);
                    if (index[static_cast<size_t>(vb)] < 0) rhs.row(ia) -= coupling(f, a, b) * x.row(vb);
                }
            }
        }
        const Eigen::MatrixXd solved = held->solve(rhs);
        for (Eigen::Index v = 0; v < V; ++v)
            if (index[static_cast<size_t>(v)] >= 0) x.row(v) = solved.row(index[static_cast<size_t>(v)]);
        return x;
    }

    // An edited pose's positions from its features (input units): vertex SPLOCS' as they are (the
    // masked displacements are 0 where no edit reaches), deformation gradients' held as above.
    // `alone`: the weights' own pose, normalised (aloneOf).
    Positions settle(const Eigen::RowVectorXd& features, const Positions& globalInput, const Positions& alone,
                     const std::vector<char>& still) const {
        if (d.representation().posesAreDisplacements()) return globalInput;
        return d.normalization.toInput(reconstructHeld(features, alone, d.normalization.toNormalised(globalInput), still));
    }
    Positions aloneOf(const Eigen::VectorXd& weights, bool preview) const {
        if (d.representation().posesAreDisplacements()) return Positions();
        return preview ? model.previewPoseNormalised(weights) : model.poseNormalised(weights);
    }

    // An edited pose: the features' pose with the untouched vertices kept where the weights alone
    // put them, then the offsets.
    Positions pose(const EditedPose& p, bool preview) const {
        if (p.edits.empty()) {
            checkPose(p);
            return preview ? model.previewPose(p.weights) : model.pose(p.weights);
        }
        const Eigen::RowVectorXd q = features(p);
        return settle(q, componentPose(q, preview), aloneOf(p.weights, preview), untouched(p.edits)) + offsets(p);
    }

};

}  // namespace sdg
