#pragma once
// A displacement given at a few vertices, carried over a region of the surface like a membrane
// (harmonic) or a thin plate (biharmonic), the rest of the mesh held still: the field u with
// u = the given values at the points, u = 0 outside the region, and L u = 0 (harmonic) or
// L M^-1 L u = 0 (biharmonic) at the region's other vertices, L the clamped cotangent Laplacian
// and M its lumped masses (geometry/cotangent_laplacian.h). What a local edit's offsets do
// (fit/local_editor.h): they land exactly at the points and fade to nothing at the region's border.
//
// The harmonic carry obeys the maximum principle: its weights are non-negative, so every vertex's
// value is a blend of the points' with non-negative coefficients that sum to at most 1, and no
// vertex moves farther than the farthest point does (overlapping points never bulge). But it is
// pointed at the points: a membrane pulled at one vertex forms a tent (in the continuum a log
// singularity), and it meets the border at an angle, so a pose shows a crease at each handle. The
// biharmonic carry is smooth at the points and fades out flat at the border, but may overshoot
// between points. The bounded biharmonic carry keeps both: each point's biharmonic coordinate
// (1 at it, 0 at the other points and outside the region), cut off below 0 and, where they sum
// past 1, scaled back to a sum of 1, blends the points' values: coefficients >= 0 summing to at
// most 1 again (the maximum principle by construction), exact at the points (there the
// coordinates are 1 and 0), and smooth wherever no coordinate is cut (measured in
// docs/quality.md, "Posing from markers"). A part of the region without a border (a whole mesh
// part within it) moves with its points (one point: a translation).
//
// The system over the region's free vertices is factored once (Eigen's SimplicialLDLT) in the
// constructor (the bounded carry also solves for its P coordinates there); carry() is one
// back-substitution (bounded: a blend of P coordinates per vertex). Serial and in a fixed order:
// the same bits.
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/cotangent_laplacian.h"

namespace sdg {

enum class CarryOrder { Harmonic, Biharmonic, BoundedBiharmonic };

class RegionCarry {
public:
    // `inRegion`: per vertex, non-zero where the field may be non-zero. `points`: distinct
    // vertices inside the region, where the values are given. ParameterError for a size
    // mismatch, or a point out of range, repeated or outside the region.
    RegionCarry(const CotangentLaplacian& laplacian, const std::vector<char>& inRegion, std::vector<int> points,
                CarryOrder order = CarryOrder::Harmonic);
    ~RegionCarry();
    RegionCarry(RegionCarry&&) noexcept;
    RegionCarry& operator=(RegionCarry&&) noexcept;

    // The field at every vertex (V x 3) for `values` (one row per point, in the constructor's order).
    Positions carry(const Positions& values) const;
    // Biharmonic orders (ParameterError for the harmonic one): the field u with u = `values` at
    // the points and 0 outside the region whose Laplacian comes closest to `target` (V x 3, in
    // L's form) in the lumped masses' inverse norm, |M^-1/2 (L u - target)|^2: L M^-1 L u =
    // L M^-1 target at the free vertices. A target of 0 gives the plain biharmonic field
    // (carry() of the Biharmonic order). One back-substitution.
    Positions fitLaplacian(const Positions& target, const Positions& values) const;
    const std::vector<int>& points() const;
    CarryOrder order() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
