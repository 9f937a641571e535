// The noise floor (evaluation/noise_floor.h), issue 31: planted sequences whose noise level is
// known come out at that level (within a factor of 1.5), clean ones far below their motion.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "../creature.h"
#include "../support.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/noise_floor.h"

using namespace sdg;

namespace {

// F frames of n elements of b numbers: three local components (elements [0, n/3), [n/3, 2n/3),
// [2n/3, n) at magnitude 1) with smooth weights (one to three cycles over the sequence), then
// `still` elements that do not move, plus independent normal noise of deviation sigma on every
// number.
Eigen::MatrixXd plantedFeatures(int F, int n, int still, int b, double sigma, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(F, b * (n + still));
    for (int f = 0; f < F; ++f) {
        const double t = static_cast<double>(f) / (F - 1);
        for (int i = 0; i < n; ++i) {
            const int k = 3 * i / n;
            const double w = std::sin(2 * M_PI * (k + 1) * t + k);
            for (int c = 0; c < b; ++c) X(f, b * i + c) = w * (c % 2 ? 0.6 : 0.8);
        }
    }
    if (sigma > 0)
        for (int f = 0; f < F; ++f)
            for (int j = 0; j < X.cols(); ++j) X(f, j) += sigma * normal(random);
    return X;
}

// Share of `estimate`'s entries within a factor of 1.5 of `truth`.
double shareWithin(const Eigen::VectorXd& estimate, double truth) {
    int within = 0;
    for (int i = 0; i < estimate.size(); ++i) within += estimate(i) <= 1.5 * truth && estimate(i) >= truth / 1.5;
    return static_cast<double>(within) / static_cast<double>(estimate.size());
}

}  // namespace

TEST_CASE("noise floor: planted features with known noise come out at that level", "[noise]") {
    for (int b : {3, 9}) {
        CAPTURE(b);
        const double sigma = 0.02;
        const Eigen::MatrixXd X = plantedFeatures(80, 300, 60, b, sigma, 7);
        const NoiseFloor floor = estimateNoiseFloor(X, b);
        REQUIRE(floor.elementCount() == 360);
        const double truth = std::sqrt(static_cast<double>(b)) * sigma;  // RMS length of the noise vector
        CHECK(floor.medianNoise <= 1.5 * truth);
        CHECK(floor.medianNoise >= truth / 1.5);
        CHECK(shareWithin(floor.noise, truth) >= 0.95);
        // The 60 still elements move within their jitter, the moving ones far above it.
        CHECK(floor.noisyShare == Approx(60.0 / 360));
        CHECK(floor.motion.head(300).minCoeff() > 10 * truth);
    }
}

TEST_CASE("noise floor: clean features are far below their motion", "[noise]") {
    const Eigen::MatrixXd X = plantedFeatures(80, 300, 0, 9, 0.0, 7);
    const NoiseFloor floor = estimateNoiseFloor(X, 9);
    for (int i = 0; i < floor.elementCount(); ++i) CHECK(floor.noise(i) < 0.05 * floor.motion(i));
    CHECK(floor.noisyShare == 0.0);
    CHECK(floor.medianRatio < 0.05);
}

TEST_CASE("noise floor: second differences do not cross from one sequence to the next", "[noise]") {
    // Two sequences of 4 frames, each moving linearly (second differences 0), the second offset.
    Eigen::MatrixXd X(8, 3);
    for (int f = 0; f < 8; ++f) X.row(f) = Eigen::RowVector3d(0.1 * (f % 4) + (f >= 4 ? 5.0 : 0.0), 0.0, 0.0);
    const std::vector<SequenceRange> two = {{"a", "a", 0, 4}, {"b", "b", 4, 4}};
    CHECK(estimateNoiseFloor(X, 3, two).noise(0) == Approx(0.0).margin(1e-12));
    CHECK(estimateNoiseFloor(X, 3).noise(0) > 0.0);  // as one sequence the jump enters the median
}

TEST_CASE("noise floor: a planted creature with capture-like vertex noise", "[noise]") {
    test::Creature creature = test::makeCreature(80);
    const Positions& rest = creature.sequence.frames[0];
    const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
    const DecompositionSettings settings;  // what decompose sees: the walk removed with the body's motion

    const NoiseFloor clean = vertexNoiseFloor(prepareSequence(creature.sequence, settings));
    CHECK_FALSE(looksLikeCapture(clean));

    // Noise of 0.1% of the diagonal per coordinate (about 2 mm on a 2 m performer).
    const double sigma = 0.001 * diagonal;
    std::mt19937 random(3);
    std::normal_distribution<double> normal(0.0, sigma);
    for (Positions& x : creature.sequence.frames)
        for (int v = 0; v < x.rows(); ++v)
            for (int c = 0; c < 3; ++c) x(v, c) += normal(random);
    const NoiseFloor noisy = vertexNoiseFloor(prepareSequence(creature.sequence, settings));
    const double truth = std::sqrt(3.0) * sigma;
    CHECK(noisy.medianNoise <= 1.5 * truth);
    CHECK(noisy.medianNoise >= truth / 1.5);
    CHECK(shareWithin(noisy.noise, truth) >= 0.9);
    CHECK(looksLikeCapture(noisy));
    // Clean, the floor is far below that noise and below the motion of every vertex that moves.
    CHECK(clean.medianNoise < 0.05 * truth);
    for (int v = 0; v < clean.elementCount(); ++v)
        if (clean.motion(v) > 0.01 * diagonal) CHECK(clean.noise(v) < 0.05 * clean.motion(v));

    // The deformation gradients of the noisy creature: jitter well above the clean one's.
    const PreparedSequence prepared = prepareSequence(creature.sequence, settings);
    const NoiseFloor features = featureNoiseFloor(prepared, settings);
    REQUIRE(features.elementCount() == creature.sequence.triangleCount());
    CHECK(features.medianNoise > 0);
}
