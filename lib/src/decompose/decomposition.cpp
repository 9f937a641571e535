// The decomposition pipeline, docs/method.md section 1: pre-process, geodesics, features, SPLOCS.
#include "sparsedg/decompose/decomposition.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <sstream>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/core/memory_estimate.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/core/thread_scope.h"
#include "sparsedg/geometry/rotation_lifting.h"

namespace sdg {

SplocsParams defaultSolverParams() {
    SplocsParams p;
    p.iterations = 100;
    p.tolerance = 1e-3;
    p.constraint = WeightConstraint::Automatic;
    return p;
}

SplocsParams DecompositionSettings::solverParams() const {
    // The settings keep the user's lambda; the solver gets the per-block one.
    SplocsParams p = solver;
    const Representation& representation = representationOf(method);
    const double b = representation.blockSize();
    if (lambdaScaling == LambdaScaling::Sqrt) p.lambda *= std::sqrt(b / 3.0);
    if (lambdaScaling == LambdaScaling::Linear) p.lambda *= b / 3.0;
    p.connectedSupports = usesConnectedSupports();
    if (p.constraint == WeightConstraint::Automatic)
        p.constraint = solver.compat ? WeightConstraint::NonNegative : representation.automaticConstraint();
    return p;
}

bool DecompositionSettings::usesConnectedSupports() const {
    if (solver.compat) return false;
    return connectedSupports == Toggle::On ||
           (connectedSupports == Toggle::Auto && representationOf(method).localUnderRotation());
}

bool DecompositionSettings::usesGlobalMotion() const {
    if (solver.compat) return false;
    return globalMotion == Toggle::On ||
           (globalMotion == Toggle::Auto && representationOf(method).localUnderRotation());
}

void DecompositionSettings::setPaperMode() {
    globalMotion = Toggle::Off;
    connectedSupports = Toggle::Off;
    solver.constraint = WeightConstraint::NonNegative;
    rotationLifting = Toggle::Off;
    stretch = StretchRepresentation::Linear;
    lambdaScaling = LambdaScaling::None;
    lambdaChoice = LambdaChoice::Fixed;
    sliverGuard = 0.0;
    solver.tolerance = 0;
    solver.iterations = 10;
}

Positions PreparedSequence::toInputPlacement(int f, const Positions& x) const {
    if (!globalMotionApplied || frameMotions.empty()) return x;  // --align alone: the aligned placement
    return normalization.toNormalised(frameMotions.at(f).applyInverse(normalization.toInput(x)));
}

int Decomposition::elementCount() const { return representation().elementCount(reference, faces); }

Eigen::VectorXd Decomposition::componentMagnitude(int k) const {
    const int b = blockSize(), n = elementCount();
    Eigen::VectorXd m(n);
    for (int i = 0; i < n; ++i) m(i) = solution.components.row(k).segment(b * i, b).norm();
    return m;
}

double Decomposition::supportShare(int k) const {
    const Eigen::VectorXd m = componentMagnitude(k);
    if (m.size() == 0) return 0;
    const double peak = m.maxCoeff();
    if (!(peak > 0)) return 0;
    // ADMM's shrink gives exact zeros; the relative floor only guards against round-off.
    return static_cast<double>((m.array() > 1e-12 * peak).count()) / static_cast<double>(m.size());
}

SliverGuard Decomposition::sliverGuard() const {
    if (!representation().elementsAreTriangles() || !(settings.sliverGuard > 0)) return {};
    return SliverGuard(faces, triangleQualities(reference, faces), settings.sliverGuard);
}

namespace {

// Principal log angles this close to pi suggest that some rotation wrapped around.
constexpr double kAutoLiftingAngle = 0.9 * M_PI;

// Rigid motion worth removing: a rotation above 5 degrees or a translation above 5% of the
// reference's bounding-box diagonal in some frame.
bool significantMotion(const std::vector<RigidMotion>& motions, const Positions& reference) {
    const double diagonal = (reference.colwise().maxCoeff() - reference.colwise().minCoeff()).norm();
    const Eigen::RowVector3d centroid = reference.colwise().mean();
    for (const RigidMotion& m : motions) {
        const double angle = Eigen::AngleAxisd(m.rotation).angle();
        // How far the motion moves the reference centroid: rotation about the origin included.
        const double shift = (centroid * m.rotation.transpose() + m.translation - centroid).norm();
        if (angle > 5.0 * M_PI / 180.0 || shift > 0.05 * diagonal) return true;
    }
    return false;
}

// Whether the sequence has a dominant rigid part: the dominant fits keep, on average over the
// frames, at least twice the share of vertices in place (within 1% of the diagonal) that the
// whole-mesh fits keep. A body with a trunk does (planted creature: 54% against 18%,
// cactus-poses: 58% against 12%); a limb of two similar bones does not (dembones-bone: 17%
// against 14%), and there the dominant fit picks either bone, frame by frame, and puts the
// whole rotation into the other.
bool hasDominantPart(const std::vector<RigidMotion>& dominant, const std::vector<RigidMotion>& whole,
                     const std::vector<Positions>& frames) {
    const Positions& reference = frames[0];
    const double tolerance = 0.01 * (reference.colwise().maxCoeff() - reference.colwise().minCoeff()).norm();
    double dominantShare = 0, wholeShare = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
        dominantShare += rigidShare(dominant[f], frames[f], reference, tolerance);
        wholeShare += rigidShare(whole[f], frames[f], reference, tolerance);
    }
    return dominantShare >= 2.0 * wholeShare;
}

}  // namespace

