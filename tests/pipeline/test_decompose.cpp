// The decomposition as users ask for it (pipeline/decompose.h): with a fixed lambda it is one
// solveDecomposition; with LambdaChoice::Validation, the choice first, then solveDecomposition at
// the chosen lambda, bit for bit, with the choice recorded in the result.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pipeline/lambda_choice.h"
#include "../support.h"
#include "noisy_tube.h"

using namespace sdg;

namespace {

void checkSameSolution(const Decomposition& a, const Decomposition& b) {
    CHECK(a.solution.weights == b.solution.weights);
    CHECK(a.solution.components == b.solution.components);
    CHECK(a.solution.centres == b.solution.centres);
    CHECK(a.solution.objective == b.solution.objective);
    CHECK(a.reference == b.reference);
}

}  // namespace

TEST_CASE("a fixed lambda: decomposePrepared is solveDecomposition, decompose prepares first", "[pipeline]") {
    const MeshSequence tube = test::noisyTube(8, 3);
    const DecompositionSettings settings = test::smallNoisyTubeSettings();
    const PreparedSequence prepared = prepareSequence(tube, settings);
    const Decomposition direct = solveDecomposition(prepared, settings);
    const Decomposition viaPrepared = decomposePrepared(prepared, settings);
    checkSameSolution(viaPrepared, direct);
    CHECK(viaPrepared.lambdaChoice.empty());
    CHECK(viaPrepared.settings.lambdaChoice == LambdaChoice::Fixed);
    std::vector<std::string> stages;
    const Decomposition whole = decompose(tube, settings, [&](const ProgressInfo& info) {
        if (stages.empty() || stages.back() != info.stage) stages.push_back(info.stage);
        return true;
    });
    checkSameSolution(whole, direct);
    REQUIRE_FALSE(stages.empty());
    CHECK(stages.front() == "preprocess");
}

TEST_CASE("lambda by validation: the result is solveDecomposition at the chosen lambda, bit for bit, and records the choice",
          "[pipeline][lambda-choice]") {
    const MeshSequence tube = test::noisyTube(12, 3);
    DecompositionSettings settings = test::smallNoisyTubeSettings();
    settings.lambdaChoice = LambdaChoice::Validation;
    settings.solver.lambda = 1000;  // ignored on input
    const PreparedSequence prepared = prepareSequence(tube, settings);
    int lambdaReports = 0;
    const Decomposition chosen = decomposePrepared(prepared, settings, [&](const ProgressInfo& info) {
        lambdaReports += info.stage == "lambda";
        return true;
    });
    const LambdaChoiceReport& report = chosen.lambdaChoice;
    REQUIRE_FALSE(report.empty());
    CHECK(lambdaReports == static_cast<int>(lambdaCandidates().size()));
    CHECK(report.chosen == pickLambda(report.candidates));
    CHECK(chosen.settings.lambdaChoice == LambdaChoice::Validation);
    CHECK(chosen.settings.solver.lambda == report.chosenLambda());

    DecompositionSettings fixed = settings;
    fixed.lambdaChoice = LambdaChoice::Fixed;
    fixed.solver.lambda = report.chosenLambda();
    const Decomposition plain = solveDecomposition(prepared, fixed);
    checkSameSolution(chosen, plain);
    CHECK(plain.lambdaChoice.empty());
    // Apart from how lambda came about, the settings are those of the fixed solve.
    DecompositionSettings recorded = chosen.settings;
    recorded.lambdaChoice = LambdaChoice::Fixed;
    CHECK(sameResultParameters(recorded, fixed));
}

TEST_CASE("the result says how noisy its training frames are: the noisy tube at its planted level, the clean one clean",
          "[pipeline][noise]") {
    const DecompositionSettings settings = test::smallNoisyTubeSettings();
    // noisyTube adds N(0, 0.002) to every coordinate: an RMS jitter length of 0.002 sqrt(3).
    const Decomposition noisy = decompose(test::noisyTube(12, 3), settings);
    REQUIRE(noisy.noiseLevel.measured());
    const double planted = 0.002 * std::sqrt(3.0);
    CHECK(noisy.noiseLevel.medianNoise > planted / 1.5);
    CHECK(noisy.noiseLevel.medianNoise < planted * 1.5);
    CHECK(noisy.noiseLevel.noisy);
    const Decomposition clean = decompose(test::articulatedTube(12, 16, 20), settings);
    REQUIRE(clean.noiseLevel.measured());
    CHECK(clean.noiseLevel.medianNoise < planted / 5);  // 12 frames: the joints' bends read a little
    CHECK_FALSE(clean.noiseLevel.noisy);
    CHECK(clean.noiseLevel.medianMotion > 0);
}
