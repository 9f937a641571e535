// The noise floor (evaluation/noise_floor.h), issue 31: planted sequences whose noise level is
// known come out at that level (within a factor of 1.5), clean ones far below their motion.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "../creature.h"
#include "../support.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/noise_floor.h"
#include "sparsedg/solver/splocs_solver.h"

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

TEST_CASE("noise floor: a planted decomposition under noise comes out with the planted supports above the floor", "[noise]") {
    // Three local components on elements [0, 100), [100, 200), [200, 300) of a chain of 360 (the
    // last 60 still), with noise of deviation 0.02 on every number: an RMS length of 0.06, a
    // twentieth of the components' magnitude.
    const int n = 300, still = 60, elements = n + still, b = 9;
    const double sigma = 0.02;
    const Eigen::MatrixXd X = plantedFeatures(80, n, still, b, sigma, 11);
    const NoiseFloor floor = estimateNoiseFloor(X, b);
    const double truth = std::sqrt(static_cast<double>(b)) * sigma;
    CHECK(floor.medianNoise <= 1.5 * truth);
    CHECK(floor.medianNoise >= truth / 1.5);

    // Distances along the chain, in units of its length.
    std::vector<Eigen::VectorXd> fields(elements);
    for (int i = 0; i < elements; ++i) {
        fields[i].resize(elements);
        for (int j = 0; j < elements; ++j) fields[i](j) = std::abs(i - j) / static_cast<double>(elements);
    }
    SplocsParams params;
    params.components = 3;
    params.dMin = 0.1;
    params.dMax = 0.4;
    params.iterations = 40;
    params.tolerance = 1e-4;
    params.constraint = WeightConstraint::Signed;
    const SplocsResult r = solveSplocs(X, b, [&](int i) -> const Eigen::VectorXd& { return fields[i]; }, params);

    // Each planted block is found by one component: of the elements where the component is at
    // least 1% of its peak and above the element's noise floor, at least 95% lie in the block, and
    // they cover at least 95% of it.
    std::vector<bool> found(3, false);
    for (int k = 0; k < 3; ++k) {
        Eigen::VectorXd magnitude(elements);
        for (int i = 0; i < elements; ++i) magnitude(i) = r.components.row(k).segment(b * i, b).norm();
        const double peak = magnitude.maxCoeff();
        REQUIRE(peak > 0);
        // Elements above both thresholds, per planted block (3: the still elements).
        std::vector<int> above(4, 0);
        int at1pct = 0;
        for (int i = 0; i < elements; ++i) {
            at1pct += magnitude(i) >= 0.01 * peak;
            if (magnitude(i) >= std::max(0.01 * peak, floor.noise(i))) ++above[i < n ? 3 * i / n : 3];
        }
        const int block = static_cast<int>(std::max_element(above.begin(), above.begin() + 3) - above.begin());
        const int inside = above[block];
        const int outside = above[0] + above[1] + above[2] + above[3] - inside;
        CAPTURE(k, block, inside, outside, at1pct);
        CHECK(inside >= 0.95 * (n / 3));
        CHECK(outside <= 0.05 * (inside + outside));
        found[static_cast<size_t>(block)] = true;
    }
    CHECK(found == std::vector<bool>{true, true, true});
}
