// The held-out protocol of the paper (section 4.4) as docs/method.md section 8 fixes it.
#include "sparsedg/pipeline/held_out_evaluation.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/evaluation/drag_locality.h"
#include "sparsedg/evaluation/held_out_fit.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/evaluation/noise_floor.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pipeline/decompose.h"

namespace sdg {

namespace {

// Every block of every component whose length is below its element's noise floor set to zero.
void zeroBelowNoise(Decomposition& d, const NoiseFloor& floor) {
    const int b = d.blockSize();
    Eigen::MatrixXd& C = d.solution.components;
    for (int k = 0; k < C.rows(); ++k)
        for (int i = 0; i < floor.elementCount(); ++i)
            if (C.row(k).segment(b * i, b).norm() < floor.noise(i)) C.row(k).segment(b * i, b).setZero();
}

// Per component, the vertices it alone moves by more than 1% of the rest diagonal (the moving
// share's test, evaluation/locality.h).
std::vector<std::vector<bool>> movingVertices(const PoseModel& model) {
    const double threshold = kLocalityFraction * restDiagonal(model);
    std::vector<std::vector<bool>> moving;
    for (int k = 0; k < model.decomposition().componentCount(); ++k) {
        const Eigen::VectorXd displacement = componentDisplacement(model, k);
        std::vector<bool> m(displacement.size());
        for (Eigen::Index v = 0; v < displacement.size(); ++v) m[v] = displacement(v) > threshold;
        moving.push_back(std::move(m));
    }
    return moving;
}

}  // namespace

std::vector<EvaluationRow> evaluateHeldOut(const MeshSequence& sequence, const EvaluationSettings& settings,
                                           const ProgressCallback& progress,
                                           const std::function<void(const EvaluationRow&)>& onRow) {
    if (settings.trainEvery < 1) throw ParameterError("--train-every must be at least 1 (1: all frames train and are measured)");
    // Alignment and normalisation once on the whole sequence, before the split. The removed
    // motion is the same for both methods (the base settings decide whether there is any), but
    // its fit is the dominant part's for deformation gradients only: vertex displacements are
    // not rotation-invariant, vertex SPLOCS aligns by the whole mesh (as --align).
    const PreparedSequence all = prepareSequence(sequence, settings.base);
    DecompositionSettings wholeFit = settings.base;
    wholeFit.globalMotionFit = RigidMotionFit::Whole;
    // Representations not local under rotation fit the motion to the whole mesh.
    const auto wantsWholeFit = [](Method m) { return !representationOf(m).localUnderRotation(); };
    const bool anyWholeFit = std::any_of(settings.methods.begin(), settings.methods.end(), wantsWholeFit);
    const bool sameForWholeFit = settings.base.globalMotionFit == RigidMotionFit::Whole;
    const PreparedSequence allWhole =
        anyWholeFit && !sameForWholeFit ? prepareSequence(sequence, wholeFit) : PreparedSequence();
    const HeldOutSplit split = heldOutSplit(sequence.sequences, static_cast<int>(all.frames.size()), settings.trainEvery);
    const std::vector<int>& train = split.train;
    const std::vector<int>& test = split.test;
    // Several sequences: the test frames' ranges, for per-sequence errors and STED_t within each.
    const std::vector<SequenceRange> testRanges = selectRanges(sequence.sequences, test);
    if (train.size() < 2) throw InputError("too few frames to train on: every " + std::to_string(settings.trainEvery) +
                                           "th frame of " + std::to_string(all.frames.size()) + " gives " +
                                           std::to_string(train.size()));
    if (test.empty()) throw InputError("no frames left to test on");
    if (settings.markers.enabled()) validate(settings.markers);
    checkFitPull(settings.fitPull);
    std::vector<EvaluationRow> rows;
    for (Method method : settings.methods) {
        const PreparedSequence& prepared = wantsWholeFit(method) && !sameForWholeFit ? allWhole : all;
        const PreparedSequence training = selectFrames(prepared, train);
        // Errors are measured where the decomposition's frames live: aligned with --align, in the
        // input placement (normalised units) when global motion is re-applied.
        std::vector<Positions> originals;
        for (int f : test) originals.push_back(prepared.toInputPlacement(f, prepared.frames[f]));
        // The noise floors from every frame: the training frames alone are n frames apart.
        DecompositionSettings noiseSettings = settings.base;
        noiseSettings.method = method;
        const NoiseFloor featureNoise = featureNoiseFloor(prepared, noiseSettings);
        const NoiseFloor vertexNoise = vertexNoiseFloor(prepared);
        for (int K : settings.componentCounts) {
            DecompositionSettings s = settings.base;
            s.method = method;
            s.solver.components = K;
            const auto start = std::chrono::steady_clock::now();
            Decomposition d = decomposePrepared(training, s, progress);
            if (settings.supportAboveNoise) zeroBelowNoise(d, featureNoise);
            EvaluationRow row;
            row.method = method;
            row.components = K;
            row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            row.lambda = d.settings.solver.lambda;
            row.lambdaChoice = d.lambdaChoice;
            const PoseModel model(d);
            HeldOutFitter fitter(model, settings.fit, settings.fitPull);
            std::vector<Positions> reconstructed;
            for (int f : test) reconstructed.push_back(prepared.toInputPlacement(f, fitter.reproduce(prepared.frames[f])));
            row.erms = ermsError(originals, reconstructed);
            row.kg = kgError(originals, reconstructed);
            std::vector<StedResult> perSequence;
            const StedResult st = stedOfSequences(originals, reconstructed, prepared.faces, testRanges, {}, &perSequence);
            for (size_t i = 0; testRanges.size() > 1 && i < testRanges.size(); ++i) {
                const SequenceRange& r = testRanges[i];
                const auto first = originals.begin() + r.firstFrame;
                const std::vector<Positions> o(first, first + r.frameCount);
                const std::vector<Positions> x(reconstructed.begin() + r.firstFrame,
                                               reconstructed.begin() + r.firstFrame + r.frameCount);
                SequenceErrors e;
                e.name = r.name;
                e.frames = r.frameCount;
                e.erms = ermsError(o, x);
                e.kg = kgError(o, x);
                e.sted = perSequence[i].sted;
                e.stedSpatial = perSequence[i].spatial;
                e.stedTemporal = perSequence[i].temporal;
                row.sequences.push_back(e);
            }
            row.sted = st.sted;
            row.stedSpatial = st.spatial;
            row.stedTemporal = st.temporal;
            const LocalityMeasures locality = measureLocality(model);
            row.support = locality.meanSupport;
            row.support1pct = locality.meanSupport1pct;
            row.movingShare = locality.meanMovingShare;
            row.dead = locality.deadCount;
            row.aboveNoise = measureLocalityAboveNoise(model, featureNoise, vertexNoise);
            row.featureNoise = featureNoise;
            row.vertexNoise = vertexNoise;
            row.dragFarDeformed = row.dragFarMoved = row.dragHandleError = row.dragWeightsChanged = row.dragByComponents =
                std::numeric_limits<double>::quiet_NaN();
            if (settings.drags > 0) {
                DragLocalitySettings drag;
                drag.drags = settings.drags;
                drag.seed = settings.dragSeed;
                WeightFitOptions dragFit = handleFitOptions();
                dragFit.stillness = settings.dragStillness;
                const DragLocality dl = measureDragLocality(model, drag, dragFit, settings.dragFalloff);
                row.dragFarDeformed = dl.medianFarDeformedShare;
                row.dragFarMoved = dl.medianFarMovedShare;
                row.dragHandleError = dl.medianHandleError;
                row.dragWeightsChanged = dl.medianWeightsChanged;
                row.dragByComponents = dl.medianComponentShare;
                row.dragOutcomes = dl.drags;
            }
            if (settings.stedReport) {
                const std::vector<std::vector<bool>> moving = movingVertices(model);
                row.testFrames = test;
                row.trainFrames = train;
                row.stedTest = stedBreakdown(originals, reconstructed, prepared.faces, moving);
                std::vector<Positions> trainOriginals, trainReconstructed;
                for (size_t i = 0; i < train.size(); ++i) {
                    const int f = train[i];
                    trainOriginals.push_back(prepared.toInputPlacement(f, prepared.frames[f]));
                    const Eigen::VectorXd w = d.solution.weights.row(static_cast<Eigen::Index>(i)).transpose();
                    trainReconstructed.push_back(prepared.toInputPlacement(f, model.poseNormalised(w, &prepared.frames[f])));
                }
                row.stedTraining = stedBreakdown(trainOriginals, trainReconstructed, prepared.faces, moving);
                row.trainingErms = ermsError(trainOriginals, trainReconstructed);
            }
            if (settings.rigidityReport) row.rigidity = measureComponentRigidity(model);
            if (settings.markers.enabled()) row.markers = measureHeldOutMarkers(model, sequence, test, settings.markers);
            rows.push_back(row);
            if (onRow) onRow(row);
        }
    }
    return rows;
}

}  // namespace sdg
