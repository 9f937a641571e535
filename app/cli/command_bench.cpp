// sparsedg bench: the stages of a decomposition timed one by one on the repository's and synthetic data
// (docs/performance.md). Every row: data, N, F, K, iterations, threads, wall time (median of the
// repeats, with min-max), CPU time, peak memory of the row, and for decompositions the objective.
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
#include "sparsedg/model/decomposition.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/model/pose_model.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/model/settings_schema.h"
#include "sparsedg/model/pose_reconstructor.h"
#include "sparsedg/model/weight_fit.h"
#include "sparsedg/io/sequence_loader.h"
// The solver's stages and kernels (public staged API); the benchmark times them one by one.
#include "sparsedg/solver/kernels.h"
#include "sparsedg/solver/splocs_stages.h"

namespace sdg::cli {

namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "usage: sparsedg bench [--suite quick|full] [--data NAME|FOLDER|FILE.h5] [--synthetic TRIANGLES,FRAMES] [options]\n"
    "\n"
    "Times the stages of a decomposition separately (loading, features, geodesic factorisation and\n"
    "one source, initialisation, weight step, Lambda step, component step with both solvers and the\n"
    "products after it, the whole decomposition, pose reconstruction) and prints one row per stage:\n"
    "data, N (elements), F, K, iterations, threads, wall time (median of the repeats, min-max), CPU\n"
    "time, the row's peak memory and, for decompositions, the final objective. The component step\n"
    "also shows GFLOP/s (dense-equivalent 2 K^2 bN per inner iteration, and useful flops) next to a\n"
    "plain GEMM of the same K x K by K x bN shape measured in the same run. After the poses, on one\n"
    "thread: the weight fit (WeightFit) of drags with 1, 3 and 10 handles (grab, handle positions,\n"
    "exact Jacobian, a drag update with its pose) and of a whole frame in vertex space.\n"
    "\n"
    "  --suite quick|full      quick (default): splocs-cyl5k compat K=50 vertex; ict-facehead dg K=100\n"
    "                          d 0.1-0.5, decomposition 10 iterations. full: the same with the paper's\n"
    "                          100 iterations for both component solvers (the reference schedule and\n"
    "                          fast), and the synthetic Face-size sequence 46853,384, K=50, 50 iterations\n"
    "  --data NAME|FOLDER|FILE.h5  one data set instead of a suite: a name in the data folder\n"
    "                          (splocs-cyl5k, ict-facehead, dembones-bone), a folder of frames or an\n"
    "                          HDF5 animation file\n"
    "  --synthetic T,F         a synthetic deforming grid of T triangles and F frames (smooth random\n"
    "                          local bumps) instead of a suite (default K 50, 50 iterations, dg)\n"
    "  --method dg|vertex, -K N, --dmin D, --dmax D, --iterations N, --compat\n"
    "                          the decomposition for --data / --synthetic (defaults: dg, K 50, 0.1,\n"
    "                          0.7, 10 iterations; tolerance 0, so every run does all iterations)\n"
    "  --component-solver admm|fast|both   solver(s) of the whole decomposition (default: both for\n"
    "                          --data; fast for --synthetic; compat runs use the reference ADMM)\n"
    "  --data-dir DIR          the data folder holding NAME/NAME.h5 (default: the source tree's data/,\n"
    "                          " SPARSEDG_DATA_DIR ")\n"
    "  --threads N             threads (default: all cores)\n"
    "  --repeats R             repeats of every stage row (default 3; the median is printed)\n"
    "  --decompose-repeats R   repeats of whole decompositions (default 1)\n"
    "  --no-stages             whole decompositions (and poses) only\n";

// ---------------------------------------------------------------------------------------------
// Measurement

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Peak resident memory since the last reset (VmHWM; reset by writing 5 to clear_refs, Linux >= 4.0).
bool resetPeak() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return static_cast<bool>(out);
}

double peakMegabytes() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

struct Timing {
    double median = 0, min = 0, max = 0, cpu = 0, peakMb = 0;
    int repeats = 0;
};

// Runs body(r) for r = 0..repeats-1; setup(r), if given, runs before each repeat, untimed.
Timing measure(int repeats, const std::function<void(int)>& body, const std::function<void(int)>& setup = {}) {
    std::vector<double> wall, cpu;
    double peak = 0;
    for (int r = 0; r < repeats; ++r) {
        if (setup) setup(r);
        resetPeak();
        const double c0 = cpuSeconds(), t0 = now();
        body(r);
        wall.push_back(now() - t0);
        cpu.push_back(cpuSeconds() - c0);
        peak = std::max(peak, peakMegabytes());
    }
    Timing t;
    t.repeats = repeats;
    std::vector<double> sorted = wall;
    std::sort(sorted.begin(), sorted.end());
    t.median = sorted[sorted.size() / 2];
    t.min = sorted.front();
    t.max = sorted.back();
    std::sort(cpu.begin(), cpu.end());
    t.cpu = cpu[cpu.size() / 2];
    t.peakMb = peak;
    return t;
}

