#pragma once
// Posing from markers (issue 30): how close a few marker vertices, given where an unseen frame
// has them, bring the components to that frame, against what needs no data at all.
//
// Each unseen frame (input units, the decomposition's vertex order) is first laid onto frame 0
// by its best rigid fit (Kabsch of the whole frame onto the reference in input units): the
// reference placement, where `fit --handles` takes its targets. The markers' targets are that
// frame's marker vertices. Seven poses are then measured against the laid frame:
//   rest     the rest pose (the reference, input units): the error of doing nothing;
//   arap     as-rigid-as-possible deformation of the rest with the markers as handles
//            (geometry/arap.h; no data);
//   weights  the handle fit of the weights alone (fitHandles from weights 0: `fit --handles
//            --falloff 0`);
//   edit     the default fit's plate before its rotation rounds (below) and then a local edit of
//            radius `falloff` from its blend, that plate beyond it (fitHandlesLocally: `fit
//            --handles --falloff R`);
//   fit      the default handle fit: mesh IK's weights, the rest carried like a thin plate over
//            the surface (fit/handle_plate.h, fitHandlesThinPlate: `fit --handles`);
//   ik       mesh IK's own pose (fit/mesh_ik.h, fitHandlesMeshIk: its gradient-domain carry);
//   floor    the fit to the whole frame, every vertex given (fitFrame: `fit --target`): what the
//            components can hold at best.
// Per pose and frame: rms, the root mean square vertex distance after the pose's best rigid fit
// onto the frame (Kabsch of the whole mesh); worst, the largest such distance; handle, the
// largest marker distance to its target before that fit (reference placement). All three as
// shares of the rest's bounding-box diagonal. Then the median and the worst over the frames.
//
// Markers: farthestPointMarkers, or vertex ids given (a marker file).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/geometry/arap.h"

namespace sdg {

class PoseModel;

// `count` markers by farthest-point sampling from vertex 0 over the mesh `rest`, Euclidean
// distance: vertex 0, then each time the vertex farthest from those chosen (the lowest index on a
// tie). Euclidean, not geodesic: defined on meshes of several pieces, and the same on every
// platform. ParameterError when count is not in 1 .. V.
std::vector<int> farthestPointMarkers(const Positions& rest, int count);

struct MarkerFitSettings {
    double falloff = kDragFalloff;                       // the edit pose's radius (> 0)
    WeightFitOptions handleOptions = handleFitOptions();  // weights and edit: `fit --handles --falloff`'s
    WeightFitOptions frameOptions = WeightFitOptions{};    // floor: `fit --target`'s
    int arapIterations = kArapIterations;
};

// Shares of the rest's diagonal (see the header comment); NaN when not measured.
struct PoseError {
    double rms, worst, handle;
    PoseError();
};

struct MarkerFrameFit {
    int frame = -1;  // the caller's frame index
    PoseError rest, arap, weights, edit, fit, ik, floor;
};

// Median and worst over the frames, per measure.
struct MarkerSummary {
    PoseError median, worst;
};

struct MarkerFit {
    std::vector<int> markers;
    std::vector<MarkerFrameFit> frames;
    MarkerSummary rest, arap, weights, edit, fit, ik, floor;
};

// The frames are laid onto frame 0 and fitted whole (the floor, which needs no markers) once;
// each measure() then poses them from one set of markers.
class MarkerMeasure {
public:
    // `frames`: unseen frames in input units (InputError for a wrong vertex count or a value
    // that is not finite); `frameIds`: what the results call them (empty: 0, 1, ...). Keeps a
    // reference to the model.
    MarkerMeasure(const PoseModel& model, const std::vector<Positions>& frames, std::vector<int> frameIds = {},
                  const MarkerFitSettings& settings = {});
    ~MarkerMeasure();
    MarkerMeasure(MarkerMeasure&&) noexcept;
    MarkerMeasure& operator=(MarkerMeasure&&) noexcept;

    // ParameterError for no marker, a vertex out of range or repeated.
    MarkerFit measure(const std::vector<int>& markers) const;

    const Positions& rest() const;  // the reference in input units: the markers' mesh
    // Frame i laid onto frame 0 (input units).
    const Positions& laidFrame(int i) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
