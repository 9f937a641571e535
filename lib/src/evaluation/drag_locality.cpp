// One-vertex drags and what they do far from the handle (see the header).
#include "sparsedg/evaluation/drag_locality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <utility>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::RowVector3d normalOf(const Positions& x, const Triangles& faces, int f) {
    const Eigen::RowVector3d p = x.row(faces(f, 0)), q = x.row(faces(f, 1)), r = x.row(faces(f, 2));
    const Eigen::RowVector3d n = (q - p).cross(r - p);
    const double length = n.norm();
    return length > 0 ? Eigen::RowVector3d(n / length) : Eigen::RowVector3d::Zero();
}

double angleBetween(const Eigen::RowVector3d& m, const Eigen::RowVector3d& n) {
    return std::atan2(m.cross(n).norm(), m.dot(n));
}

double median(std::vector<double> values) {
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }), values.end());
    if (values.empty()) return kNaN;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

DragOutcome measureDragOutcome(const Positions& rest, const Positions& pose, const Triangles& faces, int handle,
                               const Eigen::RowVector3d& target, double diagonal, const DragLocalitySettings& s) {
    if (rest.rows() != pose.rows()) throw ParameterError("the pose and the rest have different vertex counts");
    if (handle < 0 || handle >= rest.rows()) throw ParameterError("the handle vertex " + std::to_string(handle) + " is out of range");
    if (!(diagonal > 0)) throw ParameterError("the diagonal must be positive");
    DragOutcome out;
    out.vertex = handle;
    const Eigen::RowVector3d at = rest.row(handle);
    const double far = s.farShare * diagonal;
    const double dihedralTolerance = s.dihedralToleranceDegrees * M_PI / 180.0;

    Eigen::Index farEdges = 0, deformed = 0;
    for (const MeshEdge& e : meshEdges(faces)) {
        if ((0.5 * (rest.row(e.a) + rest.row(e.b)) - at).norm() <= far) continue;
        ++farEdges;
        const double restLength = (rest.row(e.a) - rest.row(e.b)).norm();
        const double length = (pose.row(e.a) - pose.row(e.b)).norm();
        bool changed = std::abs(length - restLength) > s.lengthTolerance * restLength;
        if (!changed && e.right >= 0) {
            const double restAngle = angleBetween(normalOf(rest, faces, e.left), normalOf(rest, faces, e.right));
            const double angle = angleBetween(normalOf(pose, faces, e.left), normalOf(pose, faces, e.right));
            changed = std::abs(angle - restAngle) > dihedralTolerance;
        }
        if (changed) ++deformed;
    }
    out.farDeformedShare = farEdges ? static_cast<double>(deformed) / static_cast<double>(farEdges) : kNaN;

    Eigen::Index farVertices = 0, moved = 0;
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
        if ((rest.row(v) - at).norm() <= far) continue;
        ++farVertices;
        if ((pose.row(v) - rest.row(v)).norm() > s.movedShare * diagonal) ++moved;
    }
    out.farMovedShare = farVertices ? static_cast<double>(moved) / static_cast<double>(farVertices) : kNaN;
    out.handleError = (pose.row(handle) - target).norm() / diagonal;
    return out;
}

DragLocality measureDragLocality(const PoseModel& model, const DragLocalitySettings& s, const WeightFitOptions& fitOptions,
                                 double falloff) {
    if (s.drags < 1) throw ParameterError("the number of drags must be at least 1");
    if (!(falloff >= 0 || falloff == kDataFalloff) || !std::isfinite(falloff))
        throw ParameterError("the drags' falloff must be >= 0 or kDataFalloff, got " + std::to_string(falloff));
    const Decomposition& d = model.decomposition();
    const int K = d.componentCount();
    const Eigen::VectorXd rest = Eigen::VectorXd::Zero(K);
    const Positions restPose = model.pose(rest);
    const double diagonal = restDiagonal(model);
    const int V = static_cast<int>(restPose.rows());
    std::mt19937 rng(s.seed);
    std::uniform_int_distribution<int> vertexOf(0, V - 1);
    std::normal_distribution<double> gauss(0.0, 1.0);
    WeightFit fit(model);
    const LocalEditor editor(model);
    std::unique_ptr<DataReach> reach;
    if (falloff == kDataFalloff) reach = std::make_unique<DataReach>(model);
    DragLocality out;
    std::vector<double> deformed, moved, error, changed, byComponents, falloffs;
    for (int i = 0; i < s.drags; ++i) {
        const int vertex = vertexOf(rng);
        Eigen::RowVector3d direction;
        do {
            direction << gauss(rng), gauss(rng), gauss(rng);
        } while (direction.norm() < 1e-9);
        const Eigen::RowVector3d target = restPose.row(vertex) + s.dragShare * diagonal * direction.normalized();
        VertexTargets targets;
        targets.vertices = {vertex};
        targets.positions = target;
        Eigen::VectorXd change;
        Positions pose;
        double componentShare = kNaN;
        double radius = falloff;
        if (reach) {
            radius = reach->radius(vertex);
            if (!std::isfinite(radius) || !(radius > 0)) radius = kDragFalloff;  // no component moves it
        }
        if (radius > 0) {
            const LocalEditFit edit = editor.fit(targets, EditedPose{rest, {}}, radius, fitOptions);
            change = edit.edit.change;
            pose = edit.pose;
            componentShare = edit.componentShare;
        } else {
            fit.setTargets(targets);
            change = fit.solve(rest, fitOptions).weights - rest;
            pose = model.pose(rest + change);
        }
        DragOutcome o = measureDragOutcome(restPose, pose, d.faces, vertex, target, diagonal, s);
        o.weightsChanged = static_cast<int>((change.array().abs() > s.weightChange).count());
        o.componentShare = componentShare;
        o.falloff = radius;
        out.drags.push_back(o);
        falloffs.push_back(radius);
        deformed.push_back(o.farDeformedShare);
        moved.push_back(o.farMovedShare);
        error.push_back(o.handleError);
        changed.push_back(o.weightsChanged);
        byComponents.push_back(o.componentShare);
    }
    out.medianFarDeformedShare = median(deformed);
    out.medianFarMovedShare = median(moved);
    out.medianHandleError = median(error);
    out.medianWeightsChanged = median(changed);
    out.medianComponentShare = median(byComponents);
    out.medianFalloff = median(falloffs);
    return out;
}

}  // namespace sdg
