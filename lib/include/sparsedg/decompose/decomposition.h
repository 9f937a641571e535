#pragma once
// The whole decomposition pipeline (docs/method.md section 1) and its result.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/geometry/triangle_quality.h"
#include "sparsedg/core/pose_library.h"
#include "sparsedg/decompose/lambda_choice_report.h"
#include "sparsedg/decompose/noise_level.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/representation/representation.h"
#include "sparsedg/solver/splocs_solver.h"

namespace sdg {

// "dg" / "vertex"; every enum's names are in settings_schema.h (enumName, parseEnum).
const char* methodName(Method method);

enum class Toggle { Auto, On, Off };

// Which rigid motion global motion removes from a frame: the least-squares motion of the whole
// mesh (Kabsch), or that of its largest rigid part (dominantRigidMotion in preprocess.h).
enum class RigidMotionFit { Whole, DominantPart };

// The sparsity weight applied to a block of b numbers: lambda (the paper), lambda sqrt(b/3)
// (group lasso's sqrt of the group size, relative to vertex blocks) or lambda b/3.
enum class LambdaScaling { None, Sqrt, Linear };

// Where lambda comes from: the setting as given, or chosen by validation on held-out training
// frames (pipeline/lambda_choice.h): captured data (noise, cloth, many frames) wants more sparsity
// than clean skinned data, and one fixed lambda cannot serve both.
enum class LambdaChoice { Fixed, Validation };

// The solver schedule of this project's default mode: iterate to a relative objective tolerance
// (the reference's 10 iterations stop while the objective still falls by up to 12% per
// iteration); SplocsParams' own defaults are the reference's (10 iterations, no tolerance).
SplocsParams defaultSolverParams();

// Every field is a row of the settings table (settings_schema.h), which names it in the CLI, the
// studio, the result file and `sparsedg info`: a new field needs a row there.
struct DecompositionSettings {
    Method method = Method::DeformationGradient;
    // solver.compat is the reference mode of the whole pipeline: no normalisation or alignment,
    // the reference's geodesics and solver steps (its defects included).
    SplocsParams solver = defaultSolverParams();
    double heatTimeFactor = 1.0;  // m of the heat method (compat mode uses 10)
    bool align = false;           // rigid alignment of every frame onto frame 0, motion discarded
    int threads = 0;              // 0 = all cores
    // Beyond the paper (docs/method.md section 9; setPaperMode() restores the paper's behaviour).
    // Defaults chosen from measurements on dembones-bone and ict-facehead (README).
    // remove each frame's rigid motion before the features, keep it, re-apply it to frames.
    // Auto = on for deformation gradients when some frame moves rigidly by more than 5 degrees or
    // 5% of the diagonal, off for vertices. Takes precedence over `align`.
    Toggle globalMotion = Toggle::Auto;
    // The motion global motion removes. Whole-mesh Kabsch puts a rotation into every triangle of
    // an articulated body (the best fit compromises between trunk and limbs); the dominant part's
    // motion leaves the trunk still and the limbs local. Deformation gradients only: `align` and
    // vertex SPLOCS (whose displacements are not rotation-invariant) use whole-mesh Kabsch.
    RigidMotionFit globalMotionFit = RigidMotionFit::DominantPart;
    // A component keeps only its heaviest connected region (SplocsParams::
    // connectedSupports). Auto = on for deformation gradients, off for vertices and compat mode.
    Toggle connectedSupports = Toggle::Auto;
    // Consistent rotation vectors over triangles and time. Auto = when a rotation exceeds 0.9 pi.
    Toggle rotationLifting = Toggle::Auto;
    // Linear (the paper's) since issue 14: a bending limb's arc lengths, so P - I, are linear in the
    // bend angle, and log P is not; log fit held-out articulated frames worse (docs/method.md 9).
    StretchRepresentation stretch = StretchRepresentation::Linear;
    // Lambda per block of b numbers (lambda, lambda sqrt(b/3), lambda b/3). None since the
    // connected supports and the edited-pose placement keep DG components local: b/3 then cost
    // error on every data set for little locality (docs/method.md section 9).
    LambdaScaling lambdaScaling = LambdaScaling::None;
    // Validation: solver.lambda is ignored on input; the result's settings hold the lambda chosen.
    LambdaChoice lambdaChoice = LambdaChoice::Fixed;
    // The sliver guard (deformation gradients only; docs/method.md section 4): triangles of
    // reference quality below this take their edge-neighbours' mean features (guardSlivers in
    // geometry/triangle_quality.h); 0 = off. 0.1 since issue 22: vertex noise on slivers took
    // components; no triangle of dembones-bone or the creatures is below it, 2 of ict-facehead's.
    double sliverGuard = 0.1;

