// Lambda by validation on held-out training frames (see the header).
#include "sparsedg/pipeline/lambda_choice.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/held_out_fit.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

constexpr int kValidationEvery = 4;

// E_rms (x1000) of the decomposition's reproduction of `frames` (decomposition space), each
// fitted as evaluate fits a held-out frame (evaluation/held_out_fit.h).
double validationErms(const PoseModel& model, const std::vector<Positions>& frames) {
    HeldOutFitter fitter(model, HeldOutFit::Vertex);
    double squared = 0, count = 0;
    for (const Positions& frame : frames) {
        squared += (fitter.reproduce(frame) - frame).squaredNorm();
        count += 3.0 * static_cast<double>(frame.rows());
    }
    return count > 0 ? 1000.0 * std::sqrt(squared / count) : 0.0;
}

// The mean moving share of the live components (evaluation/locality.h); 0 when every component
// is dead (nothing moves: as local as it gets, and the E_rms says the rest), where the measure
// itself says NaN.
double meanMovingShare(const LocalityMeasures& locality) {
    return std::isnan(locality.meanMovingShare) ? 0.0 : locality.meanMovingShare;
}

std::string lambdaText(double lambda) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", lambda);
    return text;
}

}  // namespace

const std::vector<double>& lambdaCandidates() {
    static const std::vector<double> candidates = {1, 2, 4, 8, 16};
    return candidates;
}

ValidationSplit validationSplit(const std::vector<SequenceRange>& ranges, int frameCount) {
    ValidationSplit split;
    for (const SequenceRange& r : sequenceRangesOrWhole(ranges, frameCount))
        for (int f = 0; f < r.frameCount; ++f)
            (f % kValidationEvery == kValidationEvery - 1 ? split.validation : split.train).push_back(r.firstFrame + f);
    return split;
}

int pickLambda(const std::vector<LambdaCandidate>& candidates) {
    if (candidates.empty()) throw ParameterError("no lambda candidates to choose from");
    double best = std::numeric_limits<double>::infinity();
    for (const LambdaCandidate& c : candidates) best = std::min(best, c.validationErms);
    int chosen = -1;
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
        const LambdaCandidate& c = candidates[static_cast<size_t>(i)];
        if (!(c.validationErms <= best * (1.0 + kLambdaErmsTolerance))) continue;
        if (chosen < 0) {
            chosen = i;
            continue;
        }
        const LambdaCandidate& current = candidates[static_cast<size_t>(chosen)];
        if (c.movingShare < current.movingShare ||
            (c.movingShare == current.movingShare && c.lambda > current.lambda))
            chosen = i;
    }
    return chosen;
}

LambdaChoiceReport chooseLambda(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                  const ProgressCallback& progress) {
    const int F = static_cast<int>(prepared.frames.size());
    const ValidationSplit split = validationSplit(prepared.sequences, F);
    if (split.validation.empty() || split.train.size() < 2)
        throw InputError("choosing lambda by validation (--lambda auto) holds back every " +
                         std::to_string(kValidationEvery) + "th training frame and needs at least " +
                         std::to_string(kValidationEvery) + " in a sequence; there are " + std::to_string(F) +
                         ": give a lambda instead");
    const PreparedSequence inner = selectFrames(prepared, split.train);
    std::vector<Positions> heldBack;
    for (int f : split.validation) heldBack.push_back(prepared.frames[static_cast<size_t>(f)]);

    LambdaChoiceReport report;
    report.trainingFrames = static_cast<int>(split.train.size());
    report.validationFrames = static_cast<int>(split.validation.size());
    const std::vector<double>& lambdas = lambdaCandidates();
    for (size_t i = 0; i < lambdas.size(); ++i) {
        reportProgress(progress, {"lambda", static_cast<int>(i) + 1, static_cast<int>(lambdas.size()), 0.0,
                                  "trying lambda = " + lambdaText(lambdas[i])});
        DecompositionSettings candidate = settings;
        candidate.lambdaChoice = LambdaChoice::Fixed;
        candidate.solver.lambda = lambdas[i];
        // The candidate's own stages say which candidate they belong to.
        const std::string context = "lambda " + lambdaText(lambdas[i]) + ", " + std::to_string(i + 1) + " of " +
                                    std::to_string(lambdas.size());
        ProgressCallback tagged;
        if (progress)
            tagged = [&](const ProgressInfo& info) {
                ProgressInfo withContext = info;
                withContext.message = info.message.empty() ? context : context + "; " + info.message;
                return progress(withContext);
            };
        const Decomposition d = solveDecomposition(inner, candidate, tagged);
        const PoseModel model(d);
        const LocalityMeasures locality = measureLocality(model);
        report.candidates.push_back({lambdas[i], validationErms(model, heldBack), meanMovingShare(locality), locality.deadCount});
    }
    report.chosen = pickLambda(report.candidates);
    return report;
}

std::string lambdaChoiceText(const LambdaChoiceReport& report, bool table) {
    if (report.empty() || report.chosen < 0) return {};
    std::string text = "lambda " + lambdaText(report.chosenLambda()) + ", chosen by validation on " +
                       std::to_string(report.validationFrames) + " of " +
                       std::to_string(report.trainingFrames + report.validationFrames) + " training frames";
    if (!table) return text;
    text += "\n      lambda  E_rms (validation)  moving  dead";
    for (size_t i = 0; i < report.candidates.size(); ++i) {
        const LambdaCandidate& c = report.candidates[i];
        char line[128];
        std::snprintf(line, sizeof line, "\n    %8s  %18.4f  %5.1f%%  %4d%s", lambdaText(c.lambda).c_str(), c.validationErms,
                      100 * c.movingShare, c.deadComponents, static_cast<int>(i) == report.chosen ? "  <- chosen" : "");
        text += line;
    }
    return text;
}

}  // namespace sdg
