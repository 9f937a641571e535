#pragma once
// As-rigid-as-possible surface deformation (Sorkine & Alexa 2007, "As-Rigid-As-Possible Surface
// Modeling"): the positions x that minimise
//     E(x) = sum_i sum_{j in N(i)} w_ij |(x_i - x_j) - R_i (p_i - p_j)|^2
// over the free vertices and the per-vertex rotations R_i, with the handle vertices held at
// their targets (p the rest positions). It knows nothing of any data: the baseline that the
// marker measure (evaluation/marker_fit.h) compares the components with.
//
// Weights: w_ij = (cot a + cot b) / 2 over the angles opposite the edge, each cotangent clamped
// to [0, kArapMaxCotangent]: an obtuse angle contributes nothing (a negative weight would make a
// cell's energy reward stretching that edge), a sliver's near-zero angle no more than a 0.57 degree
// angle would; triangles of zero area contribute nothing. Every non-degenerate triangle keeps at
// least two of its edges weighted (it has at most one angle of 90 degrees or more), so the
// weights connect what the triangles connect.
//
// A part of the mesh (connected by weighted edges) without a handle has nothing to fix its
// place: its lowest-numbered vertex is held where the start has it (pinned()), so the part stays
// as it starts (at rest by default). The system over the free vertices is factored once
// (Eigen's SimplicialLDLT) in the constructor; deform() iterates local steps (each cell's best
// rotation: SVD of its covariance, the reflection fixed by flipping the axis of the smallest
// singular value) and global steps (one back-substitution per coordinate). Serial and in a
// fixed order: the same input gives the same bits.
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/cotangent_laplacian.h"

namespace sdg {

inline constexpr double kArapMaxCotangent = CotangentLaplacian::kMaxCotangent;  // geometry/cotangent_laplacian.h
inline constexpr int kArapIterations = 50;

class ArapDeformer {
public:
    // `handles`: distinct vertices in 0 .. V - 1, at least one. Throws ParameterError for bad
    // handles or faces, InputError when the rest positions are not finite.
    ArapDeformer(const Positions& rest, const Triangles& faces, std::vector<int> handles);
    ~ArapDeformer();
    ArapDeformer(ArapDeformer&&) noexcept;
    ArapDeformer& operator=(ArapDeformer&&) noexcept;

    // `handleTargets`: one row per handle, in the order the constructor got them. `start`: the
    // positions the first local step measures (V x 3; default the rest); the handles are set to
    // their targets first. `energies`, when given, receives E before the first iteration and
    // after each (iterations + 1 values; never increasing, up to rounding).
    Positions deform(const Positions& handleTargets, int iterations = kArapIterations, const Positions* start = nullptr,
                     std::vector<double>* energies = nullptr) const;

    // E(x) with each cell's best rotation.
    double energy(const Positions& x) const;

    const std::vector<int>& handles() const;
    // The vertices held where the start has them: one per part without a handle (ascending).
    const std::vector<int>& pinned() const;
    // w_ij of edge (i, j), 0 when i and j share no triangle.
    double weight(int i, int j) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
