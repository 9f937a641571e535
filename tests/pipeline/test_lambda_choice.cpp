// Lambda chosen by validation (pipeline/lambda_choice.h): the inner split, the rule, and a whole
// choice checked against an independent recomputation of one candidate (the final solve at the
// chosen lambda: test_decompose.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/pipeline/lambda_choice.h"
#include "sparsedg/evaluation/locality.h"
#include "../support.h"
#include "noisy_tube.h"

using namespace sdg;


TEST_CASE("the validation split holds back every fourth frame of each sequence, never its first", "[lambda-choice]") {
    const ValidationSplit one = validationSplit({}, 9);
    CHECK(one.train == std::vector<int>{0, 1, 2, 4, 5, 6, 8});
    CHECK(one.validation == std::vector<int>{3, 7});
    // Two sequences: counted from each one's first frame.
    const std::vector<SequenceRange> two = {{"a", "a", 0, 5}, {"b", "b", 5, 4}};
    const ValidationSplit split = validationSplit(two, 9);
    CHECK(split.train == std::vector<int>{0, 1, 2, 4, 5, 6, 7});
    CHECK(split.validation == std::vector<int>{3, 8});
}

TEST_CASE("the rule picks the lowest E_rms, and the most local candidate among those within 2% of it", "[lambda-choice]") {
    // E_rms 1.00 at lambda 2 is the best; 4 (1.015) and 8 (1.019) are within 2%, 16 (1.05) is not.
    std::vector<LambdaCandidate> c = {
        {1, 1.10, 0.40}, {2, 1.00, 0.30}, {4, 1.015, 0.20}, {8, 1.019, 0.25}, {16, 1.05, 0.05}};
    CHECK(pickLambda(c) == 2);  // lambda 4: the lowest moving share within 2%
    c[3].movingShare = 0.20;    // a tie in locality goes to the larger lambda
    CHECK(pickLambda(c) == 3);
    c[1].validationErms = 0.5;  // now nothing else is within 2%
    CHECK(pickLambda(c) == 1);
    CHECK_THROWS_AS(pickLambda({}), ParameterError);
}

TEST_CASE("lambda auto in the settings table: the CLI spelling, the paper preset, up-to-date results", "[lambda-choice]") {
    CHECK(settingsFromOptions({{"--lambda", "auto"}}).lambdaChoice == LambdaChoice::Validation);
    CHECK(settingsFromOptions({{"--lambda-choice", "validation"}}).lambdaChoice == LambdaChoice::Validation);
    const DecompositionSettings given = settingsFromOptions({{"--lambda", "4"}});
    CHECK(given.lambdaChoice == LambdaChoice::Fixed);
    CHECK(given.solver.lambda == 4.0);
    DecompositionSettings paper = settingsFromOptions({{"--lambda", "auto"}});
    paper.setPaperMode();  // the paper's lambda is given
    CHECK(paper.lambdaChoice == LambdaChoice::Fixed);
    CHECK_THROWS_AS(settingsFromOptions({{"--lambda-choice", "guess"}}), ParameterError);
    // A result whose lambda was chosen is up to date for settings that ask for the choice.
    DecompositionSettings result = settingsFromOptions({{"--lambda", "auto"}});
    result.solver.lambda = 8;
    CHECK(sameResultParameters(result, settingsFromOptions({{"--lambda", "auto"}})));
    CHECK_FALSE(sameResultParameters(result, settingsFromOptions({{"--lambda", "8"}})));
}