std::string seconds(double s) {
    char buf[32];
    if (s < 1e-3)
        std::snprintf(buf, sizeof buf, "%.1f us", s * 1e6);
    else if (s < 1)
        std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.2f s", s);
    return buf;
}

struct RowInfo {
    std::string stage, data;
    long long n = 0;
    int frames = 0, k = 0, iterations = 0;
    std::string objective, notes;
};

void printHeader() {
    std::printf("%-26s %-22s %7s %4s %4s %4s %3s %11s %-23s %10s %8s %14s  %s\n", "stage", "data", "N", "F", "K", "it", "thr",
                "wall", "(min-max)", "cpu", "peak MB", "objective", "notes");
    std::fflush(stdout);
}

void printRow(const RowInfo& r, const Timing& t) {
    const std::string spread = "(" + seconds(t.min) + " - " + seconds(t.max) + ")";
    std::printf("%-26s %-22s %7lld %4d %4d %4s %3d %11s %-23s %10s %8.0f %14s  %s\n", r.stage.c_str(), r.data.c_str(), r.n,
                r.frames, r.k, r.iterations > 0 ? std::to_string(r.iterations).c_str() : "-", omp_get_max_threads(),
                seconds(t.median).c_str(), spread.c_str(), seconds(t.cpu).c_str(), t.peakMb,
                r.objective.empty() ? "-" : r.objective.c_str(), r.notes.c_str());
    std::fflush(stdout);
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e);
    return buf;
}

// ---------------------------------------------------------------------------------------------
// Data

// A folder of frames, an HDF5 animation file, or the name of a data set: DIR/NAME/NAME.h5 in
// the data folder (the repository's data/ unless --data-dir says otherwise).
std::string resolveData(const std::string& name, const std::string& dataDirGiven) {
    if (fs::is_directory(name) && !listFrameFiles(name).empty()) return name;
    if (fs::is_regular_file(name)) return name;
    const std::string dataDir = dataDirGiven.empty() ? std::string(SPARSEDG_DATA_DIR) : dataDirGiven;
    if (!fs::is_directory(dataDir))
        throw ParameterError("the data folder " + dataDir + " does not exist; give it with --data-dir DIR");
    const fs::path file = fs::path(dataDir) / name / (name + ".h5");
    if (fs::is_regular_file(file)) return file.string();
    throw ParameterError("no data set '" + name + "': not a folder of frames or a file, and no " + file.string());
}

// A grid of about T triangles (2 per cell, plus ears on the bottom edge to hit T exactly) in
// [0,1] x [0,h], F frames of smooth random local bumps (height and a little twist), frame 0 flat.
MeshSequence syntheticSequence(int triangles, int frames, unsigned seed = 1) {
    if (triangles < 8 || frames < 2) throw ParameterError("--synthetic needs at least 8 triangles and 2 frames");
    const double aspect = 0.75;
    int ny = std::max(1, static_cast<int>(std::sqrt(triangles * aspect / 2.0)));
    int nx = std::max(1, triangles / (2 * ny));
    const int ears = triangles - 2 * nx * ny;  // < 2 ny <= nx + 1 for this aspect; at most one per bottom edge
    if (ears > nx) nx = (triangles - nx) / (2 * ny);
    const int extra = triangles - 2 * nx * ny;
    const int V = (nx + 1) * (ny + 1) + extra;
    Positions ref(V, 3);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) ref.row(j * (nx + 1) + i) << static_cast<double>(i) / nx, aspect * j / ny, 0.0;
    Triangles faces(triangles, 3);
    int f = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
            faces.row(f++) << a, b, d;
            faces.row(f++) << a, d, c;
        }
    for (int e = 0; e < extra; ++e) {  // an ear below bottom edge e: (e+1, e, new vertex)
        const int v = (nx + 1) * (ny + 1) + e;
        ref.row(v) << (e + 0.5) / nx, -0.5 * aspect / ny, 0.0;
        faces.row(f++) << e + 1, e, v;
    }
    // Bumps: centre, radius, and per frame an amplitude from a few random sinusoids.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int bumps = 24;
    struct Bump {
        double x, y, r, freq[3], phase[3], amp, twist;
    };
    std::vector<Bump> bs;
    for (int k = 0; k < bumps; ++k) {
        Bump b{};
        b.x = u(rng), b.y = aspect * u(rng), b.r = 0.06 + 0.12 * u(rng);
        for (int t = 0; t < 3; ++t) b.freq[t] = 0.5 + 3.0 * u(rng), b.phase[t] = 6.283 * u(rng);
        b.amp = 0.02 + 0.06 * u(rng), b.twist = 0.5 * (u(rng) - 0.5);
        bs.push_back(b);
    }
    std::vector<Positions> out(frames);
    out[0] = ref;
