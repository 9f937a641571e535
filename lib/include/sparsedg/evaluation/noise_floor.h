#pragma once
// The noise floor of a sequence, per element, estimated from the data (issue 31): how much an
// element's features jitter from frame to frame, against how much they move. A capture's
// vertices carry measurement noise that a skinned or simulated sequence does not; a component
// whose value on an element is below that element's jitter cannot be told from noise there.
//
// The estimate: per feature coordinate, the second differences over time within each sequence,
// d_f = x_{f+1} - 2 x_f + x_{f-1}. Smooth motion makes them small; independent noise of standard
// deviation s gives them variance 6 s^2. Their median absolute deviation (x 1.4826, about zero:
// the motion's acceleration changes sign) ignores the frames of fast motion, the median being
// robust to up to half of the frames. s = 1.4826 median|d| / sqrt(6); an element's noise is
// sqrt(sum of s^2 over its b coordinates), the RMS length of its noise vector, in the units of
// its features. Fast motion has large second differences too, but smooth over the mesh, and
// noise does not: with the elements' neighbours, d is taken less the neighbours' mean d (a
// spatial high-pass; independent noise then has variance 6 s^2 (1 + 1 / degree)), which leaves
// the noise and removes most of the motion's acceleration. Noise correlated over time (a smoothed
// capture) or over neighbours (deformation gradients of triangles that share vertices) reads
// lower than it is.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"  // SequenceRange

namespace sdg {

struct PreparedSequence;
struct DecompositionSettings;

struct NoiseFloor {
    Eigen::VectorXd noise;   // per element: RMS length of its jitter (units of its features)
    Eigen::VectorXd motion;  // per element: RMS length of its features' deviation from their mean over frames
    // Over the elements: medians of noise and motion, and of noise / motion (elements that do not
    // move, motion 0, left out); the share of elements whose noise is at least a third of their
    // motion (their motion is less than 3 noise floors: within the jitter, or near it), counting
    // only noise above kNegligibleNoise times the median motion.
    double medianNoise = 0, medianMotion = 0, medianRatio = 0, noisyShare = 0;
    int elementCount() const { return static_cast<int>(noise.size()); }
    bool empty() const { return noise.size() == 0; }
};

// The share a noisy element's motion is within: motion < kNoisyMotion x noise.
constexpr double kNoisyMotion = 3.0;
// Noise below this share of the median element's motion is round-off, not a noisy element.
constexpr double kNegligibleNoise = 1e-3;

// The noise floor of the data matrix X (one row per frame, b numbers per element, element i in
// columns b i .. b i + b - 1). `sequences`: second differences never cross from one to the next
// (none: one sequence). `neighbours` (one list per element, or null: none): the spatial
// high-pass above. Fewer than 3 frames in every sequence: noise 0.
NoiseFloor estimateNoiseFloor(const Eigen::MatrixXd& X, int blockSize, const std::vector<SequenceRange>& sequences = {},
                              const ElementAdjacency* neighbours = nullptr);

// The noise floor of `prepared`'s frames as `settings.method`'s representation sees them: its
// features relative to frame 0 (rotation vectors lifted when a rotation nears pi, as
// solveDecomposition does, and the sliver guard applied), in feature units; the neighbours are
// the representation's adjacency (triangles sharing an edge, vertices joined by one).
NoiseFloor featureNoiseFloor(const PreparedSequence& prepared, const DecompositionSettings& settings);

// The noise floor of the vertex positions of `prepared` (b = 3; neighbours: vertices joined by
// an edge), in input units (the units of componentDisplacement in pose/component_motion.h).
NoiseFloor vertexNoiseFloor(const PreparedSequence& prepared);

// Noisy, as captures can be, when the median element's jitter is above 1% of its motion
// (medianRatio > kLocalityFraction): the 1% thresholds of the locality measures
// (evaluation/locality.h) then lie within the data's own noise, and only the measures above the
// noise floor (evaluation/noise_locality.h) tell motion from noise. `sparsedg info` asks it of the
// vertex floor: measured there (docs/quality.md "Noise on captures"), skinned dembones-bone 0.000
// (every 10th frame of it 0.006), captured-jump 0.002, creature-noisy and cloth-figure (noise
// added) 0.068 and 0.090. The deformation gradients' floor grows with coarse sampling in time and
// small triangles as well (0.026 for every 10th frame of dembones-bone, 0.036 for captured-jump).
bool looksLikeCapture(const NoiseFloor& floor);

}  // namespace sdg
