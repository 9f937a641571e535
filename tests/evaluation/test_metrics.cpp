// E_rms, KG and STED (docs/method.md section 8): reference values of the authors' STED tool and
// hand-computable cases.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/evaluation/metrics.h"
#include "../support.h"

using namespace sdg;
using Catch::Matchers::WithinRel;

namespace {

struct FrameSet {
    Triangles faces;
    std::vector<Positions> frames;
};

FrameSet readFolder(const std::string& folder) {
    FrameSet s;
    for (const std::string& file : listFrameFiles(folder)) {
        const PolygonMesh m = readMeshFile(file);
        s.faces = triangulate(m.polygons);
        s.frames.push_back(m.vertices);
    }
    return s;
}

struct Expected {
    const char* name;
    int frames, vertices;
    double sted, stedC1, spatial, temporal;
};

// data/sted/expected.json
const Expected kReference[] = {
    {"sted_test1", 12, 162, 0.0278626044426926, 0.0634680952263829, 0.02786260395, 0.05702520857},
    {"sted_test2", 30, 63, 0.0646704607467332, 0.150107565791128, 0.06467045956, 0.1354622197},
};

std::vector<Positions> translated(const std::vector<Positions>& frames, const Eigen::RowVector3d& t) {
    std::vector<Positions> out = frames;
    for (auto& f : out) f.rowwise() += t;
    return out;
}

// Equilateral triangle with unit sides in z = 0 (diameter 1).
TriangleMesh equilateral() {
    TriangleMesh m;
    m.vertices.resize(3, 3);
    m.vertices << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0;
    m.faces.resize(1, 3);
    m.faces << 0, 1, 2;
    return m;
}

}  // namespace

TEST_CASE("STED matches the values printed by the authors' tool", "[metrics][sted]") {
    for (const Expected& e : kReference) {
        SECTION(e.name) {
            const std::string base = test::dataPath(std::string("sted/") + e.name);
            const FrameSet orig = readFolder(base + "/orig");
            const FrameSet dist = readFolder(base + "/dist");
            REQUIRE(orig.frames.size() == static_cast<size_t>(e.frames));
            REQUIRE(dist.frames.size() == orig.frames.size());
            REQUIRE(orig.frames[0].rows() == e.vertices);
            REQUIRE(orig.faces == dist.faces);

            const StedResult r = sted(orig.frames, dist.frames, orig.faces);
            CHECK_THAT(r.sted, WithinRel(e.sted, 1e-9));
            CHECK_THAT(r.spatial, WithinRel(e.spatial, 1e-9));
            CHECK_THAT(r.temporal, WithinRel(e.temporal, 1e-9));
            CHECK_THAT(r.combined(1.0), WithinRel(e.stedC1, 1e-9));
            CHECK(r.combined(StedOptions{}.c) == r.sted);

            StedOptions c1;
            c1.c = 1.0;
            CHECK_THAT(sted(orig.frames, dist.frames, orig.faces, c1).sted, WithinRel(e.stedC1, 1e-9));

            // STED_s is the mean of the per-frame values.
            const std::vector<double> perFrame = stedSpatialPerFrame(orig.frames, dist.frames, orig.faces);
            REQUIRE(perFrame.size() == orig.frames.size());
            double mean = 0;
            for (double s : perFrame) mean += s;
            CHECK_THAT(mean / perFrame.size(), WithinRel(r.spatial, 1e-12));

            const StedResult same = sted(orig.frames, orig.frames, orig.faces);
            CHECK(same.sted < 1e-12);
            CHECK(same.spatial < 1e-12);
            CHECK(same.temporal < 1e-12);
        }
    }
}

TEST_CASE("STED_s of a stretched equilateral triangle", "[metrics][sted]") {
    // Lifting the apex so that two sides become 1.1 long: ed = (0, -0.1, -0.1) with equal weights,
    // weighted mean -0.2/3, deviation 0.1 sqrt(2) / 3 at every vertex (all three edges touch
    // every closed ring).
    const TriangleMesh m = equilateral();
    Positions stretched = m.vertices;
    stretched(2, 1) = std::sqrt(1.1 * 1.1 - 0.25);
    const std::vector<Positions> original = {m.vertices, m.vertices};
    const std::vector<Positions> distorted = {m.vertices, stretched};
    const double expected = 0.1 * std::sqrt(2.0) / 3.0;

    const std::vector<double> perFrame = stedSpatialPerFrame(original, distorted, m.faces);
    REQUIRE(perFrame.size() == 2);
    CHECK(perFrame[0] == 0.0);
    CHECK_THAT(perFrame[1], WithinRel(expected, 1e-12));
    CHECK_THAT(sted(original, distorted, m.faces).spatial, WithinRel(expected / 2, 1e-12));
}

