#pragma once
// A hand-built decomposition for the result file's tests: every stored field set, with values
// that are not round in binary, and a bit-for-bit comparison of two decompositions.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <string>

#include "sparsedg/decompose/decomposition.h"
#include "../support.h"

namespace sdg::test {

// Values that are not round in binary, so that any conversion shows.
inline double value(int i) { return std::sin(1.0 + i) * 1e3 / 7.0; }

inline Decomposition handBuilt(Method method, bool motions) {
    const TriangleMesh mesh = grid(1.0, 0.5, 3, 2);
    Decomposition d;
    d.settings.method = method;
    d.settings.solver.components = 3;
    d.settings.solver.dMin = 0.123;
    d.settings.solver.dMax = 0.789;
    d.settings.solver.lambda = 2.5;
    d.settings.solver.rho = 11.0;
    d.settings.solver.iterations = 7;
    d.settings.solver.admmIterations = 13;
    d.settings.solver.tolerance = 1e-7;
    d.settings.solver.constraint = WeightConstraint::Signed;
    d.settings.solver.compat = true;
    d.settings.heatTimeFactor = 3.25;
    d.settings.align = true;
    d.settings.solver.componentSolver = ComponentSolver::Fast;
    d.settings.globalMotion = Toggle::Off;
    d.settings.rotationLifting = Toggle::On;
    d.settings.stretch = StretchRepresentation::Log;
    d.settings.lambdaScaling = LambdaScaling::Sqrt;
    d.globalMotionApplied = motions;
    d.rotationsLifted = true;
    d.faces = mesh.faces;
    d.reference = mesh.vertices;
    d.reference(1, 2) = value(99);
    d.normalization.offset = Eigen::RowVector3d(value(1), value(2), value(3));
    d.normalization.scale = 0.1 + 1.0 / 3.0;
    const int F = 4, K = 3, E = d.elementCount(), b = d.blockSize();
    for (int f = 0; f < F; ++f) d.frameNames.push_back("frame_" + std::to_string(f) + "_ü.obj");
    if (motions) {
        for (int f = 0; f < F; ++f) {
            RigidMotion m;
            m.rotation = Eigen::AngleAxisd(0.1 * f + 0.05, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
            m.translation = Eigen::RowVector3d(value(10 + f), value(20 + f), value(30 + f));
            d.frameMotions.push_back(m);
        }
    }
    d.solution.weights.resize(F, K);
    d.solution.components.resize(K, b * E);
    d.solution.penalties.resize(K, E);
    int i = 0;
    for (int r = 0; r < F; ++r)
        for (int c = 0; c < K; ++c) d.solution.weights(r, c) = value(i++);
    for (int r = 0; r < K; ++r)
        for (int c = 0; c < b * E; ++c) d.solution.components(r, c) = (c % 5 == 0) ? 0.0 : value(i++);
    for (int r = 0; r < K; ++r)
        for (int c = 0; c < E; ++c) d.solution.penalties(r, c) = value(i++);
    d.solution.centres = {E - 1, 0, E / 2};
    d.solution.objective = {value(500), value(501), value(502)};
    d.solution.dataScale = 25.2194;
    d.solution.iterationsRun = 3;
    // A pose library: names of different lengths (UTF-8 too), weights not round in binary and a -0.
    d.poses = PoseLibrary(K);
    d.poses.add("smile", Eigen::Vector3d(value(600), value(601), -0.0));
    d.poses.add("Lächeln, weit offen (2)", Eigen::Vector3d(value(602), value(603), value(604)));
    d.poses.add("x", Eigen::Vector3d(1e-300, -value(605), 2.0));
    return d;
}

// Bit-for-bit equality of two pose libraries (-0 and 0 differ).
inline void requireSamePoses(const PoseLibrary& a, const PoseLibrary& b) {
    REQUIRE(a.size() == b.size());
    for (int p = 0; p < a.size(); ++p) {
        CHECK(a.at(p).name == b.at(p).name);
        REQUIRE(a.at(p).weights.size() == b.at(p).weights.size());
        CHECK(std::memcmp(a.at(p).weights.data(), b.at(p).weights.data(), sizeof(double) * a.at(p).weights.size()) == 0);
        CHECK(a.at(p).edits == b.at(p).edits);  // bit for bit
    }
}

// Bit-for-bit comparison of every stored field (all but settings.threads, a run-time choice).
inline void requireEqual(const Decomposition& a, const Decomposition& b) {
    CHECK(a.settings.method == b.settings.method);
    CHECK(a.settings.solver.components == b.settings.solver.components);
    CHECK(a.settings.solver.dMin == b.settings.solver.dMin);
    CHECK(a.settings.solver.dMax == b.settings.solver.dMax);
    CHECK(a.settings.solver.lambda == b.settings.solver.lambda);
    CHECK(a.settings.solver.rho == b.settings.solver.rho);
    CHECK(a.settings.solver.iterations == b.settings.solver.iterations);
    CHECK(a.settings.solver.admmIterations == b.settings.solver.admmIterations);
    CHECK(a.settings.solver.tolerance == b.settings.solver.tolerance);
    CHECK(a.settings.solver.constraint == b.settings.solver.constraint);
    CHECK(a.settings.solver.compat == b.settings.solver.compat);
    CHECK(a.settings.heatTimeFactor == b.settings.heatTimeFactor);
    CHECK(a.settings.align == b.settings.align);
    CHECK(a.settings.solver.componentSolver == b.settings.solver.componentSolver);
    CHECK(a.settings.globalMotion == b.settings.globalMotion);
    CHECK(a.settings.rotationLifting == b.settings.rotationLifting);
    CHECK(a.settings.stretch == b.settings.stretch);
    CHECK(a.settings.lambdaScaling == b.settings.lambdaScaling);
    CHECK(a.globalMotionApplied == b.globalMotionApplied);
    CHECK(a.rotationsLifted == b.rotationsLifted);
    CHECK(a.faces == b.faces);
    CHECK(a.frameNames == b.frameNames);
    CHECK(a.reference == b.reference);
    CHECK(a.normalization.offset == b.normalization.offset);
    CHECK(a.normalization.scale == b.normalization.scale);
    REQUIRE(a.frameMotions.size() == b.frameMotions.size());
    for (size_t f = 0; f < a.frameMotions.size(); ++f) {
        CHECK(a.frameMotions[f].rotation == b.frameMotions[f].rotation);
        CHECK(a.frameMotions[f].translation == b.frameMotions[f].translation);
    }
    CHECK(a.solution.weights == b.solution.weights);
    CHECK(a.solution.components == b.solution.components);
    CHECK(a.solution.penalties == b.solution.penalties);
    CHECK(a.solution.centres == b.solution.centres);
    CHECK(a.solution.objective == b.solution.objective);
    CHECK(a.solution.dataScale == b.solution.dataScale);
    CHECK(a.solution.iterationsRun == b.solution.iterationsRun);
    requireSamePoses(a.poses, b.poses);
    CHECK(a.surface == b.surface);
    CHECK(a.noiseLevel.measured() == b.noiseLevel.measured());
    if (a.noiseLevel.measured()) {
        CHECK(a.noiseLevel.medianNoise == b.noiseLevel.medianNoise);
        CHECK(a.noiseLevel.medianMotion == b.noiseLevel.medianMotion);
        CHECK(a.noiseLevel.medianRatio == b.noiseLevel.medianRatio);
        CHECK(a.noiseLevel.noisy == b.noiseLevel.noisy);
    }
    REQUIRE(a.lambdaChoice.candidates.size() == b.lambdaChoice.candidates.size());
    for (size_t i = 0; i < a.lambdaChoice.candidates.size(); ++i) {
        const LambdaCandidate &x = a.lambdaChoice.candidates[i], &y = b.lambdaChoice.candidates[i];
        CHECK(x.lambda == y.lambda);
        CHECK(x.validationErms == y.validationErms);
        CHECK(x.movingShare == y.movingShare);
        CHECK(x.deadComponents == y.deadComponents);
    }
    CHECK(a.lambdaChoice.chosen == b.lambdaChoice.chosen);
    CHECK(a.lambdaChoice.trainingFrames == b.lambdaChoice.trainingFrames);
    CHECK(a.lambdaChoice.validationFrames == b.lambdaChoice.validationFrames);
}

// A surface that uses every dataset of /surface, for handBuilt's grid (12 vertices, 12
// triangles: 6 quads).
inline Surface handBuiltSurface() {
    Surface s;
    s.texcoords.resize(14, 2);
    for (Eigen::Index i = 0; i < s.texcoords.rows(); ++i) s.texcoords.row(i) << value(static_cast<int>(i)) / 1e3, 1.0 / (3.0 + i);
    s.cornerTexcoords.resize(12, 3);
    s.cornerNormals.resize(12, 3);
    for (Eigen::Index t = 0; t < 12; ++t)
        for (int c = 0; c < 3; ++c) {
            s.cornerTexcoords(t, c) = t == 5 ? -1 : static_cast<int>((t + c) % 14);
            s.cornerNormals(t, c) = static_cast<int>((2 * t + c) % 9);
        }
    s.normalCount = 10;  // one slot no corner uses: the input had an unused vn line
    s.materials = {"Skin", "Cloth \u00e9 with spaces"};
    s.triangleMaterials = {-1, -1, 0, 0, 0, 0, 1, 1, 1, 1, 0, 0};
    s.materialLibraries = {{"grid.mtl", "newmtl Skin\nKd 1 0.5 0.25\nmap_Kd skin.png\n\nnewmtl Cloth \u00e9 with spaces\n", "/data/grid \u00e9"},
                           {"../elsewhere.mtl", "", ""}};
    s.polygonSizes = {4, 4, 4, 4, 4, 4};
    s.groupLines = {{0, "o Grid"}, {0, "g lower"}, {2, "s 1"}, {4, "g upper part"}, {6, "s off"}};
    s.sourceVertices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, -1, 3};
    return s;
}

}  // namespace sdg::test
