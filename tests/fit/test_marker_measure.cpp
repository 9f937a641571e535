// A measurement, not a test (hidden: run `test_marker_measure "[.markers]"`): unseen frames posed
// from N markers, the protocol of issue 30 until evaluation/ has its marker measure. Every 10th
// frame trains (DG, K from SPARSEDG_MARKER_K, default 10, --align); each unseen frame is laid
// rigidly onto frame 0 (Kabsch over all vertices); N farthest-point markers from vertex 0 take
// its positions; the pose from them is compared with the frame after the best rigid fit: rms as
// a share of the rest diagonal (percent). Methods: mesh IK (the new default of fit --handles),
// the old default (local edit, falloff 0.2), the weights alone (--falloff 0), the rest pose and
// the floor (fit --target: every vertex given) and ARAP from the rest (geometry/arap.h). Data sets: SPARSEDG_MARKER_SETS (comma list,
// default dembones-bone); decompositions cached in /tmp/meshik-cache-<set>-K<K>.h5.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/geometry/arap.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/evaluation/marker_fit.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

std::string env(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : fallback;
}

// rms of `pose` after its best rigid fit onto `frame`.
double rigidRms(const Positions& pose, const Positions& frame) {
    const Positions moved = kabsch(pose, frame).apply(pose);
    return std::sqrt((moved - frame).squaredNorm() / static_cast<double>(frame.rows()));
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? NAN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TEST_CASE("marker measure: unseen frames from N markers", "[.markers]") {
    const int K = std::stoi(env("SPARSEDG_MARKER_K", "10"));
    const double prior = std::stod(env("SPARSEDG_MARKER_PRIOR", std::to_string(MeshIkOptions{}.prior)));
    const int starts = std::stoi(env("SPARSEDG_MARKER_STARTS", "3"));
    const double carryWeight = std::stod(env("SPARSEDG_MARKER_CARRY_WEIGHT", std::to_string(MeshIkOptions{}.carryWeight)));
    const std::string carry = env("SPARSEDG_MARKER_CARRY", MeshIkOptions{}.carry == MeshIkCarry::Harmonic ? "harmonic" : "biharmonic");
    const int unseenCount = std::stoi(env("SPARSEDG_MARKER_FRAMES", "4"));
    const bool others = env("SPARSEDG_MARKER_OTHERS", "1") == "1";
    std::stringstream sets(env("SPARSEDG_MARKER_SETS", "dembones-bone"));
    std::string name;
    std::printf("set,markers,method,median_rms_pct,worst_rms_pct,median_seconds,median_cpu_seconds\n");
    while (std::getline(sets, name, ',')) {
        const MeshSequence& all = test::dataSequence(name);
        const std::string cache = "/tmp/meshik-cache-" + name + "-K" + std::to_string(K) + ".h5";
        Decomposition d;
        if (std::filesystem::exists(cache)) {
            d = loadDecomposition(cache);
        } else {
            MeshSequence train;
            train.faces = all.faces;
            for (int f = 0; f < all.frameCount(); f += 10) {
                train.frames.push_back(all.frames[f]);
                train.frameNames.push_back(all.frameNames.empty() ? std::to_string(f) : all.frameNames[f]);
            }
            DecompositionSettings s;
            s.solver.components = K;
            s.align = true;
            s.threads = 1;
            d = decompose(train, s);
            saveDecomposition(cache, d);
        }
        const PoseModel model(d);
        const Positions& rest = all.frames[0];
        const double diag = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
        // Unseen frames spread over the sequence, each between two training frames.
        std::vector<int> unseen;
        const int tens = (all.frameCount() - 1) / 10;
        for (int i = 0; i < unseenCount; ++i) unseen.push_back(std::min(all.frameCount() - 1, 10 * ((2 * i + 1) * tens / (2 * unseenCount)) + 5));
        for (int markers : {4, 12}) {
            const std::vector<int> vertices = farthestPointMarkers(rest, markers);
            struct Method {
                std::string name;
                std::vector<double> rms, seconds, cpu;
            };
            std::vector<Method> methods = {{"meshik", {}, {}, {}}, {"local-0.2", {}, {}, {}}, {"weights-alone", {}, {}, {}}, {"rest", {}, {}, {}}, {"floor", {}, {}, {}}, {"arap", {}, {}, {}}};
            const ArapDeformer arap(rest, all.faces, vertices);
            for (int f : unseen) {
                const Positions frame = kabsch(all.frames[f], rest).apply(all.frames[f]);
                VertexTargets targets;
                targets.vertices = vertices;
                targets.positions.resize(markers, 3);
                for (int t = 0; t < markers; ++t) targets.positions.row(t) = frame.row(vertices[t]);
                const Eigen::VectorXd zero = Eigen::VectorXd::Zero(d.componentCount());
                for (Method& m : methods) {
                    if (!others && m.name != "meshik") continue;
                    const auto t0 = std::chrono::steady_clock::now();
                    const std::clock_t c0 = std::clock();
                    Positions pose;
                    if (m.name == "meshik") {
                        MeshIkOptions o;
                        o.prior = prior;
                        o.starts = starts;
                        o.carryWeight = carryWeight;
                        o.priorAtRest = env("SPARSEDG_MARKER_AT_REST", "0") == "1";
                        o.freeRotation = env("SPARSEDG_MARKER_ROTATION", "0") != "0";
                        o.refineRotation = env("SPARSEDG_MARKER_ROTATION", "0") == "1";
                        o.reachWeight = std::stod(env("SPARSEDG_MARKER_REACH", std::to_string(MeshIkOptions{}.reachWeight)));
                        o.carry = carry == "harmonic" ? MeshIkCarry::Harmonic : MeshIkCarry::Biharmonic;
                        const HandleFit h = fitHandlesMeshIk(model, targets, o);
                        pose = h.pose;
                        if (env("SPARSEDG_MARKER_VERBOSE", "0") == "1")
                            std::fprintf(stderr, "%s frame %d, %d markers: %d linearisations, objective %.6g\n", name.c_str(), f, markers,
                                         h.fit.iterations, h.fit.objective);
                    } else if (m.name == "local-0.2") {
                        pose = fitHandlesLocally(model, targets, 0.2, MeshIkOptions{}).pose;
                    } else if (m.name == "weights-alone") {
                        WeightFit fit(model);
                        pose = fitHandles(model, fit, targets, zero, handleFitOptions()).pose;
                    } else if (m.name == "arap") {
                        pose = arap.deform(targets.positions);
                    } else if (m.name == "rest") {
                        pose = model.pose(zero);
                    } else {
                        pose = fitFrame(model, frame, nullptr, wholeFrameFitOptions()).pose;
                    }
                    m.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                    m.cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
                    m.rms.push_back(100 * rigidRms(pose, frame) / diag);
                }
            }
            for (const Method& m : methods) {
                if (m.rms.empty()) continue;
                std::printf("%s,%d,%s,%.3f,%.3f,%.3f,%.3f\n", name.c_str(), markers, m.name.c_str(), median(m.rms),
                            *std::max_element(m.rms.begin(), m.rms.end()), median(m.seconds), median(m.cpu));
                std::fflush(stdout);
            }
        }
    }
}
