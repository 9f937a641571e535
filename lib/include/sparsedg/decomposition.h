#pragma once
// The whole decomposition pipeline (METHOD.md section 1) and its result.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sparsedg/mesh.h"
#include "sparsedg/preprocess.h"
#include "sparsedg/progress.h"
#include "sparsedg/splocs_solver.h"

namespace sdg {

enum class Method {
    DeformationGradient,  // Huang et al. 2014: per-triangle q = [log U; P - I], block size 9
    Vertex,               // Neumann et al. 2013: vertex displacements, block size 3
};
const char* methodName(Method method);  // "dg" / "vertex"
Method parseMethod(const std::string& name);  // throws ParameterError

struct DecompositionSettings {
    Method method = Method::DeformationGradient;
    SplocsParams solver;
    double heatTimeFactor = 1.0;  // m of the heat method (compat mode uses 10)
    bool align = false;           // rigid alignment of every frame onto frame 0 before normalising
    bool compat = false;          // reference behaviour: no normalisation/alignment, reference geodesics
    int threads = 0;              // 0 = all cores
};

struct Decomposition {
    DecompositionSettings settings;
    Triangles faces;
    std::vector<std::string> frameNames;
    Positions reference;                  // frame 0 in the decomposition's (normalised, aligned) space
    Normalization normalization;          // maps that space back to input units
    std::vector<RigidMotion> frameMotions;  // per frame, when alignment was applied (else empty)
    SplocsResult solver;                  // W, C (in feature units: normalised displacement or q), ...

    Method method() const { return settings.method; }
    int blockSize() const { return settings.method == Method::Vertex ? 3 : 9; }
    int componentCount() const { return static_cast<int>(solver.weights.cols()); }
    int frameCount() const { return static_cast<int>(solver.weights.rows()); }
    int elementCount() const;  // vertices or triangles
    // ||c_i^(k)|| per element for component k (|q| for deformation gradients).
    Eigen::VectorXd componentMagnitude(int k) const;
    // Share of elements where component k is non-zero (the "support").
    double supportShare(int k) const;
};

// A sequence after pre-processing (section 3): aligned (optional) and normalised frames.
struct PreparedSequence {
    Triangles faces;
    std::vector<Positions> frames;          // decomposition space
    std::vector<std::string> frameNames;
    Normalization normalization;            // decomposition space -> input units
    std::vector<RigidMotion> frameMotions;  // input frame -> aligned placement (empty: none)
};

// Alignment and normalisation as `settings` ask (none in compat mode).
PreparedSequence prepareSequence(const MeshSequence& sequence, const DecompositionSettings& settings);
// The same frames, subset (keeps the normalisation and the matching motions).
PreparedSequence selectFrames(const PreparedSequence& prepared, const std::vector<int>& frames);

// Geodesics, features and SPLOCS on prepared frames.
Decomposition decomposePrepared(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                const ProgressCallback& progress = {});

// Runs the pipeline on a loaded sequence. Progress stages: "preprocess", "geodesics",
// "features", "init", "iteration". Throws ParameterError, InputError or Cancelled.
Decomposition decompose(const MeshSequence& sequence, const DecompositionSettings& settings,
                        const ProgressCallback& progress = {});

}  // namespace sdg
