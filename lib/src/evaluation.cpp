// The held-out protocol of the paper (section 4.4) as METHOD.md section 8 fixes it.
#include "sparsedg/evaluation.h"

#include <chrono>

#include "sparsedg/errors.h"
#include "sparsedg/metrics.h"
#include "sparsedg/pose_model.h"

namespace sdg {

std::vector<EvaluationRow> evaluateHeldOut(const MeshSequence& sequence, const EvaluationSettings& settings,
                                           const ProgressCallback& progress,
                                           const std::function<void(const EvaluationRow&)>& onRow) {
    if (settings.trainEvery < 2) throw ParameterError("--train-every must be at least 2 (every n-th frame trains)");
    // Alignment and normalisation once on the whole sequence, before the split.
    const PreparedSequence all = prepareSequence(sequence, settings.base);
    std::vector<int> train, test;
    for (int f = 0; f < static_cast<int>(all.frames.size()); ++f) (f % settings.trainEvery == 0 ? train : test).push_back(f);
    if (train.size() < 2) throw InputError("too few frames to train on: every " + std::to_string(settings.trainEvery) +
                                           "th frame of " + std::to_string(all.frames.size()) + " gives " +
                                           std::to_string(train.size()));
    if (test.empty()) throw InputError("no frames left to test on");
    const PreparedSequence training = selectFrames(all, train);
    std::vector<Positions> originals;
    for (int f : test) originals.push_back(all.frames[f]);

    std::vector<EvaluationRow> rows;
    for (Method method : settings.methods) {
        for (int K : settings.componentCounts) {
            DecompositionSettings s = settings.base;
            s.method = method;
            s.solver.components = K;
            const auto start = std::chrono::steady_clock::now();
            const Decomposition d = decomposePrepared(training, s, progress);
            EvaluationRow row;
            row.method = method;
            row.components = K;
            row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const PoseModel model(d);
            std::vector<Positions> reconstructed;
            for (const Positions& original : originals) {
                // Both methods are translated to the centroid of the frame they reproduce.
                reconstructed.push_back(model.poseNormalised(model.fitWeights(original), &original));
            }
            row.erms = ermsError(originals, reconstructed);
            row.kg = kgError(originals, reconstructed);
            const StedResult st = sted(originals, reconstructed, all.faces);
            row.sted = st.sted;
            row.stedSpatial = st.spatial;
            row.stedTemporal = st.temporal;
            for (int k = 0; k < d.componentCount(); ++k) row.support += d.supportShare(k);
            row.support /= d.componentCount();
            rows.push_back(row);
            if (onRow) onRow(row);
        }
    }
    return rows;
}

}  // namespace sdg
