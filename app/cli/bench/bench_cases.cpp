#include "bench/bench_cases.h"

#include "bench/drag_rows.h"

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
#include "sparsedg/io/importer.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/io/make_sequence.h"
// The solver's stages and kernels (public staged API); the benchmark times them one by one.
#include "sparsedg/solver/kernels.h"
#include "sparsedg/solver/splocs_stages.h"
#include "bench/bench_measurement.h"
#include "bench/synthetic_sequence.h"
#include "bench/weight_fit_rows.h"

namespace sdg::cli::bench {

namespace fs = std::filesystem;

DecompositionSettings makeSettings(Method method, int K, double dMin, double dMax, int iterations, bool compat) {
    DecompositionSettings s;
    if (compat) s.setPaperMode();
    s.method = method;
    s.solver.compat = compat;
    s.heatTimeFactor = compat ? 10.0 : 1.0;
    s.solver.components = K;
    s.solver.dMin = dMin;
    s.solver.dMax = dMax;
    s.solver.iterations = iterations;
    s.solver.tolerance = 0;  // a fixed schedule: every run does all iterations
    return s;
}

const char* solverName(ComponentSolver s) { return s == ComponentSolver::Admm ? "admm" : "fast"; }

std::string describe(const Case& c) {
    std::string d = c.label;
    return d.size() > 22 ? d.substr(0, 22) : d;
}

// The solver's parameters as decomposePrepared gives them (per-block lambda scaling).
SplocsParams solverParams(const DecompositionSettings& s) {
    return s.solverParams();
}

void runCase(const Case& c, int repeats, int decomposeRepeats) {
    const DecompositionSettings& s = c.settings;
    const bool vertexMode = s.method == Method::Vertex;
    const int b = vertexMode ? 3 : 9;
    const int K = s.solver.components;
    RowInfo info;
    info.data = describe(c);
    info.k = K;

    // Loading (or generating).
    MeshSequence sequence;
    {
        RowInfo r = info;
        r.stage = c.folder.empty() ? "generate synthetic" : "load frames";
        const Timing t = measure(c.folder.empty() ? 1 : repeats, [&](int) {
            sequence = c.folder.empty() ? syntheticSequence(c.synthTriangles, c.synthFrames) : loadSequence(c.folder, {});
        });
        r.n = vertexMode ? sequence.vertexCount() : sequence.triangleCount();
        r.frames = sequence.frameCount();
        r.notes = std::to_string(sequence.vertexCount()) + " vertices, " + std::to_string(sequence.triangleCount()) + " triangles";
        printRow(r, t);
    }
    info.n = vertexMode ? sequence.vertexCount() : sequence.triangleCount();
    info.frames = sequence.frameCount();
    const int F = sequence.frameCount();
    const int N = static_cast<int>(info.n);

    if (c.stages) {
        PreparedSequence prepared;
        {
            RowInfo r = info;
            r.stage = "preprocess";
            r.notes = s.solver.compat ? "compat: none" : "normalise" + std::string(s.usesGlobalMotion() ? ", remove rigid motion" : "");
            printRow(r, measure(repeats, [&](int) { prepared = prepareSequence(sequence, s); }));
        }
        const Positions& reference = prepared.frames[0];
        Eigen::MatrixXd X(F, static_cast<Eigen::Index>(b) * N);
        {
            RowInfo r = info;
            r.stage = vertexMode ? "features (displacements)" : "features (DG, all frames)";
            r.notes = vertexMode ? "" : "gradients, polar, log; no rotation lifting";
            printRow(r, measure(repeats, [&](int) {
                         if (vertexMode) {
                             for (int f = 0; f < F; ++f) {
                                 const Positions d = prepared.frames[f] - reference;
                                 X.row(f) = Eigen::Map<const Eigen::RowVectorXd>(d.data(), d.size());
                             }
                         } else {
                             const DeformationGradients gradients(reference, prepared.faces);
                             for (int f = 0; f < F; ++f) {
                                 const Features q = gradients.features(prepared.frames[f], s.stretch);
                                 X.row(f) = Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
                             }
                         }
                     }));
        }
        HeatGeodesicsOptions geo;
        geo.timeFactor = s.solver.compat ? 10.0 : s.heatTimeFactor;
        geo.compat = s.solver.compat;
        std::unique_ptr<HeatGeodesics> vg;
        std::unique_ptr<TriangleGeodesics> tg;
        {
            RowInfo r = info;
            r.stage = "geodesics: factor";
            r.notes = vertexMode ? "heat method on the mesh" : "heat method on the centroid-split mesh";
            printRow(r, measure(repeats, [&](int) {
                         vg.reset();
                         tg.reset();
                         if (vertexMode)
                             vg = std::make_unique<HeatGeodesics>(reference, prepared.faces, geo);
                         else
                             tg = std::make_unique<TriangleGeodesics>(reference, prepared.faces, geo);
                     }));
        }
        {
            RowInfo r = info;
            r.stage = "geodesics: one source";
            r.notes = "distances from one element (uncached)";
            printRow(r, measure(repeats, [&](int rep) {
                         const int source = static_cast<int>((static_cast<long long>(rep) * 7919 + 17) % N);
                         if (vertexMode)
                             vg->distancesFrom(source);
                         else
                             tg->distancesFrom(source);
                     }));
        }
        const ElementDistances distances = [&](int i) -> const Eigen::VectorXd& {
            return vertexMode ? vg->distancesFrom(i) : tg->distancesFrom(i);
        };
        const SplocsParams params = solverParams(s);
        // Connected supports (the dg default) walk the element adjacency, as decompose builds it.
        const ElementAdjacency adjacency = !params.connectedSupports ? ElementAdjacency()
                                           : vertexMode ? vertexAdjacency(prepared.faces, static_cast<int>(reference.rows()))
                                                        : triangleAdjacency(prepared.faces);
        std::unique_ptr<SplocsSolver> state;
        {
            RowInfo r = info;
            r.stage = "init";
            r.notes = "greedy, K components (first repeat also solves the geodesics)";
            printRow(r, measure(repeats, [&](int) {
                         state = std::make_unique<SplocsSolver>(X, b, distances, params, ProgressCallback(), &adjacency);
                         state->initialise();
                     }));
        }
        std::unique_ptr<SplocsSolver> work;
        {
            RowInfo r = info;
            r.stage = "weight step";
            r.notes = "Gauss-Seidel on F x K and K x K";
            printRow(r, measure(
                            repeats, [&](int) { work->updateWeights(); },
                            [&](int) { work = std::make_unique<SplocsSolver>(*state); }));
        }
        const SplocsSolver afterWeights = *work;
        {
            RowInfo r = info;
            r.stage = "Lambda step";
            r.notes = "centres, penalties (distance fields cached after the first repeat)";
            printRow(r, measure(
                            repeats, [&](int) { work->updateLambda(); },
                            [&](int) { work = std::make_unique<SplocsSolver>(afterWeights); }));
        }
        const SplocsSolver afterLambda = *work;
        // The plain GEMM of the component step's shape, in this run: Eigen in the build's own
        // instruction set, and the kernel the solver uses (AVX2 + FMA when the CPU has them).
        double eigenGemm = 0, kernelGemm = 0;
        {
            const Eigen::Index cols = static_cast<Eigen::Index>(b) * N;
            Eigen::MatrixXd A = Eigen::MatrixXd::Random(K, K), B = Eigen::MatrixXd::Random(K, cols), Cm(K, cols);
            const double flops = 2.0 * K * K * static_cast<double>(cols);
            Cm.setZero();
            const Timing te = measure(repeats, [&](int) { Cm.noalias() += A * B; });
            const Timing tk = measure(repeats, [&](int) {
                kernels::gemm(false, false, K, cols, K, 1.0, A.data(), K, B.data(), K, 1.0, Cm.data(), K);
            });
            eigenGemm = flops / te.median / 1e9;
            kernelGemm = flops / tk.median / 1e9;
            RowInfo r = info;
            r.stage = "plain GEMM KxK by KxbN";
            r.notes = format("Eigen (build's ISA): %.1f GFLOP/s", eigenGemm);
            printRow(r, te);
            r.stage = "plain GEMM, solver kernel";
            r.notes = format("%.1f GFLOP/s, ", kernelGemm) + kernels::instructionSet();
            printRow(r, tk);
        }
        for (ComponentSolver solver : {ComponentSolver::Admm, ComponentSolver::Fast}) {
            if (s.solver.compat && solver == ComponentSolver::Fast) continue;
            double inner = 0, useful = 0, product = 0, stepSeconds = 0;
            std::vector<double> stepTimes;
            const Timing t = measure(
                repeats,
                [&](int) {
                    work->updateComponents();
                    const ComponentStepStats& st = work->componentStep().stats();
                    inner = st.innerIterations, useful = st.usefulFlops, product = st.productFlops;
                    stepTimes.push_back(st.seconds);
                },
                [&](int) {
                    work = std::make_unique<SplocsSolver>(afterLambda);
                    work->setComponentSolver(solver);
                });
            std::sort(stepTimes.begin(), stepTimes.end());
            stepSeconds = stepTimes[stepTimes.size() / 2];
            // Dense-equivalent: 2 K^2 bN per inner iteration of the reference schedule (its
            // admmIterations steps) plus the right-hand side product, whatever the code does;
            // useful: the flops the code performs (single-precision ones counted the same).
            const double cols = static_cast<double>(b) * N;
            const double dense = 2.0 * K * K * cols * params.admmIterations + product;
            RowInfo r = info;
            r.iterations = 1;
            r.stage = std::string("component step (") + solverName(solver) + ")";
            r.notes = format("step %.3f s: dense-eq %.1f GFLOP/s, useful %.1f GFLOP/s = ", stepSeconds, dense / stepSeconds / 1e9,
                             (useful + product) / stepSeconds / 1e9) +
                      format("%.0f%% of the plain GEMM (kernel); %.0f ADMM steps", 100.0 * (useful + product) / stepSeconds / 1e9 / kernelGemm,
                             inner) +
                      (solver == ComponentSolver::Fast ? " (float, over-relaxed)" : " (double)") + "; wall incl. products";
            printRow(r, t);
        }
        {
            RowInfo r = info;
            r.stage = "products sXC^T, CC^T";
            r.notes = "after a component step (sparse C)";
            printRow(r, measure(repeats, [&](int) { work->updateProducts(); }));
            r.stage = "objective";
            r.notes = "";
            double e = 0;
            const Timing t = measure(repeats, [&](int) { e = work->objective(); });
            r.objective = format("%.3f", e);
            printRow(r, t);
        }
    }

    // Whole decompositions, and poses from the last one.
    std::unique_ptr<Decomposition> last;
    std::vector<std::pair<ComponentSolver, double>> finals;
    for (ComponentSolver solver : c.solvers) {
        DecompositionSettings ds = s;
        ds.solver.componentSolver = s.solver.compat ? ComponentSolver::Admm : solver;
        RowInfo r = info;
        r.stage = std::string("decompose (") + solverName(ds.solver.componentSolver) + ")";
        r.iterations = ds.solver.iterations;
        const Timing t = measure(decomposeRepeats, [&](int) { last = std::make_unique<Decomposition>(decompose(sequence, ds)); });
        const double e = last->solution.objective.empty() ? 0.0 : last->solution.objective.back();
        finals.push_back({ds.solver.componentSolver, e});
        r.objective = format("%.6f", e);
        double support = 0;
        for (int k = 0; k < last->componentCount(); ++k) support += last->supportShare(k);
        r.notes = std::to_string(last->solution.iterationsRun) +
                  format(" iterations run, mean support %.1f%%", 100.0 * support / std::max(1, last->componentCount()));
        if (finals.size() == 2)
            r.notes += std::string("; objective ") + solverName(finals[1].first) + " / " + solverName(finals[0].first) +
                       format(" = %.5f", finals[1].second / finals[0].second);
        printRow(r, t);
    }
    if (last) {
        const Eigen::VectorXd w0 = last->solution.weights.row(last->frameCount() - 1).transpose();
        std::unique_ptr<PoseModel> model;
        RowInfo r = info;
        r.stage = "pose model (factor)";
        r.notes = "PoseModel construction";
        printRow(r, measure(repeats, [&](int) { model = std::make_unique<PoseModel>(*last); }));
        r.stage = "pose from scratch";
        r.notes = "PoseModel::previewPose, all K weights";
        printRow(r, measure(
                        repeats, [&](int) { model->previewPose(w0); },
                        [&](int) { model = std::make_unique<PoseModel>(*last); }));
        Eigen::VectorXd w = w0;
        model->previewPose(w);
        // What the studio draws while a slider is dragged (the plain solve), and once it is let go.
        r.stage = "pose, one weight changed";
        r.notes = "PoseModel::previewPose after a slider move";
        printRow(r, measure(repeats, [&](int) { model->previewPose(w); }, [&](int rep) { w(rep % w.size()) += 0.05; }));
        r.stage = "settled pose, one weight changed";
        r.notes = "PoseModel::pose (stiffened undeformed triangles: one factorisation)";
        model->pose(w);  // builds the stiffened solve's ordering once
        printRow(r, measure(repeats, [&](int) { model->pose(w); }, [&](int rep) { w(rep % w.size()) -= 0.05; }));
        // The studio computes poses on its GUI thread without an OpenMP team (gui_thread_setup.h).
        const int threads = omp_get_max_threads();
        omp_set_num_threads(1);
        r.stage = "pose, one weight changed";
        r.notes = "previewPose on one thread, as the studio's GUI thread";
        printRow(r, measure(repeats, [&](int) { model->previewPose(w); }, [&](int rep) { w(rep % w.size()) += 0.05; }));
        r.stage = "settled pose, one weight changed";
        r.notes = "pose on one thread, as the studio's GUI thread";
        printRow(r, measure(repeats, [&](int) { model->pose(w); }, [&](int rep) { w(rep % w.size()) -= 0.05; }));
        benchWeightFit(info, *last, sequence, *model, w0, repeats);
        benchDragRows(info, *last, *model, w0, repeats);
        omp_set_num_threads(threads);
    }
}

}  // namespace sdg::cli::bench
