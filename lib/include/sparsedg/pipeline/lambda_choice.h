#pragma once
// Lambda chosen by validation (`--lambda auto`, LambdaChoice::Validation): the training frames
// are split once more, every candidate lambda decomposes the inner training frames, and the one
// whose components reproduce the held-back frames best in vertex space (E_rms, as evaluate
// measures it) wins; candidates within kLambdaErmsTolerance of the best count as equally accurate
// and the most local of them (lowest moving share) wins. Clean skinned data then keeps a small
// lambda (a larger one costs error); noisy or cloth-like captures, where a small lambda lets
// components take up noise everywhere, get a larger one. Costs one decomposition per candidate
// on three quarters of the frames, then the final one. Each candidate's dead components are
// counted and shown; the rule does not use them (a rule on them measured worse: docs/quality.md).
#include <string>
#include <vector>

#include "sparsedg/core/progress.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/decompose/lambda_choice_report.h"

namespace sdg {

// The candidates, ascending: a factor-of-two ladder through the default lambda (2).
const std::vector<double>& lambdaCandidates();

// Relative E_rms within which two candidates count as equally accurate: one internal split's
// error differs by about that between neighbouring candidates on clean data.
inline constexpr double kLambdaErmsTolerance = 0.02;

// The inner split of the training frames: in each sequence, frames 3, 7, 11, ... (counted from
// its first frame, which always trains) are held back for validation, the others train.
struct ValidationSplit {
    std::vector<int> train, validation;
};
ValidationSplit validationSplit(const std::vector<SequenceRange>& ranges, int frameCount);

// The rule alone: the lowest validation E_rms; among candidates within kLambdaErmsTolerance of it
// the lowest moving share, then the larger lambda. Throws ParameterError for no candidates.
int pickLambda(const std::vector<LambdaCandidate>& candidates);

// Decomposes prepared's frames (the inner training frames of validationSplit) once per candidate
// with `settings` (lambdaChoice ignored), measures each on the held-back frames, and picks one.
// Progress: stage "lambda", step i of the candidates, then each candidate's own stages. Throws
// InputError when the frames are too few to hold any back (fewer than 4 in every sequence), and
// Cancelled.
LambdaChoiceReport chooseLambda(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                  const ProgressCallback& progress = {});

// What was chosen and why, for people: "lambda 8, chosen by validation on 10 of 40 training
// frames" and, with `table`, one line per candidate (lambda, validation E_rms, moving share, the
// chosen marked). Empty for an empty report.
std::string lambdaChoiceText(const LambdaChoiceReport& report, bool table = true);

}  // namespace sdg