TEST_CASE("STED_s ignores rigid motion and uniform scaling", "[metrics][sted]") {
    // ed is the same for every edge, so every weighted deviation is 0.
    const TriangleMesh sphere = test::icosphere(2);
    Positions moved = (sphere.vertices * 1.7).rowwise() + Eigen::RowVector3d(0.3, -2, 5);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    moved = moved * rotation.transpose();
    const std::vector<double> perFrame = stedSpatialPerFrame({sphere.vertices}, {moved}, sphere.faces);
    CHECK(perFrame.at(0) < 1e-12);
}

TEST_CASE("STED_t of a static sequence reconstructed with a jump", "[metrics][sted]") {
    // Original static: tau = dt everywhere, speed average dt. Reconstructed frame 1 shifted by
    // 0.0004 (diameter 1): tau~ = sqrt(0.0004^2 + 0.0003^2) = 0.0005, so STED_t = 2/3 and the
    // spatial part is 0.
    const TriangleMesh m = equilateral();
    const std::vector<Positions> original = {m.vertices, m.vertices};
    const std::vector<Positions> distorted = {m.vertices, translated({m.vertices}, {0, 0, 0.0004})[0]};
    const StedResult r = sted(original, distorted, m.faces);
    CHECK(r.spatial < 1e-15);
    CHECK_THAT(r.temporal, WithinRel(2.0 / 3.0, 1e-9));
    CHECK_THAT(r.sted, WithinRel(StedOptions{}.c * 2.0 / 3.0, 1e-9));

    // One frame has no temporal part.
    CHECK(sted({m.vertices}, {distorted[1]}, m.faces).temporal == 0.0);
}

TEST_CASE("STED_t averages speeds over [f-4, f+5]", "[metrics][sted]") {
    // The original moves a vertex-independent step s_g = g * 1e-3 per frame; the reconstruction
    // is static. Then |tau~ - tau| / sbar at frame f = (tau_f - dt) / mean(tau_g, g in window).
    const TriangleMesh m = equilateral();
    const int frames = 14;
    std::vector<Positions> original, still;
    double offset = 0;
    for (int f = 0; f < frames; ++f) {
        offset += f * 1e-3;
        original.push_back(translated({m.vertices}, {offset, 0, 0})[0]);
        still.push_back(m.vertices);
    }
    const double dt = 0.0003;
    auto tau = [&](int g) { return std::sqrt(std::pow(g * 1e-3, 2) + dt * dt); };
    double expected = 0;
    for (int f = 1; f < frames; ++f) {
        double sum = 0;
        int count = 0;
        for (int g = std::max(1, f - 4); g <= std::min(frames - 1, f + 5); ++g, ++count) sum += tau(g);
        expected += (tau(f) - dt) / (sum / count);
    }
    expected /= frames - 1;
    CHECK_THAT(sted(original, still, m.faces).temporal, WithinRel(expected, 1e-12));
}

TEST_CASE("E_rms and KG of a translated copy", "[metrics]") {
    const TriangleMesh sphere = test::icosphere(2);  // unit sphere centred at the origin
    const std::vector<Positions> original = {sphere.vertices, sphere.vertices, sphere.vertices};
    const Eigen::RowVector3d t(0.003, -0.004, 0.012);  // |t| = 0.013
    const std::vector<Positions> shifted = translated(original, t);

    CHECK_THAT(ermsError(original, shifted), WithinRel(1000 * 0.013 / std::sqrt(3.0), 1e-12));
    for (double e : ermsPerFrame(original, shifted)) CHECK_THAT(e, WithinRel(1000 * 0.013 / std::sqrt(3.0), 1e-12));
    // Every vertex lies at distance 1 from its frame's centroid: ||A - E(A)|| = sqrt(V F).
    CHECK_THAT(kgError(original, shifted), WithinRel(100 * 0.013, 1e-9));
    CHECK(ermsError(original, original) == 0.0);
    CHECK(kgError(original, original) == 0.0);

    // Reconstructing every frame by its centroid is KG = 100 by definition.
    std::vector<Positions> centroids = original;
    for (auto& f : centroids) f.rowwise() = f.colwise().mean();
    CHECK_THAT(kgError(original, centroids), WithinRel(100.0, 1e-12));
}

TEST_CASE("ermsPerFrame combines into E_rms", "[metrics]") {
    const TriangleMesh sphere = test::icosphere(1);
    std::vector<Positions> original, reconstructed;
    for (int f = 0; f < 4; ++f) {
        original.push_back(sphere.vertices * (1 + 0.1 * f));
        reconstructed.push_back(translated({original.back()}, {0.001 * f, 0, 0})[0]);
    }
    const std::vector<double> perFrame = ermsPerFrame(original, reconstructed);
    REQUIRE(perFrame.size() == 4);
    CHECK(perFrame[0] == 0.0);
    CHECK_THAT(perFrame[2], WithinRel(1000 * 0.002 / std::sqrt(3.0), 1e-12));
    double squares = 0;
    for (double e : perFrame) squares += e * e;
    CHECK_THAT(ermsError(original, reconstructed), WithinRel(std::sqrt(squares / 4), 1e-12));
}

