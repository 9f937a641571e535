// Reconstruction error metrics (docs/method.md section 8).
//
// STED follows the authors' command-line tool; the variant below was pinned against the values it
// prints (data/sted/expected.json, agreement better than 2e-10 relative):
// - spatial: per frame and vertex v, the edges with at least one end point in the closed 1-ring
//   {v} + N(v) (not only the edges among ring vertices, not only the star of v); the population
//   standard deviation of ed_e = (l_e - l~_e) / l_e weighted by the original length l_e, with
//   the weighted mean subtracted and normalised by sum l_e; STED_s = mean over vertices, frames.
// - temporal: tau = sqrt(|p^{f-1} - p^f|^2 / D^2 + dt^2), D = diameter of original frame 0 for
//   both sequences; the speed average runs over g in [f - (h-1), f + h] (h = 5: [f-4, f+5])
//   clipped to 1..F-1; STED_t = mean over vertices and frames 1..F-1 of |tau~ - tau| / sbar.
#include "sparsedg/evaluation/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/sequence_ranges.h"

namespace sdg {

namespace {

void checkShapes(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed) {
    if (original.empty()) throw ParameterError("metrics: the original sequence has no frames");
    if (original.size() != reconstructed.size())
        throw ParameterError("metrics: " + std::to_string(original.size()) + " original frames but " +
                             std::to_string(reconstructed.size()) + " reconstructed frames");
    const Eigen::Index vertices = original[0].rows();
    for (size_t f = 0; f < original.size(); ++f) {
        if (original[f].rows() != vertices || reconstructed[f].rows() != vertices)
            throw ParameterError("metrics: frame " + std::to_string(f) + " has " +
                                 std::to_string(original[f].rows()) + " original and " +
                                 std::to_string(reconstructed[f].rows()) + " reconstructed vertices, expected " +
                                 std::to_string(vertices));
    }
}

// Unique edges and, per vertex, the edges touching its closed 1-ring (the STED neighbourhood).
struct RingEdges {
    std::vector<std::array<int, 2>> edges;
    std::vector<std::vector<int>> ofVertex;
};

RingEdges ringEdges(const Triangles& faces, int vertices) {
    RingEdges r;
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const int a = faces(t, k), b = faces(t, (k + 1) % 3);
            if (a < 0 || a >= vertices || b < 0 || b >= vertices)
                throw ParameterError("metrics: face " + std::to_string(t) + " refers to a vertex outside 0.." +
                                     std::to_string(vertices - 1));
            if (a != b) r.edges.push_back({std::min(a, b), std::max(a, b)});
        }
    }
    std::sort(r.edges.begin(), r.edges.end());
    r.edges.erase(std::unique(r.edges.begin(), r.edges.end()), r.edges.end());

    std::vector<std::vector<int>> incident(vertices), neighbours(vertices);
    for (int e = 0; e < static_cast<int>(r.edges.size()); ++e) {
        const auto [a, b] = r.edges[e];
        incident[a].push_back(e);
        incident[b].push_back(e);
        neighbours[a].push_back(b);
        neighbours[b].push_back(a);
    }
    // Stamps instead of sets: each ring collects every touching edge exactly once.
    std::vector<int> stamp(r.edges.size(), -1);
    r.ofVertex.resize(vertices);
    for (int v = 0; v < vertices; ++v) {
        auto collect = [&](int u) {
            for (int e : incident[u]) {
                if (stamp[e] != v) {
                    stamp[e] = v;
                    r.ofVertex[v].push_back(e);
                }
            }
        };
        collect(v);
        for (int u : neighbours[v]) collect(u);
    }
    return r;
}

