// The noise level's words (decompose/noise_level.h): the figures and the verdict as the level has them.
#include <catch2/catch.hpp>

#include "sparsedg/decompose/noise_level.h"

TEST_CASE("noise level text: the figures and the verdict of the level it is given", "[noise]") {
    sdg::NoiseLevel clean;
    clean.medianNoise = 0.00131;
    clean.medianMotion = 0.21;
    clean.medianRatio = 0.006;
    clean.noisy = false;
    CHECK_THAT(sdg::noiseLevelText(clean), Catch::Contains("jitter 0.00131, motion 0.21") && Catch::Contains("noise/motion 0.006): clean"));
    CHECK(sdg::noiseLevelText(clean, true) == "training frames clean (noise/motion 0.006)");

    sdg::NoiseLevel noisy = clean;
    noisy.medianRatio = 0.034;
    noisy.noisy = true;
    CHECK_THAT(sdg::noiseLevelText(noisy), Catch::Contains("noise/motion 0.034): noisy, as captures can be"));
    CHECK(sdg::noiseLevelText(noisy, true) == "training frames noisy as captures can be (noise/motion 0.034)");

    const sdg::NoiseLevel unmeasured;
    CHECK(!unmeasured.measured());
    CHECK_THAT(sdg::noiseLevelText(unmeasured), Catch::Contains("not measured"));
    CHECK_THAT(sdg::noiseLevelText(unmeasured, true), Catch::Contains("not measured"));
}
