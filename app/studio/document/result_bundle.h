#pragma once
// A decomposition together with everything the studio derives from it once, in a worker thread:
// the pose model (its reconstruction factored once) and its local editor (edited poses with local
// edits: sdg::LocalEditor), every frame reproduced from its weights,
// per-frame errors against the loaded sequence, and per-component magnitudes, supports and peaks.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/core/progress.h"

namespace sdg {
class LocalEditor;  // fit/local_editor.h
}

namespace studio {

struct ResultBundle {
    std::shared_ptr<const sdg::Decomposition> decomposition;
    std::shared_ptr<const sdg::PoseModel> poses;
    std::shared_ptr<const sdg::LocalEditor> editor;  // of `poses` (declared after it: destroyed first)
    std::vector<sdg::Positions> reconstruction;  // per frame by the core's frame rule (input units)
    // Per frame, against the loaded sequence (empty without a matching sequence). E_rms per
    // frame = 1000 ||A_f - A~_f|| / sqrt(3V) and STED_s per frame, both on data normalised as
    // the decomposition normalised it (docs/method.md section 8).
    std::vector<double> ermsPerFrame;
    std::vector<double> stedSpatialPerFrame;
    std::vector<Eigen::VectorXd> magnitudes;  // per component: ||c_i^(k)|| per element
    std::vector<double> supportShare;         // per component, 0..1
    std::vector<double> peakMagnitude;        // per component
    // Locality per component (sparsedg/evaluation/locality.h): share of elements at >= 1% of the
    // peak, share of vertices the component alone at weight 1 moves by > 1% of the diagonal, and
    // whether it moves none that far (dead).
    std::vector<double> support1pct;
    std::vector<double> movingShare;
    std::vector<bool> dead;

    int componentCount() const { return decomposition ? decomposition->componentCount() : 0; }
    int frameCount() const { return decomposition ? decomposition->frameCount() : 0; }
    bool perTriangle() const { return decomposition && decomposition->method() == sdg::Method::DeformationGradient; }
    bool hasErrors() const { return !ermsPerFrame.empty(); }
};

// True when `sequence` has the decomposition's connectivity and frame count.
bool matchesSequence(const sdg::Decomposition& decomposition, const sdg::MeshSequence& sequence);

// Builds the bundle (stage "analysis", one step per frame). `sequence` may be null. With
// `forEditing` the local editor is also prepared (LocalEditor::prepare, the geodesics' factorisation
// and the Laplacian: 70-110 ms on ict-facehead) on this worker, not at the first drag press; the
// compare window's sides, which are never dragged, leave it out (it is built if ever asked for).
std::shared_ptr<const ResultBundle> analyseResult(std::shared_ptr<const sdg::Decomposition> decomposition,
                                                  const sdg::MeshSequence* sequence,
                                                  const sdg::ProgressCallback& progress = {}, bool forEditing = true);

}  // namespace studio