// Mean over vertices of the length-weighted standard deviation of ed in one frame; each vertex's
// added to `perVertex` when given.
double spatialFrame(const Positions& original, const Positions& reconstructed, const RingEdges& rings,
                    double* perVertex = nullptr) {
    const size_t edgeCount = rings.edges.size();
    std::vector<double> length(edgeCount), ed(edgeCount);
    for (size_t e = 0; e < edgeCount; ++e) {
        const auto [a, b] = rings.edges[e];
        length[e] = (original.row(a) - original.row(b)).norm();
        const double distorted = (reconstructed.row(a) - reconstructed.row(b)).norm();
        // A zero-length original edge has weight 0; skip it rather than let 0 * inf poison the sum.
        ed[e] = length[e] > 0 ? (length[e] - distorted) / length[e] : 0.0;
    }
    double total = 0;
    for (size_t v = 0; v < rings.ofVertex.size(); ++v) {
        const auto& ring = rings.ofVertex[v];
        double weight = 0, weightedSum = 0;
        for (int e : ring) {
            weight += length[e];
            weightedSum += length[e] * ed[e];
        }
        if (weight <= 0) continue;  // isolated vertex: no edges, deviation 0
        const double mean = weightedSum / weight;
        double variance = 0;
        for (int e : ring) variance += length[e] * (ed[e] - mean) * (ed[e] - mean);
        const double deviation = std::sqrt(variance / weight);
        total += deviation;
        if (perVertex) perVertex[v] += deviation;
    }
    return rings.ofVertex.empty() ? 0.0 : total / static_cast<double>(rings.ofVertex.size());
}

std::vector<double> spatialPerFrame(const std::vector<Positions>& original,
                                    const std::vector<Positions>& reconstructed, const Triangles& faces) {
    checkShapes(original, reconstructed);
    const RingEdges rings = ringEdges(faces, static_cast<int>(original[0].rows()));
    const int frames = static_cast<int>(original.size());
    std::vector<double> perFrame(frames);
#pragma omp parallel for schedule(dynamic)
    for (int f = 0; f < frames; ++f) perFrame[f] = spatialFrame(original[f], reconstructed[f], rings);
    return perFrame;
}

// Largest vertex-vertex distance (exact, O(V^2); max is order independent, so threads are safe).
double diameter(const Positions& x) {
    const Eigen::Index n = x.rows();
    double best = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(max : best)
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = i + 1; j < n; ++j) best = std::max(best, (x.row(i) - x.row(j)).squaredNorm());
    }
    return std::sqrt(best);
}

// tau_v^f for f = 1..F-1 (index f-1), in units of the diameter `D`.
Eigen::MatrixXd temporalEdgeLengths(const std::vector<Positions>& frames, double D, double dt) {
    const Eigen::Index vertices = frames[0].rows();
    Eigen::MatrixXd tau(static_cast<Eigen::Index>(frames.size()) - 1, vertices);
    for (size_t f = 1; f < frames.size(); ++f) {
        for (Eigen::Index v = 0; v < vertices; ++v) {
            const double moved = (frames[f - 1].row(v) - frames[f].row(v)).squaredNorm();
            tau(static_cast<Eigen::Index>(f) - 1, v) = std::sqrt(moved / (D * D) + dt * dt);
        }
    }
    return tau;
}

double temporal(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                const StedOptions& options) {
    const int frames = static_cast<int>(original.size());
    if (frames < 2) return 0.0;
    if (options.dt <= 0) throw ParameterError("STED: dt must be positive");
    if (options.halfWindow < 1) throw ParameterError("STED: the speed window half-width must be at least 1");
    const double D = diameter(original[0]);
    if (!(D > 0)) throw ParameterError("STED: the original first frame has zero diameter");
    const Eigen::MatrixXd tau = temporalEdgeLengths(original, D, options.dt);
    const Eigen::MatrixXd tauRec = temporalEdgeLengths(reconstructed, D, options.dt);
    const Eigen::Index vertices = tau.cols();
    double total = 0;
    for (int f = 1; f < frames; ++f) {
        const int first = std::max(1, f - (options.halfWindow - 1));
        const int last = std::min(frames - 1, f + options.halfWindow);
        const Eigen::RowVectorXd speed = tau.middleRows(first - 1, last - first + 1).colwise().mean();
        for (Eigen::Index v = 0; v < vertices; ++v)
            total += std::abs(tauRec(f - 1, v) - tau(f - 1, v)) / speed(v);
    }
    return total / (static_cast<double>(frames - 1) * static_cast<double>(vertices));
}

}  // namespace

