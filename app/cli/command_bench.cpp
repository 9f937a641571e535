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
#include "sparsedg/decompose/decomposition.h"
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
#include "bench/bench_cases.h"
#include "bench/bench_measurement.h"
#include "bench/drag_rows.h"
#include "sparsedg/io/result_file.h"

namespace sdg::cli {

namespace {

namespace fs = std::filesystem;
using namespace bench;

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
    "  --result FILE.h5        a stored decomposition instead: only the drag tool's rows (drag press,\n"
    "                          drag update: one handle at the default falloff) and the edited poses'\n"
    "                          (1 and 5 local edits), on one thread\n"
    "  --no-stages             whole decompositions (and poses) only\n";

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

}  // namespace

int runBench(int argc, char** argv) {
    const Arguments args(argc, argv, 2, {"--help", "--compat", "--no-stages"},
                         {"--suite", "--data", "--synthetic", "--method", "--components", "--dmin", "--dmax", "--iterations",
                          "--component-solver", "--data-dir", "--threads", "--repeats", "--decompose-repeats", "--result"},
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

    if (args.has("--result")) {
        // A stored decomposition: only the drag tool's rows and the edited poses', on one thread
        // (the studio's solver thread).
        omp_set_num_threads(1);
        const std::string path = args.text("--result");
        const Decomposition d = loadDecomposition(path);
        const PoseModel model(d);
        RowInfo info;
        info.data = fs::path(path).stem().string();
        info.n = d.faces.rows();
        info.frames = d.frameCount();
        info.k = d.componentCount();
        std::printf("sparsedg bench --result %s: 1 thread, %d repeat(s) per row (median)\n\n", path.c_str(), repeats);
        printHeader();
        benchDragRows(info, d, model, d.solution.weights.row(d.frameCount() - 1).transpose(), repeats);
        return 0;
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