PreparedSequence prepareSequence(const MeshSequence& sequence, const DecompositionSettings& settings) {
    const int F = sequence.frameCount();
    if (F < 2) throw InputError("the sequence has " + std::to_string(F) + " frame(s); a decomposition needs at least 2");
    if (sequence.vertexCount() < 3 || sequence.triangleCount() < 1) throw InputError("the sequence has no triangles");
    PreparedSequence prepared;
    prepared.faces = sequence.faces;
    prepared.frameNames = sequence.frameNames;
    prepared.sequences = sequence.sequences;
    prepared.frames = sequence.frames;
    prepared.surface = sequence.surface;
    if (settings.solver.compat) return prepared;  // the reference solver receives aligned, normalised data
    const bool motionWanted = settings.usesGlobalMotion();
    if (settings.align || motionWanted) {
        prepared.frameMotions.resize(F);
        // Only a representation local under rotation gains from the dominant part's motion
        // (Representation::localUnderRotation); vertex SPLOCS keeps the whole-mesh fit.
        bool robust = motionWanted && settings.globalMotionFit == RigidMotionFit::DominantPart &&
                      representationOf(settings.method).localUnderRotation();
        const Positions& reference = sequence.frames[0];
        for (int f = 0; f < F; ++f) prepared.frameMotions[f] = kabsch(sequence.frames[f], reference);
        if (robust) {
            std::vector<RigidMotion> dominant(static_cast<size_t>(F));
            for (int f = 0; f < F; ++f) dominant[f] = dominantRigidMotion(sequence.frames[f], reference);
            robust = hasDominantPart(dominant, prepared.frameMotions, sequence.frames);
            if (robust) prepared.frameMotions = std::move(dominant);
        }
        for (int f = 0; f < F; ++f) {
            const Positions& frame = sequence.frames[f];
            RigidMotion& m = prepared.frameMotions[f];
            // The dominant part's rotation with the centroids' translation: features see only the
            // rotation, and every aligned frame keeps frame 0's centroid (frame_reproduction.h
            // places reproduced frames by it).
            if (robust) m.translation = reference.colwise().mean() - frame.colwise().mean() * m.rotation.transpose();
        }
        // Auto: only real rigid motion is removed. On local deformations (a face, a waving hand)
        // the best-fit motion is a small artefact of the deformation itself, and removing it
        // would put a little rotation into every triangle and spread the components.
        prepared.globalMotionApplied = settings.globalMotion == Toggle::On ||
                                (motionWanted && significantMotion(prepared.frameMotions, sequence.frames[0]));
        if (!settings.align && !prepared.globalMotionApplied) {
            prepared.frameMotions.clear();
        } else {
            for (int f = 0; f < F; ++f) prepared.frames[f] = prepared.frameMotions[f].apply(sequence.frames[f]);
        }
    }
    prepared.normalization = computeNormalization(prepared.frames);
    for (Positions& frame : prepared.frames) frame = prepared.normalization.toNormalised(frame);
    return prepared;
}

