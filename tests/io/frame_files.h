#pragma once
// Helpers of the frame-file parser tests (test_obj_file, test_off_file, test_ply_file): awkward
// positions and the bit-for-bit comparison of a parsed mesh.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "sparsedg/core/mesh.h"
#include "sparsedg/io/polygon_mesh.h"

namespace sdg::test {

// Positions with awkward values: irrational, tiny, huge, negative, subnormal.
inline sdg::Positions awkwardPositions(const sdg::Positions& base) {
    sdg::Positions p = base;
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        for (int k = 0; k < 3; ++k) p(i, k) = p(i, k) * M_PI * std::pow(10.0, static_cast<double>((i * 3 + k) % 41 - 20)) - 1.0 / 3.0;
    p(0, 0) = 1e-310;  // subnormal
    p(1, 1) = -1.7976931348623157e308;
    return p;
}

// "%.17g": the digits that read back to the same double.
inline std::string g17(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

inline void requireSameMesh(const sdg::PolygonMesh& read, const sdg::TriangleMesh& expected) {
    REQUIRE(read.vertices.rows() == expected.vertices.rows());
    // Bit-identical, not approximately equal.
    REQUIRE(std::memcmp(read.vertices.data(), expected.vertices.data(), sizeof(double) * expected.vertices.size()) == 0);
    REQUIRE(sdg::triangulate(read.polygons) == expected.faces);
}

}  // namespace sdg::test