TEST_CASE("a lambda chosen by validation: the report matches a recomputation and is kept in the result file",
          "[lambda-choice]") {
    const MeshSequence tube = test::noisyTube(12, 7);
    DecompositionSettings settings = test::smallNoisyTubeSettings();
    settings.lambdaChoice = LambdaChoice::Validation;
    int candidatesTried = 0;
    const Decomposition chosen = decompose(tube, settings, [&](const ProgressInfo& info) {
        if (info.stage == "lambda") ++candidatesTried;
        return true;
    });
    const LambdaChoiceReport& report = chosen.lambdaChoice;
    REQUIRE(report.candidates.size() == lambdaCandidates().size());
    CHECK(candidatesTried == static_cast<int>(lambdaCandidates().size()));
    CHECK(report.trainingFrames == 9);
    CHECK(report.validationFrames == 3);
    CHECK(report.chosen == pickLambda(report.candidates));
    CHECK(chosen.settings.solver.lambda == report.chosenLambda());
    CHECK(chosen.settings.lambdaChoice == LambdaChoice::Validation);
    for (const LambdaCandidate& c : report.candidates) {
        CHECK(std::isfinite(c.validationErms));
        CHECK(c.validationErms > 0);
    }

    // (That the final solve is a plain decomposition with the chosen lambda: test_decompose.cpp.)
    // One candidate's validation error, recomputed from the public pieces: the inner frames
    // decomposed with lambda 4, each held-back frame fitted as `fit --target` fits it.
    const PreparedSequence prepared = prepareSequence(tube, test::smallNoisyTubeSettings());
    const ValidationSplit split = validationSplit({}, tube.frameCount());
    DecompositionSettings four = test::smallNoisyTubeSettings();
    four.solver.lambda = 4;
    const Decomposition inner = decomposePrepared(selectFrames(prepared, split.train), four);
    const PoseModel model(inner);
    double squares = 0;
    for (int f : split.validation) {
        const FrameFit fit = fitFrame(model, tube.frames[static_cast<size_t>(f)], nullptr, wholeFrameFitOptions());
        squares += fit.erms * fit.erms;
    }
    const double erms = std::sqrt(squares / static_cast<double>(split.validation.size()));
    const LambdaCandidate& candidate4 = report.candidates[2];
    REQUIRE(candidate4.lambda == 4);
    CHECK(candidate4.validationErms == Approx(erms).epsilon(1e-9));
    CHECK(candidate4.deadComponents == measureLocality(model).deadCount);

    // The result file keeps the report; `info` says what was chosen.
    test::TempDir dir;
    saveDecomposition(dir.file("r.h5"), chosen);
    const Decomposition loaded = loadDecomposition(dir.file("r.h5"));
    REQUIRE(loaded.lambdaChoice.candidates.size() == report.candidates.size());
    CHECK(loaded.lambdaChoice.chosen == report.chosen);
    CHECK(loaded.lambdaChoice.validationFrames == 3);
    for (size_t i = 0; i < report.candidates.size(); ++i) {
        CHECK(loaded.lambdaChoice.candidates[i].lambda == report.candidates[i].lambda);
        CHECK(loaded.lambdaChoice.candidates[i].validationErms == report.candidates[i].validationErms);
        CHECK(loaded.lambdaChoice.candidates[i].movingShare == report.candidates[i].movingShare);
        CHECK(loaded.lambdaChoice.candidates[i].deadComponents == report.candidates[i].deadComponents);
    }
    CHECK(loaded.settings.lambdaChoice == LambdaChoice::Validation);
    std::string output;
    REQUIRE(test::runCli("info " + dir.file("r.h5"), &output) == 0);
    CHECK_THAT(output, Catch::Contains("chosen by validation on 3 of 12 training frames"));
    CHECK_THAT(output, Catch::Contains("<- chosen"));
}

TEST_CASE("too few frames to hold any back: a clear error, no guess", "[lambda-choice]") {
    DecompositionSettings settings = test::smallNoisyTubeSettings();
    settings.lambdaChoice = LambdaChoice::Validation;
    const std::string message = test::inputErrorOf([&] { decompose(test::noisyTube(3, 7), settings); });
    CHECK_THAT(message, Catch::Contains("--lambda auto"));
    CHECK_THAT(message, Catch::Contains("there are 3"));
}