PreparedSequence selectFrames(const PreparedSequence& prepared, const std::vector<int>& frames) {
    PreparedSequence subset;
    subset.faces = prepared.faces;
    subset.normalization = prepared.normalization;
    subset.globalMotionApplied = prepared.globalMotionApplied;
    subset.surface = prepared.surface;
    subset.sequences = selectRanges(prepared.sequences, frames);
    for (int f : frames) {
        subset.frames.push_back(prepared.frames.at(f));
        if (f < static_cast<int>(prepared.frameNames.size())) subset.frameNames.push_back(prepared.frameNames[f]);
        if (!prepared.frameMotions.empty()) subset.frameMotions.push_back(prepared.frameMotions.at(f));
    }
    return subset;
}

Decomposition solveDecomposition(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                 const ProgressCallback& progress) {
    ThreadScope threads(settings.threads);
    const int F = static_cast<int>(prepared.frames.size());
    if (F < 2) throw InputError("the sequence has " + std::to_string(F) + " frame(s); a decomposition needs at least 2");
    const int V = static_cast<int>(prepared.frames[0].rows());
    Decomposition result;
    result.settings = settings;
    result.faces = prepared.faces;
    result.frameNames = prepared.frameNames;
    result.sequences = prepared.sequences;
    result.normalization = prepared.normalization;
    result.frameMotions = prepared.frameMotions;
    result.globalMotionApplied = prepared.globalMotionApplied;
    result.surface = prepared.surface;
    result.reference = prepared.frames[0];
    const Representation& representation = result.representation();
    const int b = representation.blockSize();
    const int elements = representation.elementCount(result.reference, result.faces);
    validate(result.settings.solver, elements);
    if (!(settings.heatTimeFactor > 0) || !std::isfinite(settings.heatTimeFactor))
        throw ParameterError("the heat time factor m must be a finite number > 0");
    checkMemory(estimateDecompositionBytes(F, elements, b, settings.solver.components, V));

    // Geodesic distances on the reference, factored once and cached per source (section 6).
    reportProgress(progress, {"geodesics", 1, 1, 0.0, "factoring"});
    HeatGeodesicsOptions geo;
    geo.timeFactor = settings.solver.compat ? 10.0 : settings.heatTimeFactor;
    geo.compat = settings.solver.compat;
    const std::unique_ptr<SupportGeometry> support = representation.supportGeometry(result.reference, result.faces, geo);
    const ElementDistances distances = [&](int i) -> const Eigen::VectorXd& { return support->distancesFrom(i); };

    // The data matrix: one row per frame, frame 0's zero row included (section 1, decision).
    Eigen::MatrixXd X = representation.features(prepared.frames, result.reference, result.faces, settings.stretch, progress);
    if (representation.hasRotations()) {
        const bool lift = settings.rotationLifting == Toggle::On ||
                          (settings.rotationLifting == Toggle::Auto && !settings.solver.compat &&
                           maxRotationAngle(X) > kAutoLiftingAngle);
        if (lift) {
            reportProgress(progress, {"features", F, F, 0.0, "making rotation vectors consistent"});
            // Each sequence from its own first frame: its frame 0 has no temporal neighbour.
            RotationLifting(result.faces).liftSequence(X, sequenceStarts(prepared.sequences));
            result.rotationsLifted = true;
        }
    }
    result.sliverGuard().apply(X);  // after lifting: neighbours' lifted values
    const SplocsParams params = settings.solverParams();
    if (!X.allFinite()) throw InputError("the features contain NaN or infinite values (a degenerate frame?)");

    ElementAdjacency adjacency;
    if (params.connectedSupports)
        adjacency = representation.adjacency(result.faces, V);
    result.solution = solveSplocs(X, b, distances, params, progress, &adjacency);
    return result;
}

}  // namespace sdg