double ermsError(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed) {
    checkShapes(original, reconstructed);
    double squared = 0;
    for (size_t f = 0; f < original.size(); ++f) squared += (original[f] - reconstructed[f]).squaredNorm();
    const double count = 3.0 * static_cast<double>(original[0].rows()) * static_cast<double>(original.size());
    return count > 0 ? 1000.0 * std::sqrt(squared / count) : 0.0;
}

double kgError(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed) {
    checkShapes(original, reconstructed);
    double error = 0, spread = 0;
    for (size_t f = 0; f < original.size(); ++f) {
        error += (original[f] - reconstructed[f]).squaredNorm();
        if (original[f].rows() > 0)
            spread += (original[f].rowwise() - original[f].colwise().mean()).squaredNorm();
    }
    if (error == 0) return 0.0;
    return spread > 0 ? 100.0 * std::sqrt(error / spread) : INFINITY;
}

std::vector<double> ermsPerFrame(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed) {
    checkShapes(original, reconstructed);
    std::vector<double> perFrame(original.size(), 0.0);
    const double count = 3.0 * static_cast<double>(original[0].rows());
    if (count == 0) return perFrame;
    for (size_t f = 0; f < original.size(); ++f)
        perFrame[f] = 1000.0 * std::sqrt((original[f] - reconstructed[f]).squaredNorm() / count);
    return perFrame;
}

double StedResult::combined(double c) const { return std::sqrt(spatial * spatial + c * c * temporal * temporal); }

std::vector<double> stedSpatialPerFrame(const std::vector<Positions>& original,
                                        const std::vector<Positions>& reconstructed, const Triangles& faces) {
    return spatialPerFrame(original, reconstructed, faces);
}

Eigen::VectorXd stedSpatialPerVertex(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                                     const Triangles& faces) {
    checkShapes(original, reconstructed);
    const int vertices = static_cast<int>(original[0].rows());
    const RingEdges rings = ringEdges(faces, vertices);
    Eigen::VectorXd perVertex = Eigen::VectorXd::Zero(vertices);
    // Frames in order: the sums are the same at any thread count.
    for (size_t f = 0; f < original.size(); ++f) spatialFrame(original[f], reconstructed[f], rings, perVertex.data());
    return perVertex / static_cast<double>(original.size());
}

StedResult sted(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                const Triangles& faces, const StedOptions& options) {
    const std::vector<double> perFrame = spatialPerFrame(original, reconstructed, faces);
    StedResult result;
    for (double s : perFrame) result.spatial += s;
    result.spatial /= static_cast<double>(perFrame.size());
    result.temporal = temporal(original, reconstructed, options);
    result.sted = result.combined(options.c);
    return result;
}

StedResult stedOfSequences(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                           const Triangles& faces, const std::vector<SequenceRange>& ranges, const StedOptions& options,
                           std::vector<StedResult>* perSequence) {
    checkShapes(original, reconstructed);
    const std::string problem = rangeInconsistency(ranges, static_cast<int>(original.size()));
    if (!problem.empty()) throw ParameterError("STED: " + problem);
    if (perSequence) perSequence->clear();
    if (ranges.size() <= 1) {
        const StedResult whole = sted(original, reconstructed, faces, options);
        if (perSequence && !ranges.empty()) perSequence->push_back(whole);
        return whole;
    }
    StedResult pooled;
    for (const SequenceRange& r : ranges) {
        const auto first = static_cast<std::ptrdiff_t>(r.firstFrame), end = first + r.frameCount;
        const std::vector<Positions> o(original.begin() + first, original.begin() + end);
        const std::vector<Positions> x(reconstructed.begin() + first, reconstructed.begin() + end);
        const StedResult own = sted(o, x, faces, options);
        pooled.spatial += r.frameCount * own.spatial;
        pooled.temporal += r.frameCount * own.temporal;
        if (perSequence) perSequence->push_back(own);
    }
    pooled.spatial /= static_cast<double>(original.size());
    pooled.temporal /= static_cast<double>(original.size());
    pooled.sted = pooled.combined(options.c);
    return pooled;
}

}  // namespace sdg
