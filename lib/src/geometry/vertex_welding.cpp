#include "sparsedg/geometry/vertex_welding.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "sparsedg/core/errors.h"

namespace sdg {

namespace {

// Cells of a uniform grid with the tolerance as edge length: coinciding vertices are in the same
// or a neighbouring cell.
struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
    size_t operator()(const CellKey& k) const {
        // Unsigned arithmetic: it wraps, where a signed product of a large cell index would overflow.
        const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
        return static_cast<size_t>(u(k.x) * 73856093ULL ^ u(k.y) * 19349663ULL ^ u(k.z) * 83492791ULL);
    }
};

// Cell indices stay within +-2^52, so that a neighbour's index (cell + 1) and the hash's products
// are defined, and the float-to-integer cast is too: floor(x / tolerance) is clamped before it is
// converted (its argument is finite, checked before any index arithmetic). Clamping only makes
// far-away cells share a bucket; whether two vertices weld is decided by their distance.
constexpr double kCellLimit = 4503599627370496.0;  // 2^52

std::int64_t cellIndex(double coordinate, double tolerance) {
    const double cell = std::floor(coordinate / tolerance);
    return static_cast<std::int64_t>(std::clamp(cell, -kCellLimit, kCellLimit));
}

bool coincideInEveryFrame(const std::vector<Positions>& frames, int a, int b, double tolerance) {
    for (const Positions& p : frames)
        if ((p.row(a) - p.row(b)).squaredNorm() > tolerance * tolerance) return false;
    return true;
}

}  // namespace

WeldedFrames weldCoincidentVertices(const Triangles& faces, const std::vector<Positions>& frames, double tolerance) {
    if (frames.empty()) throw InputError("no frames to weld");
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) throw ParameterError("the weld tolerance must be a finite number > 0");
    const int vertexCount = static_cast<int>(frames[0].rows());
    for (const Positions& p : frames)
        if (p.rows() != vertexCount) throw InputError("frames with different vertex counts cannot be welded");
    // Finite coordinates before any index arithmetic: a NaN or infinite coordinate has no cell.
    for (size_t f = 0; f < frames.size(); ++f)
        for (Eigen::Index v = 0; v < frames[f].rows(); ++v)
            if (!frames[f].row(v).allFinite())
                throw InputError("frame " + std::to_string(f) + ": vertex " + std::to_string(v) + " has a NaN or infinite coordinate");

    std::vector<bool> used(static_cast<size_t>(vertexCount), false);
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int c = 0; c < 3; ++c) {
            const int v = faces(f, c);
            if (v < 0 || v >= vertexCount) throw InputError("face " + std::to_string(f) + " uses vertex " + std::to_string(v) + " of " +
                                                            std::to_string(vertexCount));
            used[static_cast<size_t>(v)] = true;
        }

    // Each used vertex joins the first earlier kept vertex it coincides with in every frame.
    const Positions& rest = frames[0];
    std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
    std::vector<int> keptOf(static_cast<size_t>(vertexCount), -1);
    std::vector<int> kept;
    auto cellOf = [&](int v) {
        return CellKey{cellIndex(rest(v, 0), tolerance), cellIndex(rest(v, 1), tolerance), cellIndex(rest(v, 2), tolerance)};
    };
    for (int v = 0; v < vertexCount; ++v) {
        if (!used[static_cast<size_t>(v)]) continue;
        const CellKey cell = cellOf(v);
        int match = -1;
        for (std::int64_t dx = -1; dx <= 1 && match < 0; ++dx)
            for (std::int64_t dy = -1; dy <= 1 && match < 0; ++dy)
                for (std::int64_t dz = -1; dz <= 1 && match < 0; ++dz) {
                    const auto it = grid.find({cell.x + dx, cell.y + dy, cell.z + dz});
                    if (it == grid.end()) continue;
                    for (int candidate : it->second)
                        if (coincideInEveryFrame(frames, v, candidate, tolerance)) {
                            match = candidate;
                            break;
                        }
                }
        if (match >= 0) {
            keptOf[static_cast<size_t>(v)] = keptOf[static_cast<size_t>(match)];
        } else {
            keptOf[static_cast<size_t>(v)] = static_cast<int>(kept.size());
            kept.push_back(v);
            grid[cell].push_back(v);
        }
    }

    WeldedFrames out;
    out.newIndexOf = keptOf;
    for (const Positions& p : frames) {
        Positions q(static_cast<Eigen::Index>(kept.size()), 3);
        for (size_t i = 0; i < kept.size(); ++i) q.row(static_cast<Eigen::Index>(i)) = p.row(kept[i]);
        out.frames.push_back(std::move(q));
    }
    std::vector<Eigen::Vector3i> triangles;
    triangles.reserve(static_cast<size_t>(faces.rows()));
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
        const Eigen::Vector3i t(keptOf[static_cast<size_t>(faces(f, 0))], keptOf[static_cast<size_t>(faces(f, 1))],
                                keptOf[static_cast<size_t>(faces(f, 2))]);
        if (t(0) == t(1) || t(1) == t(2) || t(0) == t(2)) {
            ++out.collapsedFaces;
            continue;
        }
        triangles.push_back(t);
        out.keptFaces.push_back(static_cast<int>(f));
    }
    out.faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t f = 0; f < triangles.size(); ++f) out.faces.row(static_cast<Eigen::Index>(f)) = triangles[f].transpose();
    return out;
}

}  // namespace sdg
