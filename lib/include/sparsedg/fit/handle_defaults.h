#pragma once
// The defaults of a fit to a few handles, in one place: `sparsedg fit --handles`, the studio's
// Drag tool, Python's Result.fit and evaluate's drag measure all start from these.

namespace sdg {

// The stillness term of a handle fit (WeightFitOptions::stillness), relaxed until the handles
// are within kHandleReach (0.1% of the bounding box's longest side): handleFitOptions().
inline constexpr double kHandleStillness = 10.0;
inline constexpr double kHandleReach = 1e-3;

// A local edit's pull of its weight change towards none (WeightFitOptions::mu, at least this, in
// the fit's units: squared handle distances over the longest side, weights in their training
// range, within [-1, 1]): a change of a whole training range costs what a handle 0.3% of the size
// off costs. Inside a falloff the masked components are nearly alike; without it a drag on the
// studio's example bought the last few percent of the handle's way with changes of -710 and +61
// that cancel at the handle and stretch its neighbours' edges 5.9 times; with it the change stays
// within 15 and the offsets carry the rest (docs/quality.md, "Local control").
inline constexpr double kLocalEditPull = 1e-5;

// How far a drag reaches by default (a local edit's falloff, a share of the rest pose's
// bounding-box diagonal): a fifth of the diagonal, a limb's part on a figure (docs/quality.md,
// "Local control"). 0: the weights alone.
inline constexpr double kDragFalloff = 0.2;
// A falloff that says "from the data": each drag's reach is DataReach::radius of its vertex
// (fit/data_reach.h: as far as what the components that move the vertex move), kDragFalloff
// where no component moves it (`fit --falloff auto`, `evaluate --drag-falloff auto`). Not the
// default: on the drag measure it reaches farther than the brush and the far mesh deforms with it
// (docs/quality.md, "Local control").
inline constexpr double kDataFalloff = -1.0;
// A local edit's radius past every geodesic distance on a mesh (a hundred diagonals): its carry
// covers each mesh piece that holds a handle, with no border, as the default handle fit's thin
// plate does (fit/handle_plate.h); the studio's Fit to Markers stores that plate as such an edit.
inline constexpr double kWholeSurfaceFalloff = 100.0;

}  // namespace sdg