    bool usesGlobalMotion() const;
    bool usesConnectedSupports() const;
    // What the solver receives: `solver` with lambda scaled per block (lambdaScaling) and
    // connectedSupports resolved (usesConnectedSupports; solver.connectedSupports is not read).
    SplocsParams solverParams() const;
    // The paper's (and reference's) exact choices for every option above, and its schedule
    // (10 outer iterations, no tolerance).
    void setPaperMode();
};

struct Decomposition {
    DecompositionSettings settings;
    Triangles faces;
    std::vector<std::string> frameNames;
    std::vector<SequenceRange> sequences;  // the sequences trained on as one set; empty: one
    Positions reference;                  // frame 0 in the decomposition's (normalised, aligned) space
    Normalization normalization;          // maps that space back to input units
    std::vector<RigidMotion> frameMotions;  // per frame, when alignment was applied (else empty)
    bool globalMotionApplied = false;     // frames are reproduced with their motion re-applied
    bool rotationsLifted = false;         // rotation vectors were made consistent (RotationLifting)
    SplocsResult solution;                // W, C (in feature units: normalised displacement or q), ...
    // What the input said about the reference's surface (texture coordinates, normal slots,
    // materials, polygons, vertex order: core/surface.h), for the exports; result file group
    // /surface. Empty for inputs without any.
    Surface surface;
    // Named poses the user saved (the studio's pose library; result file group /poses). Empty
    // after a decomposition; when not empty its componentCount() is K.
    PoseLibrary poses;
    // How lambda was chosen, when settings.lambdaChoice is Validation (empty otherwise; result
    // file group /lambda_choice).
    LambdaChoiceReport lambdaChoice;
    // The training frames' vertex noise level (decompose() measures it; result file group
    // /noise_level; not measured for a file without it).
    NoiseLevel noiseLevel;

    Method method() const { return settings.method; }
    const Representation& representation() const { return representationOf(settings.method); }
    int blockSize() const { return representation().blockSize(); }
    int componentCount() const { return static_cast<int>(solution.weights.cols()); }
    int frameCount() const { return static_cast<int>(solution.weights.rows()); }
    int elementCount() const;  // vertices or triangles
    // ||c_i^(k)|| per element for component k (|q| for deformation gradients).
    Eigen::VectorXd componentMagnitude(int k) const;
    // Share of elements where component k is non-zero (the "support").
    double supportShare(int k) const;
    // The sliver guard of settings.sliverGuard on the reference's triangles (guards nothing for
    // vertex SPLOCS): what the training features went through, and unseen frames' must.
    SliverGuard sliverGuard() const;
};

// A sequence after pre-processing (section 3): aligned (optional) and normalised frames.
struct PreparedSequence {
    Triangles faces;
    std::vector<Positions> frames;          // decomposition space
    std::vector<std::string> frameNames;
    std::vector<SequenceRange> sequences;   // as MeshSequence::sequences (empty: one sequence)
    Normalization normalization;            // decomposition space -> input units
    std::vector<RigidMotion> frameMotions;  // input frame -> aligned placement (empty: none)
    bool globalMotionApplied = false;       // the motions are to be re-applied (not discarded)
    Surface surface;                        // the input's (MeshSequence::surface), for the result

    // Frame f's positions (decomposition space) moved back to the input placement, still in
    // normalised units: what errors are measured on when global motion is re-applied.
    Positions toInputPlacement(int f, const Positions& x) const;
};

// Alignment and normalisation as `settings` ask (none in compat mode). Every frame of every
// sequence of a set is aligned onto frame 0 of the first.
PreparedSequence prepareSequence(const MeshSequence& sequence, const DecompositionSettings& settings);
// The same frames, subset (keeps the normalisation, the matching motions and the sequences that
// still have frames, counted within the subset).
PreparedSequence selectFrames(const PreparedSequence& prepared, const std::vector<int>& frames);

// Geodesics, features and SPLOCS on prepared frames with settings.solver.lambda as given
// (settings.lambdaChoice is not read: the pipeline's decomposePrepared, pipeline/decompose.h,
// chooses lambda first when asked). Progress stages: "geodesics", "features", "init",
// "iteration". Throws ParameterError, InputError or Cancelled.
Decomposition solveDecomposition(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                 const ProgressCallback& progress = {});

}  // namespace sdg
