// Posing unseen frames from markers, against ARAP, the rest and the whole-frame fit (see the header).
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/evaluation/marker_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Positions rowsOf(const Positions& x, const std::vector<int>& vertices) {
    Positions out(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = x.row(vertices[i]);
    return out;
}

double diagonalOf(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// rms and worst after the best rigid fit of `pose` onto `frame`; the markers' largest distance before it.
PoseError poseError(const Positions& pose, const Positions& frame, const std::vector<int>& markers, double diagonal) {
    PoseError e;
    const Eigen::VectorXd d = (kabsch(pose, frame).apply(pose) - frame).rowwise().norm();
    e.rms = std::sqrt(d.squaredNorm() / static_cast<double>(d.size())) / diagonal;
    e.worst = d.maxCoeff() / diagonal;
    if (!markers.empty()) e.handle = (rowsOf(pose, markers) - rowsOf(frame, markers)).rowwise().norm().maxCoeff() / diagonal;
    return e;
}

double medianOf(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double worstOf(const std::vector<double>& v) {
    double w = kNaN;
    for (double x : v)
        if (!std::isnan(x) && !(x <= w)) w = x;
    return w;
}

MarkerSummary summarise(const std::vector<MarkerFrameFit>& frames, PoseError MarkerFrameFit::*measure) {
    std::vector<double> rms, worst, handle;
    for (const MarkerFrameFit& f : frames) {
        rms.push_back((f.*measure).rms);
        worst.push_back((f.*measure).worst);
        handle.push_back((f.*measure).handle);
    }
    MarkerSummary s;
    s.median.rms = medianOf(rms);
    s.median.worst = medianOf(worst);
    s.median.handle = medianOf(handle);
    s.worst.rms = worstOf(rms);
    s.worst.worst = worstOf(worst);
    s.worst.handle = worstOf(handle);
    return s;
}

}  // namespace

PoseError::PoseError() : rms(kNaN), worst(kNaN), handle(kNaN) {}

std::vector<int> farthestPointMarkers(const Positions& rest, int count) {
    const Eigen::Index V = rest.rows();
    if (count < 1 || count > V)
        throw ParameterError("the number of markers must be in 1.." + std::to_string(V) + ", got " + std::to_string(count));
    std::vector<int> markers = {0};
    Eigen::VectorXd nearest = (rest.rowwise() - rest.row(0)).rowwise().squaredNorm();
    while (static_cast<int>(markers.size()) < count) {
        Eigen::Index next = 0;
        nearest.maxCoeff(&next);  // Eigen returns the first maximum: the lowest index on a tie
        markers.push_back(static_cast<int>(next));
        nearest = nearest.cwiseMin((rest.rowwise() - rest.row(next)).rowwise().squaredNorm());
    }
    return markers;
}

struct MarkerMeasure::Impl {
    const PoseModel* model = nullptr;
    MarkerFitSettings settings;
    Positions rest;
    double diagonal = 0;
    std::vector<Positions> laid;
    std::vector<int> ids;
    std::vector<Positions> floors;  // the whole-frame fits' poses
    LocalEditor editor;
    explicit Impl(const PoseModel& m) : model(&m), editor(m) {}
};

MarkerMeasure::MarkerMeasure(const PoseModel& model, const std::vector<Positions>& frames, std::vector<int> frameIds,
                             const MarkerFitSettings& settings)
    : impl_(std::make_unique<Impl>(model)) {
    Impl& m = *impl_;
    const Decomposition& d = model.decomposition();
    if (!(settings.falloff > 0) || !std::isfinite(settings.falloff))
        throw ParameterError("the markers' falloff must be finite and > 0 (the weights alone are measured too)");
    if (settings.arapIterations < 0) throw ParameterError("the ARAP iteration count must be >= 0");
    if (!frameIds.empty() && frameIds.size() != frames.size())
        throw ParameterError(std::to_string(frameIds.size()) + " frame ids for " + std::to_string(frames.size()) + " frames");
    if (frames.empty()) throw InputError("no frames to pose from markers");
    m.settings = settings;
    m.rest = d.normalization.toInput(d.reference);
    m.diagonal = diagonalOf(m.rest);
    if (!(m.diagonal > 0)) throw InputError("the rest mesh has no extent");
    m.ids = frameIds;
    if (m.ids.empty())
        for (size_t i = 0; i < frames.size(); ++i) m.ids.push_back(static_cast<int>(i));
    for (size_t i = 0; i < frames.size(); ++i) {
        const Positions& f = frames[i];
        if (f.rows() != m.rest.rows())
            throw InputError("frame " + std::to_string(m.ids[i]) + " has " + std::to_string(f.rows()) + " vertices, the decomposition " +
                             std::to_string(m.rest.rows()));
        if (!f.allFinite()) throw InputError("frame " + std::to_string(m.ids[i]) + " has coordinates that are not finite");
        m.laid.push_back(kabsch(f, m.rest).apply(f));
        m.floors.push_back(fitFrame(model, m.laid.back(), nullptr, settings.frameOptions).pose);
    }
}

MarkerMeasure::~MarkerMeasure() = default;
MarkerMeasure::MarkerMeasure(MarkerMeasure&&) noexcept = default;
MarkerMeasure& MarkerMeasure::operator=(MarkerMeasure&&) noexcept = default;

const Positions& MarkerMeasure::rest() const { return impl_->rest; }
const Positions& MarkerMeasure::laidFrame(int i) const { return impl_->laid.at(static_cast<size_t>(i)); }

MarkerFit MarkerMeasure::measure(const std::vector<int>& markers) const {
    const Impl& m = *impl_;
    if (markers.empty()) throw ParameterError("no markers");
    // ArapDeformer checks the vertices (range, repeats) before anything is fitted.
    const ArapDeformer arap(m.rest, m.model->decomposition().faces, markers);
    const int K = m.model->decomposition().componentCount();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(K);
    WeightFit fit(*m.model);
    const HandlePlate plate(*m.model);  // the same markers in every frame: one factorisation
    MarkerFit out;
    out.markers = markers;
    for (size_t i = 0; i < m.laid.size(); ++i) {
        const Positions& frame = m.laid[i];
        VertexTargets targets;
        targets.vertices = markers;
        targets.positions = rowsOf(frame, markers);
        MarkerFrameFit r;
        r.frame = m.ids[i];
        r.rest = poseError(m.rest, frame, markers, m.diagonal);
        r.arap = poseError(arap.deform(targets.positions, m.settings.arapIterations), frame, markers, m.diagonal);
        const HandleFit weightsAlone = fitHandles(*m.model, fit, targets, zero, m.settings.handleOptions);
        r.weights = poseError(weightsAlone.pose, frame, markers, m.diagonal);
        const HandleFit ik = fitHandlesMeshIk(*m.model, targets);
        r.ik = poseError(ik.pose, frame, markers, m.diagonal);
        const HandleFit platePose = plate.carry(targets, ik);
        r.fit = poseError(platePose.pose, frame, markers, m.diagonal);
        // fitHandlesLocally: the default fit's plate before its rotation rounds, then the local
        // edit from its blend, on one editor for every frame (its falloffs are cached).
        const HandleFit edit = editHandlesLocally(*m.model, m.editor, targets, zero, plate.carry(targets, ik, 0),
                                                  m.settings.falloff, m.settings.handleOptions);
        r.edit = poseError(edit.pose, frame, markers, m.diagonal);
        r.floor = poseError(m.floors[i], frame, markers, m.diagonal);
        out.frames.push_back(r);
    }
    out.rest = summarise(out.frames, &MarkerFrameFit::rest);
    out.arap = summarise(out.frames, &MarkerFrameFit::arap);
    out.weights = summarise(out.frames, &MarkerFrameFit::weights);
    out.edit = summarise(out.frames, &MarkerFrameFit::edit);
    out.fit = summarise(out.frames, &MarkerFrameFit::fit);
    out.ik = summarise(out.frames, &MarkerFrameFit::ik);
    out.floor = summarise(out.frames, &MarkerFrameFit::floor);
    return out;
}

}  // namespace sdg
