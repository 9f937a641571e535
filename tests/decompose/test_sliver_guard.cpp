// The sliver guard (DecompositionSettings::sliverGuard, issue 22): noisy slivers must not take
// components. Planted: a grid with two local bumps, capture-like noise on
// every vertex, and six edges far from the bumps split next to one end, so that six slivers carry
// the noise of a vertex a few noise amplitudes from its neighbour.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "sparsedg/geometry/triangle_quality.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

struct SliverSet {
    MeshSequence sequence;
    std::set<int> slivers;  // triangle indices
    Eigen::RowVector3d centres[2] = {{0.25, 0.25, 0}, {0.75, 0.7, 0}};
};

SliverSet sliverSet() {
    SliverSet s;
    const TriangleMesh grid = test::grid(1.0, 1.0, 20, 20);
    const int V = static_cast<int>(grid.vertices.rows());
    // Interior edges far from both bumps, no two sharing a triangle.
    std::map<std::pair<int, int>, int> directed;
    for (int t = 0; t < grid.faces.rows(); ++t)
        for (int c = 0; c < 3; ++c) directed[{grid.faces(t, c), grid.faces(t, (c + 1) % 3)}] = t;
    std::vector<std::array<int, 4>> splits;  // a, b, triangle with (a, b), triangle with (b, a)
    std::set<int> used;
    for (const auto& [edge, t1] : directed) {
        const auto [a, b] = edge;
        const auto back = directed.find({b, a});
        if (a > b || back == directed.end()) continue;
        const int t2 = back->second;
        const Eigen::RowVector3d mid = 0.5 * (grid.vertices.row(a) + grid.vertices.row(b));
        if ((mid - s.centres[0]).norm() < 0.4 || (mid - s.centres[1]).norm() < 0.4) continue;
        if (used.count(t1) || used.count(t2)) continue;
        used.insert(t1);
        used.insert(t2);
        splits.push_back({a, b, t1, t2});
        if (splits.size() == 6) break;
    }
    REQUIRE(splits.size() == 6);
    Triangles faces(grid.faces.rows() + 2 * 6, 3);
    faces.topRows(grid.faces.rows()) = grid.faces;
    const double t = 0.002;
    for (int j = 0; j < 6; ++j) {
        const auto [a, b, t1, t2] = splits[static_cast<size_t>(j)];
        const int p = V + j;
        auto other = [&](int tri) {
            for (int c = 0; c < 3; ++c)
                if (grid.faces(tri, c) != a && grid.faces(tri, c) != b) return grid.faces(tri, c);
            return -1;
        };
        const int c = other(t1), d = other(t2);
        const Eigen::Index n = grid.faces.rows() + 2 * j;
        faces.row(t1) << a, p, c;  // the slivers: (a, p, c) and (p, a, d)
        faces.row(n) << p, b, c;
        faces.row(t2) << b, p, d;
        faces.row(n + 1) << p, a, d;
        s.slivers.insert(t1);
        s.slivers.insert(static_cast<int>(n) + 1);
    }
    s.sequence.faces = faces;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> amplitude(-1.0, 1.0);
    std::normal_distribution<double> noise(0.0, 2e-4);  // 0.014% of the diagonal
    for (int f = 0; f < 30; ++f) {
        Positions x(V + 6, 3);
        x.topRows(V) = grid.vertices;
        const double h[2] = {f == 0 ? 0.0 : 0.1 * amplitude(rng), f == 0 ? 0.0 : 0.1 * amplitude(rng)};
        for (int v = 0; v < V; ++v)
            for (int k = 0; k < 2; ++k) {
                const double r = (grid.vertices.row(v) - s.centres[k]).norm() / 0.2;
                if (r < 1) x(v, 2) += h[k] * (1 - r * r) * (1 - r * r);
            }
        for (int j = 0; j < 6; ++j) {
            const auto [a, b, t1, t2] = splits[static_cast<size_t>(j)];
            x.row(V + j) = (1 - t) * x.row(a) + t * x.row(b);
        }
        for (Eigen::Index v = 0; v < x.rows(); ++v)
            for (int c = 0; c < 3; ++c) x(v, c) += noise(rng);
        s.sequence.frames.push_back(x);
        s.sequence.frameNames.push_back("frame" + std::to_string(f));
    }
    return s;
}

// The `count` largest triangles of component k.
std::vector<int> largest(const Decomposition& d, int k, int count) {
    const Eigen::VectorXd m = d.componentMagnitude(k);
    std::vector<int> order(static_cast<size_t>(m.size()));
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::partial_sort(order.begin(), order.begin() + count, order.end(), [&](int a, int b) { return m(a) > m(b); });
    order.resize(static_cast<size_t>(count));
    return order;
}

}  // namespace

TEST_CASE("sliver guard: noisy slivers are not among a component's largest triangles", "[weighting]") {
    const SliverSet s = sliverSet();
    const Eigen::VectorXd quality = triangleQualities(s.sequence.frames[0], s.sequence.faces);
    for (int t : s.slivers) REQUIRE(quality(t) < 0.1);
    DecompositionSettings settings;
    settings.solver.components = 4;  // two more than the bumps: spare components, as in practice
    settings.threads = 1;
    auto sliversAmongLargest = [&](const Decomposition& d) {
        int count = 0;
        for (int k = 0; k < d.componentCount(); ++k)
            for (int t : largest(d, k, 5)) count += static_cast<int>(s.slivers.count(t));
        return count;
    };

    SECTION("unguarded (the paper's): the slivers rule the components") {
        settings.sliverGuard = 0.0;
        const Decomposition d = decompose(s.sequence, settings);
        // Measured: one component peaks on a sliver at |q| = 13.2, 17 times the bumps' 0.79, and
        // a second sliver is its second largest triangle.
        int sliverPeaks = 0;
        for (int k = 0; k < d.componentCount(); ++k) sliverPeaks += static_cast<int>(s.slivers.count(largest(d, k, 1)[0]));
        CHECK(sliverPeaks >= 1);
        CHECK(sliversAmongLargest(d) >= 2);
    }
    SECTION("guarded: none of them is among the 5 largest; each component peaks on a bump") {
        settings.sliverGuard = 0.1;
        const Decomposition d = decompose(s.sequence, settings);
        CHECK(sliversAmongLargest(d) == 0);
        std::set<int> bumps;
        for (int k = 0; k < d.componentCount(); ++k) {
            const int peak = largest(d, k, 1)[0];
            Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
            for (int c = 0; c < 3; ++c) centroid += s.sequence.frames[0].row(s.sequence.faces(peak, c)) / 3.0;
            for (int b = 0; b < 2; ++b)
                if ((centroid - s.centres[b]).norm() < 0.2) bumps.insert(b);
        }
        CHECK(bumps.size() == 2);
        // The feature-space fit of a frame works in the same weighted space: it gives back a
        // training frame's weights.
        const PoseModel model(d);
        const Eigen::VectorXd w = model.fitWeights(d.normalization.toNormalised(s.sequence.frames[7]));
        CHECK((w.transpose() - d.solution.weights.row(7)).norm() < 0.05 * d.solution.weights.row(7).norm() + 1e-3);
    }
}
