#include "document/result_bundle.h"

#include "sparsedg/evaluation/locality.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/frame_reproduction.h"

namespace studio {

bool matchesSequence(const sdg::Decomposition& decomposition, const sdg::MeshSequence& sequence) {
    return sequence.frameCount() == decomposition.frameCount() &&
           sequence.vertexCount() == decomposition.reference.rows() &&
           sequence.faces.rows() == decomposition.faces.rows() && sequence.faces == decomposition.faces;
}

std::shared_ptr<const ResultBundle> analyseResult(std::shared_ptr<const sdg::Decomposition> decomposition,
                                                  const sdg::MeshSequence* sequence,
                                                  const sdg::ProgressCallback& progress, bool forEditing) {
    auto bundle = std::make_shared<ResultBundle>();
    bundle->decomposition = decomposition;
    bundle->poses = std::make_shared<const sdg::PoseModel>(*decomposition);
    bundle->editor = std::make_shared<const sdg::LocalEditor>(*bundle->poses);
    // On this worker rather than at the first drag press (docs/performance.md).
    if (forEditing) bundle->editor->prepare();
    const sdg::Decomposition& d = *decomposition;

    const int components = d.componentCount();
    for (int k = 0; k < components; ++k) {
        Eigen::VectorXd magnitude = d.componentMagnitude(k);
        bundle->peakMagnitude.push_back(magnitude.size() ? magnitude.maxCoeff() : 0.0);
        bundle->supportShare.push_back(d.supportShare(k));
        bundle->magnitudes.push_back(std::move(magnitude));
    }
    const sdg::LocalityMeasures locality = sdg::measureLocality(*bundle->poses);  // K + 1 poses
    bundle->support1pct = locality.support1pct;
    bundle->movingShare = locality.movingShare;
    bundle->dead = locality.dead;

    const int frames = d.frameCount();
    const bool compare = sequence && matchesSequence(d, *sequence);
    // Frames in the decomposition's space (normalised, aligned as it was), to compare against.
    sdg::PreparedSequence prepared;
    if (compare) prepared = sdg::prepareSequence(*sequence, d.settings);
    std::vector<sdg::Positions> reconstructedNormalised;
    bundle->reconstruction.reserve(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        // The core's frame rule (pose/frame_reproduction.h): the same frames as reproduceFrame
        // and `sparsedg export --animation`, placed at the sequence's frame when that matters.
        sdg::Positions normalised =
            sdg::reproduceFrameNormalised(*bundle->poses, f, compare ? &prepared.frames[static_cast<size_t>(f)] : nullptr);
        bundle->reconstruction.push_back(sdg::frameToInput(d, f, normalised));
        if (compare) reconstructedNormalised.push_back(std::move(normalised));
        sdg::reportProgress(progress, {"analysis", f + 1, frames, 0.0, "reproducing frames"});
    }

    if (compare) {
        // Metrics in the space the decomposition worked in (docs/method.md section 8).
        bundle->ermsPerFrame = sdg::ermsPerFrame(prepared.frames, reconstructedNormalised);
        bundle->stedSpatialPerFrame = sdg::stedSpatialPerFrame(prepared.frames, reconstructedNormalised, d.faces);
    }
    return bundle;
}

}  // namespace studio
