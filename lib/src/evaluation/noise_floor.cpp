// The noise floor of a sequence (see the header).
#include "sparsedg/evaluation/noise_floor.h"

#include <algorithm>
#include <cmath>

#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/locality.h"  // kLocalityFraction
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/geometry/rotation_lifting.h"

namespace sdg {

namespace {

// 1.4826 median|d|: the standard deviation of normal d from its median absolute deviation.
constexpr double kMadToSigma = 1.4826;

double medianOf(std::vector<double>& values) {
    if (values.empty()) return 0;
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
    double m = values[mid];
    if (values.size() % 2 == 0) m = 0.5 * (m + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
    return m;
}

}  // namespace

NoiseFloor estimateNoiseFloor(const Eigen::MatrixXd& X, int blockSize, const std::vector<SequenceRange>& sequences,
                              const ElementAdjacency* neighbours) {
    const int F = static_cast<int>(X.rows());
    const int b = std::max(1, blockSize);
    const int n = static_cast<int>(X.cols()) / b;
    NoiseFloor result;
    result.noise = Eigen::VectorXd::Zero(n);
    result.motion = Eigen::VectorXd::Zero(n);
    // Interior frames of each sequence: f with f - 1 and f + 1 in the same sequence.
    std::vector<int> interior;
    for (const SequenceRange& r : sequenceRangesOrWhole(sequences, F))
        for (int f = r.firstFrame + 1; f + 1 < r.firstFrame + r.frameCount; ++f) interior.push_back(f);
    const int T = static_cast<int>(interior.size());
    // Second differences of every number at every interior frame (T x columns).
    Eigen::MatrixXd D(T, X.cols());
    for (int j = 0; j < T; ++j) {
        const int f = interior[static_cast<size_t>(j)];
        D.row(j) = X.row(f + 1) - 2 * X.row(f) + X.row(f - 1);
    }
    const bool spatial = neighbours && static_cast<int>(neighbours->size()) == n;
    std::vector<double> d(static_cast<size_t>(T));
    for (int i = 0; i < n; ++i) {
        const std::vector<int>* around = spatial ? &(*neighbours)[static_cast<size_t>(i)] : nullptr;
        const int degree = around ? static_cast<int>(around->size()) : 0;
        // Independent noise: the neighbours' mean has variance 1 / degree of one element's.
        const double spread = 6.0 * (degree > 0 ? 1.0 + 1.0 / degree : 1.0);
        double variance = 0, motion = 0;
        for (int c = 0; c < b; ++c) {
            const int column = b * i + c;
            for (int j = 0; j < T; ++j) {
                double value = D(j, column);
                if (degree > 0) {
                    double mean = 0;
                    for (int u : *around) mean += D(j, b * u + c);
                    value -= mean / degree;
                }
                d[static_cast<size_t>(j)] = std::abs(value);
            }
            const double sigma = kMadToSigma * medianOf(d) / std::sqrt(spread);
            variance += sigma * sigma;
            if (F > 0) {
                const double mean = X.col(column).mean();
                motion += (X.col(column).array() - mean).square().sum() / F;
            }
        }
        result.noise(i) = std::sqrt(variance);
        result.motion(i) = std::sqrt(motion);
    }
    if (n == 0) return result;
    std::vector<double> noise(result.noise.data(), result.noise.data() + n);
    std::vector<double> motion(result.motion.data(), result.motion.data() + n);
    std::vector<double> ratio;
    result.medianNoise = medianOf(noise);
    result.medianMotion = medianOf(motion);
    // Jitter a thousand times below the typical element's motion is round-off (float32 storage
    // rounds at 1e-7 of the coordinates), not noise, even where an element does not move.
    const double negligible = kNegligibleNoise * result.medianMotion;
    int noisy = 0;
    for (int i = 0; i < n; ++i) {
        if (result.motion(i) > 0) ratio.push_back(result.noise(i) / result.motion(i));
        if (result.motion(i) < kNoisyMotion * result.noise(i) && result.noise(i) > negligible) ++noisy;
    }
    result.medianRatio = medianOf(ratio);
    result.noisyShare = static_cast<double>(noisy) / n;
    return result;
}

NoiseFloor featureNoiseFloor(const PreparedSequence& prepared, const DecompositionSettings& settings) {
    const Representation& representation = representationOf(settings.method);
    Eigen::MatrixXd X = representation.features(prepared.frames, prepared.frames.at(0), prepared.faces, settings.stretch);
    // A rotation vector wrapping around pi jumps by 2 pi between frames: lifted, as the
    // decomposition lifts it (the median would ignore a few such frames, not a limb that stays there).
    const bool lift = settings.rotationLifting == Toggle::On ||
                      (settings.rotationLifting == Toggle::Auto && !settings.solver.compat &&
                       maxRotationAngle(X) > 0.9 * M_PI);  // decomposition.cpp's kAutoLiftingAngle
    if (representation.hasRotations() && lift)
        RotationLifting(prepared.faces).liftSequence(X, sequenceStarts(prepared.sequences));
    Decomposition shape;
    shape.settings = settings;
    shape.faces = prepared.faces;
    shape.reference = prepared.frames.at(0);
    shape.sliverGuard().apply(X);
    const ElementAdjacency neighbours = representation.adjacency(prepared.faces, static_cast<int>(prepared.frames[0].rows()));
    return estimateNoiseFloor(X, representation.blockSize(), prepared.sequences, &neighbours);
}

NoiseFloor vertexNoiseFloor(const PreparedSequence& prepared) {
    const int F = static_cast<int>(prepared.frames.size());
    const int V = F ? static_cast<int>(prepared.frames[0].rows()) : 0;
    Eigen::MatrixXd X(F, 3 * V);
    for (int f = 0; f < F; ++f) {
        const Positions x = prepared.normalization.toInput(prepared.frames[static_cast<size_t>(f)]);
        X.row(f) = Eigen::Map<const Eigen::RowVectorXd>(x.data(), x.size());
    }
    const ElementAdjacency neighbours = vertexAdjacency(prepared.faces, V);
    return estimateNoiseFloor(X, 3, prepared.sequences, &neighbours);
}

bool looksLikeCapture(const NoiseFloor& floor) { return floor.medianRatio > kLocalityFraction; }

}  // namespace sdg
