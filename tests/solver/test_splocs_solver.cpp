// SPLOCS solver: the reference trace in compat mode, planted components, defect fixes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/pose/frame_reproduction.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/io/make_sequence.h"
#include "../support.h"

using namespace sdg;

namespace {

// The objective trace for K10 or K50 from the reference's expected.json.
std::vector<double> referenceTrace(const std::string& key) {
    const std::string json = test::readText(test::dataPath("splocs-cyl5k/expected.json"));
    const auto start = json.find("\"" + key + "\"");
    REQUIRE(start != std::string::npos);
    const auto open = json.find('[', start), close = json.find(']', start);
    std::stringstream ss(json.substr(open + 1, close - open - 1));
    std::vector<double> values;
    std::string item;
    while (std::getline(ss, item, ',')) values.push_back(std::stod(item));
    return values;
}

const MeshSequence& cylinder() {
    static const MeshSequence sequence = test::dataSequence("splocs-cyl5k");
    return sequence;
}

}  // namespace

TEST_CASE("compat vertex mode reproduces the reference objective trace on splocs-cyl5k", "[splocs][reference][slow]") {
    const MeshSequence& seq = cylinder();
    REQUIRE(seq.frameCount() == 40);
    REQUIRE(seq.vertexCount() == 5120);
    for (int K : {10, 50}) {
        DYNAMIC_SECTION("K = " << K) {
            DecompositionSettings s;
            s.setPaperMode();  // the reference's schedule: 10 iterations, no tolerance
            s.method = Method::Vertex;
            s.solver.compat = true;
            s.solver.components = K;
            const Decomposition d = decompose(seq, s);
            const std::vector<double> expected = referenceTrace("K" + std::to_string(K));
            REQUIRE(d.solution.objective.size() == expected.size());
            for (size_t i = 0; i < expected.size(); ++i) {
                INFO("iteration " << i << ": " << d.solution.objective[i] << " vs reference " << expected[i]);
                CHECK(std::abs(d.solution.objective[i] - expected[i]) <= 1e-5 * expected[i]);
            }
            CHECK(d.solution.dataScale == Approx(25.21940985892787).epsilon(1e-9));
        }
    }
}

TEST_CASE("the zero rest row stays in X: it sets the 1/std scale", "[splocs]") {
    // docs/method.md: 25.2194 with frame 0's zero row, 24.9022 without.
    const MeshSequence& seq = cylinder();
    Eigen::MatrixXd X(seq.frameCount(), 3 * seq.vertexCount());
    for (int f = 0; f < seq.frameCount(); ++f) {
        const Positions disp = seq.frames[f] - seq.frames[0];
        X.row(f) = Eigen::Map<const Eigen::RowVectorXd>(disp.data(), disp.size());
    }
    auto inverseStd = [](const Eigen::MatrixXd& M) {
        return 1.0 / std::sqrt((M.array() - M.mean()).square().mean());
    };
    CHECK(inverseStd(X) == Approx(25.2194).epsilon(1e-5));
    CHECK(inverseStd(X.bottomRows(X.rows() - 1)) == Approx(24.9022).epsilon(1e-5));
}