TEST_CASE("metrics reject mismatched input", "[metrics]") {
    const TriangleMesh m = equilateral();
    const std::vector<Positions> two = {m.vertices, m.vertices};
    const std::vector<Positions> one = {m.vertices};
    CHECK_THROWS_AS(ermsError(two, one), ParameterError);
    CHECK_THROWS_AS(kgError({}, {}), ParameterError);
    CHECK_THROWS_AS(sted(two, one, m.faces), ParameterError);
    Positions fewer = m.vertices.topRows(2);
    CHECK_THROWS_AS(ermsPerFrame(one, {fewer}), ParameterError);
    Triangles bad = m.faces;
    bad(0, 2) = 7;
    CHECK_THROWS_AS(stedSpatialPerFrame(one, one, bad), ParameterError);
}

TEST_CASE("STED of several sequences: each one's own, pooled frame-weighted, a jump between them changes nothing",
          "[metrics][sted][sequences]") {
    const MeshSequence tube = test::articulatedTube(21, 16, 20);
    // A reconstruction that wobbles a little, differently per vertex and frame.
    std::vector<Positions> reconstructed = tube.frames;
    for (size_t f = 0; f < reconstructed.size(); ++f)
        for (Eigen::Index v = 0; v < reconstructed[f].rows(); ++v)
            reconstructed[f](v, 0) += 2e-3 * std::sin(0.7 * static_cast<double>(v) + 1.3 * static_cast<double>(f));
    const std::vector<SequenceRange> ranges = {{"a", "a", 0, 12}, {"b", "b", 12, 9}};
    auto slice = [](const std::vector<Positions>& x, int first, int count) {
        return std::vector<Positions>(x.begin() + first, x.begin() + first + count);
    };

    std::vector<StedResult> perSequence;
    const StedResult pooled = stedOfSequences(tube.frames, reconstructed, tube.faces, ranges, {}, &perSequence);
    REQUIRE(perSequence.size() == 2);
    const StedResult a = sted(slice(tube.frames, 0, 12), slice(reconstructed, 0, 12), tube.faces);
    const StedResult b = sted(slice(tube.frames, 12, 9), slice(reconstructed, 12, 9), tube.faces);
    CHECK(perSequence[0].temporal == a.temporal);
    CHECK(perSequence[0].spatial == a.spatial);
    CHECK(perSequence[1].temporal == b.temporal);
    CHECK(perSequence[1].sted == b.sted);
    CHECK_THAT(pooled.temporal, WithinRel((12 * a.temporal + 9 * b.temporal) / 21, 1e-14));
    CHECK_THAT(pooled.spatial, WithinRel((12 * a.spatial + 9 * b.spatial) / 21, 1e-14));
    CHECK_THAT(pooled.sted, WithinRel(pooled.combined(StedOptions{}.c), 1e-14));

    // The second sequence far away, original and reconstruction alike: a jump at frame 12.
    std::vector<Positions> farOriginal = tube.frames, farReconstructed = reconstructed;
    for (int f = 12; f < 21; ++f) {
        farOriginal[f].rowwise() += Eigen::RowVector3d(4.0, 0, 0);
        farReconstructed[f].rowwise() += Eigen::RowVector3d(4.0, 0, 0);
    }
    const StedResult jumped = stedOfSequences(farOriginal, farReconstructed, tube.faces, ranges);
    CHECK_THAT(jumped.temporal, WithinRel(pooled.temporal, 1e-9));
    CHECK_THAT(jumped.spatial, WithinRel(pooled.spatial, 1e-9));
    // Across the boundary, the jump would count: the test above would see it.
    const double across = sted(farOriginal, farReconstructed, tube.faces).temporal;
    CHECK(std::abs(across - pooled.temporal) > 0.05 * pooled.temporal);

    // No ranges or one: sted() itself.
    const StedResult whole = sted(tube.frames, reconstructed, tube.faces);
    CHECK(stedOfSequences(tube.frames, reconstructed, tube.faces, {}).temporal == whole.temporal);
    CHECK(stedOfSequences(tube.frames, reconstructed, tube.faces, {{"all", "x", 0, 21}}).sted == whole.sted);
    CHECK_THROWS_AS(stedOfSequences(tube.frames, reconstructed, tube.faces, {{"a", "a", 0, 12}}), ParameterError);
}
