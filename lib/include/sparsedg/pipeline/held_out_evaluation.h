#pragma once
// The paper's held-out protocol (section 4.4, docs/method.md section 8): train on frames 0, n, 2n, ...,
// fit the other frames, report E_rms, KG and STED per method and K.
#include <functional>
#include <string>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/evaluation/component_rigidity.h"
#include "sparsedg/evaluation/drag_locality.h"
#include "sparsedg/evaluation/held_out_fit.h"  // HeldOutFit, heldOutSplit
#include "sparsedg/evaluation/noise_locality.h"
#include "sparsedg/evaluation/sted_breakdown.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pipeline/held_out_markers.h"

namespace sdg {

struct EvaluationSettings {
    int trainEvery = 10;                 // n; frame 0 always trains
    std::vector<int> componentCounts = {5, 10, 20, 50};
    std::vector<Method> methods = {Method::DeformationGradient, Method::Vertex};
    DecompositionSettings base;          // everything but method and K
    HeldOutFit fit = HeldOutFit::Vertex;
    double fitPull = kDefaultFitPull;    // the vertex fit's pull towards the feature-space weights (held_out_fit.h)
    // One-vertex drags of each training decomposition's rest pose (evaluation/drag_locality.h);
    // 0: none, the drag columns are NaN.
    int drags = 0;
    unsigned dragSeed = 1;
    double dragStillness = kHandleStillness;  // WeightFitOptions::stillness of the drags
    // Experiment of issue 31 (evaluate --support-above-noise): each component's blocks below the
    // element's feature noise floor (the floor of all frames) set to zero after the
    // decomposition, before the held-out fit and the measures. Off by default: see
    // docs/quality.md "Noise on captures" for what it did.
    bool supportAboveNoise = false;
    // Where STED_s comes from (evaluate --sted-report, issue 31): each row's breakdown on the test
    // frames and on the training frames as the decomposition's own weights reproduce them.
    bool stedReport = false;
    // How much of each component's motion is rigid (evaluate --rigidity-report, issue 31;
    // evaluation/component_rigidity.h).
    bool rigidityReport = false;
    // > 0: the drags are local edits of this radius (fit/local_editor.h); kDataFalloff: of each
    // dragged vertex's reach in the data (fit/data_reach.h); 0: weights alone.
    double dragFalloff = kDragFalloff;
    // Test frames posed from markers (pipeline/held_out_markers.h); none when not enabled().
    HeldOutMarkers markers;
};

// The errors on one sequence's test frames, when several sequences are evaluated as one set.
struct SequenceErrors {
    std::string name;
    int frames = 0;  // test frames of this sequence
    double erms = 0, kg = 0, sted = 0, stedSpatial = 0, stedTemporal = 0;
};

struct EvaluationRow {
    Method method = Method::DeformationGradient;
    int components = 0;
    double erms = 0, kg = 0, sted = 0, stedSpatial = 0, stedTemporal = 0;
    double support = 0;   // mean share of elements where a component is non-zero
    // Locality of the training decomposition (sparsedg/evaluation/locality.h): mean share of
    // elements at >= 1% of the component's peak; mean share of vertices a component alone at
    // weight 1 moves by > 1% of the diagonal (live components; NaN when all are dead); the dead.
    double support1pct = 0, movingShare = 0;
    int dead = 0;
    // The same two counted above the data's noise floor where it is higher than the 1% thresholds
    // (evaluation/noise_locality.h; the floor of all frames, train and test, in time order), with
    // where each component's support lies; and the noise floors themselves.
    NoiseLocality aboveNoise;
    NoiseFloor featureNoise, vertexNoise;
    // Medians over the drags (EvaluationSettings::drags; NaN without): the far deformed and far
    // moved shares, the handle's error (share of the diagonal), the weights that changed, the
    // share of the handle's way the components made (local edits; NaN for the weights alone).
    double dragFarDeformed, dragFarMoved, dragHandleError, dragWeightsChanged, dragByComponents;
    std::vector<DragOutcome> dragOutcomes;  // each drag (its vertex and reach among them)
    double seconds = 0;   // decomposition time (with --lambda auto: the choice's included)
    // The lambda the decomposition used, and how it was chosen (empty when it was given).
    double lambda = 0;
    LambdaChoiceReport lambdaChoice;
    // Several sequences: each one's errors; the row's STED_s and STED_t are then their
    // frame-weighted means (stedOfSequences in metrics.h), E_rms and KG are over all test frames.
    std::vector<SequenceErrors> sequences;
    // EvaluationSettings::markers: one per marker set (each count in order, or the file's vertices).
    std::vector<MarkerFit> markers;
    // EvaluationSettings::stedReport: the test frames' STED_s breakdown (perFrame in the order of
    // testFrames) and the training frames' (trainFrames), reproduced by the training weights.
    std::vector<int> testFrames, trainFrames;
    StedBreakdown stedTest, stedTraining;
    double trainingErms = 0;
    ComponentRigidity rigidity;  // EvaluationSettings::rigidityReport; empty without
};

// Calls `onRow` after each row (for progressive output); progress as in decompose().
std::vector<EvaluationRow> evaluateHeldOut(const MeshSequence& sequence, const EvaluationSettings& settings,
                                           const ProgressCallback& progress = {},
                                           const std::function<void(const EvaluationRow&)>& onRow = {});

}  // namespace sdg
