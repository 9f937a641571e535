#pragma once
// Reconstruction error metrics (docs/method.md section 8).
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// E_rms = 1000 ||A - A~||_F / sqrt(3 V F).
double ermsError(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed);
// KG = 100 ||A - A~||_F / ||A - E(A)||_F, E(A) = per-frame centroid of the original.
double kgError(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed);

struct StedOptions {
    double dt = 0.0003;      // temporal edge length, in units of the original frame 0 diameter
    double c = 9.144e-5;     // weight of the temporal part
    int halfWindow = 5;      // speed averaging window [f-4, f+5]
};

struct StedResult {
    double sted = 0;      // sqrt(spatial^2 + c^2 temporal^2)
    double spatial = 0;   // STED_s
    double temporal = 0;  // STED_t (0 for a single frame)
    double combined(double c) const;  // sqrt(spatial^2 + c^2 temporal^2) for another c
};

// STED (Vasa & Skala 2011) exactly as the authors' tool computes it.
StedResult sted(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                const Triangles& faces, const StedOptions& options = {});
// STED of several sequences one after the other (`ranges` over the frames; none: one sequence).
// Each sequence's STED is its own, sted() of its frames alone: STED_t within it, with its first
// frame's diameter and the speed window clipped to it. Pooled: STED_s and STED_t are the
// frame-weighted means over the sequences, STED is combined from them. One sequence: sted().
// `perSequence`, if given, receives each sequence's figures (one entry per range).
StedResult stedOfSequences(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                           const Triangles& faces, const std::vector<SequenceRange>& ranges,
                           const StedOptions& options = {}, std::vector<StedResult>* perSequence = nullptr);
// STED_s of every frame separately (for the per-frame timeline).
std::vector<double> stedSpatialPerFrame(const std::vector<Positions>& original,
                                        const std::vector<Positions>& reconstructed, const Triangles& faces);
// STED_s per vertex (mean over frames of the length-weighted standard deviation of the relative
// edge length change on the edges touching its closed 1-ring, as sted() computes it); the mean of
// the result is sted(...).spatial.
Eigen::VectorXd stedSpatialPerVertex(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                                     const Triangles& faces);

// Per-frame E_rms contribution: 1000 ||A_f - A~_f|| / sqrt(3 V).
std::vector<double> ermsPerFrame(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed);

}  // namespace sdg
