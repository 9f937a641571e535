#include "bench/weight_fit_rows.h"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "sparsedg/evaluation/marker_fit.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/fit/local_drag.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/io/make_sequence.h"
// The solver's stages and kernels (public staged API); the benchmark times them one by one.
#include "sparsedg/solver/kernels.h"
#include "sparsedg/solver/splocs_stages.h"

namespace sdg::cli::bench {

void benchWeightFit(const RowInfo& info, const Decomposition& d, const MeshSequence& sequence, const PoseModel& model,
                    const Eigen::VectorXd& w0, int repeats) {
    const Positions start = model.poseNormalised(w0);
    const double diagonal = (start.colwise().maxCoeff() - start.colwise().minCoeff()).norm();
    const int V = static_cast<int>(start.rows());
    const int updates = std::max(repeats, 10);
    {
        RowInfo r = info;
        r.stage = "weight fit (construct)";
        r.notes = "WeightFit construction: the components per triangle";
        printRow(r, measure(repeats, [&](int) { WeightFit fresh(model); }));
    }
    // Local drags' geodesic falloffs: the heat method's matrices, factored at the first falloff.
    const LocalEditor editor(model);
    {
        RowInfo r = info;
        r.stage = "local drag: geodesics (once)";
        r.notes = "LocalEditor's first falloff: the heat method's factorisations and one source";
        printRow(r, measure(1, [&](int) { editor.falloff({0}, kDragFalloff); }));
    }
    for (int handles : {1, 3, 10}) {
        std::mt19937 rng(17);
        VertexTargets targets;
        targets.normalised = true;
        // The dragged handle (the first) is where the middle frame's pose moves most.
        const Positions goal = model.poseNormalised(d.solution.weights.row(d.frameCount() / 2).transpose());
        int farthest = 0;
        (goal - start).rowwise().norm().maxCoeff(&farthest);
        targets.vertices.push_back(farthest);
        while (static_cast<int>(targets.vertices.size()) < handles) {
            const int v = static_cast<int>(rng() % V);
            if (std::find(targets.vertices.begin(), targets.vertices.end(), v) == targets.vertices.end()) targets.vertices.push_back(v);
        }
        targets.positions.resize(handles, 3);
        for (int h = 0; h < handles; ++h) targets.positions.row(h) = start.row(targets.vertices[h]);
        WeightFit fit(model);
        RowInfo r = info;
        const std::string label = std::to_string(handles) + " handle" + (handles > 1 ? "s" : "");
        r.stage = "drag: grab, " + label;
        r.notes = "WeightFit::setTargets: one adjoint solve per handle";
        printRow(r, measure(repeats, [&](int) { fit.setTargets(targets); }, [&](int) { fit.setTargets(VertexTargets{}); }));
        fit.setTargets(targets);
        // Where an update's time goes: the handles' positions (every triangle decoded), the same
        // with their Jacobian, and the pose from the decoded gradients (one Laplacian solve).
        Eigen::MatrixXd jacobian;
        r.stage = "  handle positions, " + label;
        r.notes = "WeightFit::targetPositions: decode every triangle";
        printRow(r, measure(repeats, [&](int) { fit.targetPositions(w0); }));
        r.stage = "  + Jacobian, " + label;
        r.notes = "WeightFit::targetPositions with the Jacobian (3 x " + std::to_string(handles) + " by K)";
        printRow(r, measure(repeats, [&](int) { fit.targetPositions(w0, &jacobian); }));
        // As the studio's drag tool: handleFitOptions from the gesture's start weights, one
        // iteration per update, the stillness relaxed from update to update as the handles need.
        WeightFitOptions options = handleFitOptions();
        options.mu = 1e-8;
        options.maxIterations = 1;
        options.rankOneUpdates = true;
        options.anchor = w0;
        options.reachStages = 1;
        WeightFitResult result;
        result.weights = w0;
        result.stillness = options.stillness;
        int jacobians = 0, rejected = 0;
        // The dragged handle goes towards where it is in the middle frame's pose (a place the
        // components can reach), in 10 steps; the other handles stay.
        const Eigen::RowVector3d stepTo = (goal.row(targets.vertices[0]) - start.row(targets.vertices[0])) / 10.0;
        r.stage = "drag update, " + label;
        const Timing t = measure(
            updates,
            [&](int) {
                fit.setTargets(targets);
                options.stillness = result.stillness;
                result = fit.solve(result.weights, options);
                fit.previewPose(result.weights);
            },
            [&](int rep) {
                if (rep > 0) jacobians += result.iterations, rejected += result.rejectedSteps;
                targets.positions.row(0) += stepTo;
            });
        jacobians += result.iterations;
        rejected += result.rejectedSteps;
        const Positions x = fit.targetPositions(result.weights);
        double worst = 0;
        for (int h = 0; h < handles; ++h) worst = std::max(worst, (x.row(h) - targets.positions.row(h)).norm());
        r.notes = format("%.0f updates: setTargets + 1 iteration (Broyden, stillness relaxed as needed) + pose; per update %.2f "
                         "exact Jacobians, %.2f rejected steps; after the last, worst handle %.2f%% of the diagonal off "
                         "(first handle dragged %.1f%%)",
                         updates, double(jacobians) / updates, double(rejected) / updates, 100 * worst / diagonal,
                         100 * stepTo.norm() * updates / diagonal);
        printRow(r, t);
        r.stage = "  pose of the result, " + label;
        r.notes = "WeightFit::previewPose: the last solve's gradients, one Laplacian solve";
        printRow(r, measure(repeats, [&](int) { fit.previewPose(result.weights); }));

        // The same gesture as a local edit (the studio's and `fit --handles`' default falloff):
        // the press builds the LocalDrag, each update solves the masked weights and the offsets.
        for (int h = 0; h < handles; ++h) targets.positions.row(h) = start.row(targets.vertices[h]);
        const EditedPose before{w0, {}};
        std::unique_ptr<LocalDrag> drag;
        r.stage = "local drag: grab, " + label;
        r.notes = format("LocalDrag construction, falloff %.2g: the falloff, the masked model and its WeightFit (the "
                         "geodesics are factored once per result, above)", kDragFalloff);
        printRow(r, measure(repeats, [&](int) { drag = std::make_unique<LocalDrag>(editor, before, targets.vertices, kDragFalloff); }));
        LocalEditFit edit;
        edit.fit.stillness = options.stillness;
        jacobians = rejected = 0;
        r.stage = "local drag update, " + label;
        const Timing local = measure(
            updates,
            [&](int) {
                options.stillness = edit.fit.stillness;
                edit = drag->update(d.normalization.toInput(targets.positions), options, true);
            },
            [&](int rep) {
                if (rep > 0) jacobians += edit.fit.iterations, rejected += edit.fit.rejectedSteps;
                targets.positions.row(0) += stepTo;
            });
        jacobians += edit.fit.iterations;
        rejected += edit.fit.rejectedSteps;
        r.notes = format("%.0f updates as above on the masked components, + offsets + pose; per update %.2f exact Jacobians, "
                         "%.2f rejected steps; after the last the components took the handles %.1f%% of the way",
                         updates, double(jacobians) / updates, double(rejected) / updates, 100 * edit.componentShare);
        printRow(r, local);
    }
    // Mesh IK from 12 markers (the weights of fit --handles' default): farthest-point samples
    // rest, placed where the middle training frame's pose has them.
    {
        const Positions goal = model.pose(d.solution.weights.row(d.frameCount() / 2).transpose());
        const Positions rest = model.pose(Eigen::VectorXd::Zero(d.componentCount()));
        VertexTargets markers;
        markers.vertices = farthestPointMarkers(rest, std::min(12, V));  // as evaluate --markers picks them
        markers.positions.resize(static_cast<Eigen::Index>(markers.vertices.size()), 3);
        for (size_t i = 0; i < markers.vertices.size(); ++i) markers.positions.row(static_cast<Eigen::Index>(i)) = goal.row(markers.vertices[i]);
        HandleFit ik;
        RowInfo r = info;
        r.stage = "mesh IK, 12 markers";
        const Timing t = measure(repeats, [&](int) { ik = fitHandlesMeshIk(model, markers); });
        r.notes = format("fitHandlesMeshIk (the weights of fit --handles' default): %.0f linearisations over the starts; worst handle %.1e of the diagonal",
                         double(ik.fit.iterations), ik.worstShare);
        printRow(r, t);
        // The default of fit --handles: the same, then the thin plate over the surface.
        HandleFit plate;
        RowInfo p = info;
        p.stage = "thin plate from mesh IK, 12 markers";
        const Timing pt = measure(repeats, [&](int) { plate = fitHandlesThinPlate(model, markers); });
        p.notes = format("fitHandlesThinPlate (fit --handles' default): mesh IK, then its blend's misfit carried over the "
                         "surface; worst handle %.1e of the diagonal", plate.worstShare);
        printRow(p, pt);
    }
    // A whole frame: the middle input frame, its rigid motion removed as decompose removed it.
    const int f = sequence.frameCount() / 2;
    const Positions& input = sequence.frames[f];
    const Positions frame = d.normalization.toNormalised(
        d.frameMotions.empty() ? input : kabsch(input, d.normalization.toInput(d.reference)).apply(input));
    const Eigen::VectorXd featureFit = model.fitWeights(frame);
    WeightFit fit(model);
    WeightFitResult result;
    RowInfo r = info;
    r.stage = "whole-frame fit";
    const int frameRepeats = std::min(repeats, 3);  // seconds each
    const Timing t = measure(frameRepeats, [&](int) {
        fit.setWholeFrame(frame);
        result = fit.solve(featureFit);
    });
    const double count = 3.0 * V;
    r.notes = format("frame %.0f from its feature-space fit: %.0f Jacobians, E_rms %.4f -> %.4f", f, result.iterations,
                     1000 * std::sqrt(result.startObjective / count), 1000 * std::sqrt(result.objective / count));
    printRow(r, t);
    // Where a whole-frame iteration's time goes: the Jacobian (3V x K, forward: one solve of 3K
    // columns), of which the solve alone; then the Gauss-Newton matrix J^T J.
    Eigen::MatrixXd jacobian;
    r.stage = "  whole-frame Jacobian";
    r.notes = "WeightFit::targetPositions with the Jacobian, every vertex (3V x K)";
    printRow(r, measure(frameRepeats, [&](int) { fit.targetPositions(featureFit, &jacobian); }));
    if (model.reconstructor()) {
        Eigen::MatrixXd columns = Eigen::MatrixXd::Random(V, 3 * d.componentCount());
        r.stage = "  of which the solve";
        r.notes = "PoseReconstructor::solveLaplacian, 3K columns";
        printRow(r, measure(frameRepeats, [&](int) { model.reconstructor()->solveLaplacian(columns); }));
    }
    Eigen::MatrixXd normal;
    r.stage = "  J^T J";
    r.notes = "the Gauss-Newton matrix of the whole frame";
    printRow(r, measure(frameRepeats, [&](int) { normal.noalias() = jacobian.transpose() * jacobian; }));
    WeightFitOptions evaluation;
    evaluation.maxIterations = 30;
    evaluation.tolerance = 1e-6;
    r.stage = "whole-frame fit (evaluate)";
    const Timing te = measure(frameRepeats, [&](int) {
        fit.setWholeFrame(frame);
        result = fit.solve(featureFit, evaluation);
    });
    r.notes = format("as evaluate stops (1e-6 relative, 30 iterations): %.0f Jacobians, E_rms %.4f", result.iterations,
                     1000 * std::sqrt(result.objective / count));
    printRow(r, te);
}

}  // namespace sdg::cli::bench