namespace {

// A 1 x 1 grid (unit box) whose frames are random combinations of 3 local deformations of
// disjoint discs: vertical bumps (vertex mode) or local rotations (deformation gradients).
struct Planted {
    MeshSequence sequence;
    std::vector<std::vector<char>> vertexRegions;    // per planted component, per vertex
    std::vector<std::vector<char>> triangleRegions;  // per planted component, per triangle
};

Planted plantedSequence(bool rotations) {
    const TriangleMesh mesh = test::grid(1.0, 1.0, 40, 40);
    const double radius = 0.14;
    const Eigen::RowVector3d centres[3] = {{0.22, 0.22, 0}, {0.78, 0.3, 0}, {0.45, 0.78, 0}};
    Planted p;
    const int V = static_cast<int>(mesh.vertices.rows());
    std::vector<Positions> deformations(3, Positions::Zero(V, 3));
    for (int k = 0; k < 3; ++k) {
        p.vertexRegions.emplace_back(V, 0);
        for (int v = 0; v < V; ++v) {
            const Eigen::RowVector3d x = mesh.vertices.row(v);
            const double r = (x - centres[k]).norm() / radius;
            if (r >= 1) continue;
            const double falloff = (1 - r * r) * (1 - r * r);
            if (rotations) {
                // Twist about the disc's vertical axis through its centre, angle growing to 1 rad.
                const double angle = 1.0 * falloff;
                const Eigen::RowVector3d rel = x - centres[k];
                const Eigen::RowVector3d rotated(std::cos(angle) * rel.x() - std::sin(angle) * rel.y(),
                                                 std::sin(angle) * rel.x() + std::cos(angle) * rel.y(), 0.0);
                deformations[k].row(v) = rotated - rel + Eigen::RowVector3d(0, 0, 0.05 * falloff);
            } else {
                deformations[k].row(v) = Eigen::RowVector3d(0, 0, 0.1 * falloff);
            }
            p.vertexRegions[k][v] = deformations[k].row(v).norm() > 1e-9;
        }
        p.triangleRegions.emplace_back(mesh.faces.rows(), 0);
        for (int t = 0; t < mesh.faces.rows(); ++t)
            for (int c = 0; c < 3; ++c)
                if (p.vertexRegions[k][mesh.faces(t, c)]) p.triangleRegions[k][t] = 1;
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Positions> frames{mesh.vertices};
    for (int f = 1; f < 24; ++f) {
        Positions x = mesh.vertices;
        for (int k = 0; k < 3; ++k) x += uniform(rng) * deformations[k];
        frames.push_back(x);
    }
    std::vector<std::string> names;
    for (size_t f = 0; f < frames.size(); ++f) names.push_back("planted frame " + std::to_string(f));
    p.sequence = makeSequence(mesh.faces, frames, names);
    return p;
}

// Best one-to-one matching IoU (3 planted x 3 found: try all 6 permutations).
double worstMatchedIou(const Decomposition& d, const std::vector<std::vector<char>>& regions) {
    std::vector<std::vector<char>> found;
    for (int k = 0; k < d.componentCount(); ++k) {
        const Eigen::VectorXd m = d.componentMagnitude(k);
        std::vector<char> s(m.size());
        for (int i = 0; i < m.size(); ++i) s[i] = m(i) > 1e-12 * m.maxCoeff();
        found.push_back(s);
    }
    auto iou = [](const std::vector<char>& a, const std::vector<char>& b) {
        int inter = 0, uni = 0;
        for (size_t i = 0; i < a.size(); ++i) inter += a[i] && b[i], uni += a[i] || b[i];
        return uni ? double(inter) / uni : 0.0;
    };
    int perm[3] = {0, 1, 2};
    double best = 0;
    do {
        double worst = 1;
        for (int k = 0; k < 3; ++k) worst = std::min(worst, iou(regions[k], found[perm[k]]));
        best = std::max(best, worst);
    } while (std::next_permutation(perm, perm + 3));
    return best;
}

}  // namespace

TEST_CASE("vertex SPLOCS recovers planted local components one to one", "[splocs][planted]") {
    const Planted p = plantedSequence(false);
    DecompositionSettings s;
    s.method = Method::Vertex;
    s.solver.components = 3;
    s.solver.dMin = 0.1;
    s.solver.dMax = 0.7;
    s.solver.iterations = 30;
    const Decomposition d = decompose(p.sequence, s);
    const double iou = worstMatchedIou(d, p.vertexRegions);
    std::printf("planted components, vertex mode: worst matched IoU %.3f\n", iou);
    CHECK(iou > 0.8);
    // The decomposition explains the data: every frame is reproduced closely.
    const PoseModel model(d);
    for (int f = 0; f < d.frameCount(); ++f)
        CHECK((reproduceFrame(model, f) - p.sequence.frames[f]).rowwise().norm().maxCoeff() < 1e-2);
}

TEST_CASE("deformation-gradient SPLOCS on planted local rotations (IoU printed)", "[splocs][planted]") {
    const Planted p = plantedSequence(true);
    DecompositionSettings s;
    s.method = Method::DeformationGradient;
    s.solver.components = 3;
    s.solver.iterations = 30;
    const Decomposition d = decompose(p.sequence, s);
    const double iou = worstMatchedIou(d, p.triangleRegions);
    // For the record (README, global motion): the same with global motion forced on.
    s.globalMotion = Toggle::On;
    const double iouMotion = worstMatchedIou(decompose(p.sequence, s), p.triangleRegions);
    std::printf("planted components, deformation-gradient mode: worst matched IoU %.3f (global motion on: %.3f)\n", iou,
                iouMotion);
    CHECK(iou > 0.6);
    CHECK(iouMotion > 0.3);
}

TEST_CASE("default mode survives vertices that never move (reference: NaN)", "[splocs]") {
    // A grid where only a disc moves: blocks with Lambda = 0 and zero data give 0/0 in compat.
    const Planted p = plantedSequence(false);
    DecompositionSettings s;
    s.method = Method::Vertex;
    s.solver.components = 5;
    const Decomposition d = decompose(p.sequence, s);
    CHECK(d.solution.components.allFinite());
    CHECK(d.solution.weights.allFinite());
    CHECK(std::isfinite(d.solution.objective.back()));
}

TEST_CASE("default initialisation does not waste components on copies", "[splocs]") {
    // The reference re-picks a centre whose residual it cannot reduce and adds near-copies of
    // the same component; in default mode no two components may point the same way.
    const Planted p = plantedSequence(false);
    DecompositionSettings s;
    s.method = Method::Vertex;
    s.solver.components = 6;
    s.solver.iterations = 1;
    const Decomposition d = decompose(p.sequence, s);
    const Eigen::MatrixXd& C = d.solution.components;
    for (int a = 0; a < C.rows(); ++a)
        for (int b = a + 1; b < C.rows(); ++b) {
            const double na = C.row(a).norm(), nb = C.row(b).norm();
            if (na == 0 || nb == 0) continue;
            INFO("components " << a << " and " << b);
            CHECK(std::abs(C.row(a).dot(C.row(b))) / (na * nb) < 0.99);
        }
    std::vector<int> centres = d.solution.centres;
    std::sort(centres.begin(), centres.end());
    CHECK(std::adjacent_find(centres.begin(), centres.end()) == centres.end());
}

TEST_CASE("a tolerance stops the iterations once the objective stalls", "[splocs]") {
    const Planted p = plantedSequence(false);
    DecompositionSettings s;
    s.method = Method::Vertex;
    s.solver.components = 3;
    s.solver.iterations = 200;
    s.solver.tolerance = 1e-4;
    const Decomposition d = decompose(p.sequence, s);
    CHECK(d.solution.iterationsRun < 200);
    const auto& e = d.solution.objective;
    REQUIRE(e.size() >= 2);
    CHECK(e[e.size() - 2] - e.back() <= 1e-4 * e[e.size() - 2]);
}

TEST_CASE("progress reports every iteration and cancellation stops the run", "[splocs][progress]") {
    const Planted p = plantedSequence(false);
    DecompositionSettings s;
    s.method = Method::Vertex;
    s.solver.components = 3;
    s.solver.iterations = 5;
    s.solver.tolerance = 0;  // all 5 iterations
    int iterations = 0;
    decompose(p.sequence, s, [&](const ProgressInfo& info) {
        iterations += info.stage == "iteration";
        return true;
    });
    CHECK(iterations == 5);
    int calls = 0;
    CHECK_THROWS_AS(decompose(p.sequence, s,
                              [&](const ProgressInfo& info) { return !(info.stage == "iteration" && ++calls == 2); }),
                    Cancelled);
    CHECK(calls == 2);
    // Inside an iteration the component step polls: cancelling there stops the run before the
    // iteration's report.
    int iterationReports = 0, pollsBeforeFirst = 0;
    CHECK_THROWS_AS(decompose(p.sequence, s,
                              [&](const ProgressInfo& info) {
                                  iterationReports += info.stage == "iteration";
                                  if (info.pollOnly && iterationReports == 0) ++pollsBeforeFirst;
                                  return !(info.pollOnly && iterationReports == 1);  // cancel in iteration 2
                              }),
                    Cancelled);
    CHECK(pollsBeforeFirst >= 1);
    CHECK(iterationReports == 1);
}