#pragma omp parallel for schedule(static)
    for (int fr = 1; fr < frames; ++fr) {
        const double time = static_cast<double>(fr) / frames;
        Positions x = ref;
        for (const Bump& b : bs) {
            double a = 0;
            for (int t = 0; t < 3; ++t) a += std::sin(6.283 * b.freq[t] * time + b.phase[t]);
            a = std::max(0.0, a / 3.0);  // active part of the time only: local in space and time
            if (a == 0) continue;
            for (int v = 0; v < V; ++v) {
                const double dx = ref(v, 0) - b.x, dy = ref(v, 1) - b.y;
                const double r2 = (dx * dx + dy * dy) / (b.r * b.r);
                if (r2 >= 1) continue;
                const double fall = (1 - r2) * (1 - r2);
                const double angle = b.twist * a * fall;
                x(v, 0) += std::cos(angle) * dx - std::sin(angle) * dy - dx;
                x(v, 1) += std::sin(angle) * dx + std::cos(angle) * dy - dy;
                x(v, 2) += b.amp * a * fall;
            }
        }
        out[fr] = x;
    }
    std::vector<std::string> names;
    for (int fr = 0; fr < frames; ++fr) names.push_back("synthetic frame " + std::to_string(fr));
    return makeSequence(std::move(faces), std::move(out), std::move(names));
}

// ---------------------------------------------------------------------------------------------
// Cases

struct Case {
    std::string label;
    std::string folder;       // empty: synthetic
    int synthTriangles = 0, synthFrames = 0;
    DecompositionSettings settings;
    std::vector<ComponentSolver> solvers;  // of the whole decompositions
    bool stages = true;
};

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

// Direct manipulation and frame fitting (WeightFit), on the caller's thread count. A drag with
// 1, 3 and 10 handles: the grab sets the handles (one adjoint solve each); every update moves the
// first handle (the vertex the middle frame's pose moves most) a tenth of the way to its place in
// that pose (the others, random vertices, stay), fits
// from the previous weights with
// one Levenberg-Marquardt iteration (the exact Jacobian at the grab, rank-one updates after, the
// exact one again after a failed step) and computes the pose. A whole frame: every vertex a target, from its feature-space fit, as evaluate fits.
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
        WeightFitOptions options;
        options.mu = 1e-6;
        options.maxIterations = 1;
        options.rankOneUpdates = true;
        WeightFitResult result;
        result.weights = w0;
        int jacobians = 0, rejected = 0;
        // The dragged handle goes towards where it is in the middle frame's pose (a place the
        // components can reach), in 10 steps; the other handles stay.
        const Eigen::RowVector3d stepTo = (goal.row(targets.vertices[0]) - start.row(targets.vertices[0])) / 10.0;
        r.stage = "drag update, " + label;
        const Timing t = measure(
            updates,
            [&](int) {
                fit.setTargets(targets);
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
        r.notes = format("%.0f updates: setTargets + 1 iteration (Broyden) + pose; per update %.2f exact Jacobians, %.2f rejected "
                         "steps; after the last, worst handle %.2f%% of the diagonal off (first handle dragged %.1f%%)",
                         updates, double(jacobians) / updates, double(rejected) / updates, 100 * worst / diagonal,
                         100 * stepTo.norm() * updates / diagonal);
        printRow(r, t);
        r.stage = "  pose of the result, " + label;
        r.notes = "WeightFit::previewPose: the last solve's gradients, one Laplacian solve";
        printRow(r, measure(repeats, [&](int) { fit.previewPose(result.weights); }));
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
        omp_set_num_threads(threads);
    }
}

}  // namespace

