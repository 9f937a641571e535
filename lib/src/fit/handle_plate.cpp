// Mesh IK's weights, then a thin plate over the surface (see the header).
#include "sparsedg/fit/handle_plate.h"

#include <mutex>
#include <optional>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/geometry/cell_rotations.h"
#include "sparsedg/geometry/cotangent_laplacian.h"
#include "sparsedg/geometry/mesh_validation.h"
#include "sparsedg/geometry/region_carry.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

// Per vertex: on a mesh piece (connected component, geometry/mesh_validation.h) that holds one
// of `vertices`.
std::vector<char> piecesHolding(const Triangles& faces, int vertexCount, const std::vector<int>& vertices) {
    int count = 0;
    const std::vector<int> piece = vertexComponents(faces, vertexCount, &count);
    std::vector<char> held(static_cast<size_t>(count), 0);
    for (int v : vertices) held[static_cast<size_t>(piece[static_cast<size_t>(v)])] = 1;
    std::vector<char> reached(static_cast<size_t>(vertexCount));
    for (int v = 0; v < vertexCount; ++v) reached[static_cast<size_t>(v)] = held[static_cast<size_t>(piece[static_cast<size_t>(v)])];
    return reached;
}

}  // namespace

struct HandlePlate::Impl {
    const PoseModel& model;
    std::mutex mutex;
    std::optional<CotangentLaplacian> laplacian;  // the clamped cotangent Laplacian at rest, on first use
    std::vector<int> vertices;                    // the handle set `carry` is for
    std::shared_ptr<const std::vector<char>> region;
    std::shared_ptr<const RegionCarry> carry;
    explicit Impl(const PoseModel& m) : model(m) {}
};

HandlePlate::HandlePlate(const PoseModel& model) : impl_(std::make_unique<Impl>(model)) {}
HandlePlate::~HandlePlate() = default;
HandlePlate::HandlePlate(HandlePlate&&) noexcept = default;
HandlePlate& HandlePlate::operator=(HandlePlate&&) noexcept = default;

HandleFit HandlePlate::carry(const VertexTargets& targets, const HandleFit& fit, int rotationRounds) const {
    const PoseModel& model = impl_->model;
    const Decomposition& d = model.decomposition();
    const int V = static_cast<int>(d.reference.rows());
    if (rotationRounds < 0) throw ParameterError("the plate's rotation rounds must be >= 0, got " + std::to_string(rotationRounds));
    if (fit.fit.weights.size() != d.componentCount() || fit.pose.rows() != V) throw ParameterError("the weights' fit is not of this model");
    checkHandleTargets(targets);
    for (int v : targets.vertices)
        if (v < 0 || v >= V) throw InputError("the handle vertex " + std::to_string(v) + " is out of range (0.." + std::to_string(V - 1) + ")");
    const LaidBlend laid = layBlendOnHandles(model, targets, fit);
    const Positions blend = laid.motion.apply(laid.blend.pose);
    Positions offsets(targets.positions.rows(), 3);
    for (size_t i = 0; i < targets.vertices.size(); ++i)
        offsets.row(static_cast<Eigen::Index>(i)) = targets.positions.row(static_cast<Eigen::Index>(i)) - blend.row(targets.vertices[i]);
    std::shared_ptr<const RegionCarry> carry;
    std::shared_ptr<const std::vector<char>> region;
    const CotangentLaplacian* laplacian = nullptr;  // set once, never reset: safe to read outside the lock
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        Impl& m = *impl_;
        if (!m.carry || m.vertices != targets.vertices) {
            // No border: on each piece with a handle the coordinates sum to 1 (one handle: a translation).
            if (!m.laplacian) m.laplacian = clampedCotangentLaplacian(d.reference, d.faces);
            auto reached = std::make_shared<const std::vector<char>>(piecesHolding(d.faces, V, targets.vertices));
            m.carry = std::make_shared<const RegionCarry>(*m.laplacian, *reached, targets.vertices, CarryOrder::BoundedBiharmonic);
            m.region = std::move(reached);
            m.vertices = targets.vertices;
        }
        carry = m.carry;
        region = m.region;
        laplacian = &*m.laplacian;
    }
    const Positions field = carry->carry(offsets);  // a back-substitution, outside the lock
    HandleFit out;
    out.fit = fit.fit;
    out.motion = fit.motion;  // mesh IK's rotation of its blend (the pose is in the targets' placement)
    out.weightsWorstShare = laid.blend.worstShare;
    out.pose = fit.pose;
    for (int v = 0; v < V; ++v)
        if ((*region)[static_cast<size_t>(v)]) out.pose.row(v) = blend.row(v) + field.row(v);
    // The rotations: each vertex's one-ring of the blend turned the way the pose turned it (ARAP's
    // local step), and the plate solved again for those turned one-rings, so that where the
    // handles swing a limb the blend's local shape swings with it.
    for (int round = 0; round < rotationRounds; ++round) {
        const std::vector<Eigen::Matrix3d> turns = cellRotations(*laplacian, blend, out.pose);
        const Positions turned = carry->fitLaplacian(turnedLaplacianChange(*laplacian, turns, blend), offsets);
        for (int v = 0; v < V; ++v)
            if ((*region)[static_cast<size_t>(v)]) out.pose.row(v) = blend.row(v) + turned.row(v);
    }
    measureHandles(model, targets, out);
    return out;
}

HandleFit carryHandlesThinPlate(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit, int rotationRounds) {
    return HandlePlate(model).carry(targets, fit, rotationRounds);
}

HandleFit fitHandlesThinPlate(const PoseModel& model, const VertexTargets& targets, const MeshIkOptions& ik,
                              const Eigen::VectorXd* start, const ProgressCallback& progress, const HandlePlate* plate) {
    const HandleFit fit = fitHandlesMeshIk(model, targets, ik, start, progress);
    return plate ? plate->carry(targets, fit) : carryHandlesThinPlate(model, targets, fit);
}

}  // namespace sdg