int runBench(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help", "--compat", "--no-stages"},
                         {"--suite", "--data", "--synthetic", "--method", "--components", "--dmin", "--dmax", "--iterations",
                          "--component-solver", "--data-dir", "--threads", "--repeats", "--decompose-repeats"},
                         {{"-K", "--components"}, {"-h", "--help"}});
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (!args.positional().empty()) throw ParameterError("bench takes no positional arguments (see --help)");
    const int threads = args.integer("--threads", 0);
    if (threads < 0) throw ParameterError("--threads must be 0 (all cores) or more");
    if (threads > 0) omp_set_num_threads(threads);
    const int repeats = args.integer("--repeats", 3);
    const int decomposeRepeats = args.integer("--decompose-repeats", 1);
    if (repeats < 1 || decomposeRepeats < 1) throw ParameterError("--repeats and --decompose-repeats must be at least 1");
    const std::string suite = args.text("--suite", "quick");
    if (suite != "quick" && suite != "full") throw ParameterError("--suite expects quick or full, got '" + suite + "'");
    const std::string dataDirGiven = args.text("--data-dir");

    std::vector<ComponentSolver> chosen;
    if (args.has("--component-solver")) {
        const std::string v = args.text("--component-solver");
        if (v == "admm") chosen = {ComponentSolver::Admm};
        else if (v == "fast") chosen = {ComponentSolver::Fast};
        else if (v == "both") chosen = {ComponentSolver::Admm, ComponentSolver::Fast};
        else throw ParameterError("--component-solver expects admm, fast or both, got '" + v + "'");
    }

    std::vector<Case> cases;
    if (args.has("--data") || args.has("--synthetic")) {
        Case c;
        const Method method = args.has("--method") ? parseEnum<Method>(args.text("--method"), "--method") : Method::DeformationGradient;
        const bool synthetic = args.has("--synthetic");
        c.settings = makeSettings(method, args.integer("--components", 50), args.number("--dmin", 0.1), args.number("--dmax", 0.7),
                                  args.integer("--iterations", synthetic ? 50 : 10), args.has("--compat"));
        if (synthetic) {
            const std::vector<int> tf = args.integers("--synthetic", {});
            if (tf.size() != 2) throw ParameterError("--synthetic expects TRIANGLES,FRAMES, e.g. 46853,384");
            c.synthTriangles = tf[0], c.synthFrames = tf[1];
            c.label = "synthetic " + std::to_string(tf[0]) + "x" + std::to_string(tf[1]);
            c.solvers = chosen.empty() ? std::vector<ComponentSolver>{ComponentSolver::Fast} : chosen;
        } else {
            c.folder = resolveData(args.text("--data"), dataDirGiven);
            c.label = fs::path(args.text("--data")).filename().string();
            if (c.label == "frames") c.label = fs::path(args.text("--data")).parent_path().filename().string();
            if (fs::path(c.label).extension() == ".h5") c.label = fs::path(c.label).stem().string();
            c.solvers = chosen.empty() ? std::vector<ComponentSolver>{ComponentSolver::Admm, ComponentSolver::Fast} : chosen;
        }
        c.label += std::string(" ") + methodName(method) + (c.settings.solver.compat ? " compat" : "");
        if (c.settings.solver.compat) c.solvers = {ComponentSolver::Admm};
        c.stages = !args.has("--no-stages");
        cases.push_back(c);
    } else {
        const bool full = suite == "full";
        Case cyl;
        cyl.folder = resolveData("splocs-cyl5k", dataDirGiven);
        cyl.label = "splocs-cyl5k vertex cmp";
        cyl.settings = makeSettings(Method::Vertex, 50, 0.1, 0.7, 10, true);
        cyl.solvers = {ComponentSolver::Admm};
        cases.push_back(cyl);
        Case ict;
        ict.folder = resolveData("ict-facehead", dataDirGiven);
        ict.label = "ict-facehead dg";
        ict.settings = makeSettings(Method::DeformationGradient, 100, 0.1, 0.5, full ? 100 : 10, false);
        ict.solvers = full ? std::vector<ComponentSolver>{ComponentSolver::Admm, ComponentSolver::Fast}
                           : std::vector<ComponentSolver>{ComponentSolver::Fast};
        if (!chosen.empty()) ict.solvers = chosen;
        cases.push_back(ict);
        if (full) {
            Case syn;
            syn.synthTriangles = 46853, syn.synthFrames = 384;
            syn.label = "synthetic 46853x384 dg";
            syn.settings = makeSettings(Method::DeformationGradient, 50, 0.1, 0.7, 50, false);
            syn.solvers = {ComponentSolver::Fast};
            syn.stages = false;
            cases.push_back(syn);
        }
    }
    for (Case& c : cases) c.settings.threads = threads;

    std::ifstream loadavg("/proc/loadavg");
    std::string load;
    std::getline(loadavg, load);
    std::printf("sparsedg bench: %d threads, kernels %s, %d repeat(s) per stage (median), load average %s\n",
                omp_get_max_threads(), kernels::instructionSet(), repeats, load.c_str());
    std::printf("peak MB: the row's peak resident memory (VmHWM reset before the row)%s\n\n",
                resetPeak() ? "" : " -- reset unavailable here, process peak instead");
    printHeader();
    for (const Case& c : cases) runCase(c, repeats, decomposeRepeats);
    return 0;
}

}  // namespace sdg::cli
