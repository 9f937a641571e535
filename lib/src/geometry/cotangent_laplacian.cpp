// The clamped cotangent Laplacian (see the header).
#include "sparsedg/geometry/cotangent_laplacian.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

CotangentLaplacian clampedCotangentLaplacian(const Positions& rest, const Triangles& faces) {
    const int V = static_cast<int>(rest.rows());
    CotangentLaplacian out;
    out.mass = Eigen::VectorXd::Zero(V);
    // Half the clamped cotangent of each angle, onto the edge opposite it; summed per edge in
    // the order of the triangles.
    std::vector<std::vector<CotangentNeighbour>> half(static_cast<size_t>(V));
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const int v = faces(t, k);
            if (v < 0 || v >= V)
                throw ParameterError("triangle " + std::to_string(t) + " has vertex " + std::to_string(v) + ", out of range (0.." +
                                     std::to_string(V - 1) + ")");
        }
        const double area = 0.5 * (rest.row(faces(t, 1)) - rest.row(faces(t, 0))).cross(rest.row(faces(t, 2)) - rest.row(faces(t, 0))).norm();
        for (int k = 0; k < 3; ++k) {
            out.mass(faces(t, k)) += area / 3.0;
            const int a = faces(t, k), b = faces(t, (k + 1) % 3), c = faces(t, (k + 2) % 3);
            const Eigen::RowVector3d u = rest.row(b) - rest.row(a), w = rest.row(c) - rest.row(a);
            const double sine = u.cross(w).norm();
            if (!(sine > 1e-14 * u.norm() * w.norm())) continue;  // no area: no angle to speak of
            const double cot = std::clamp(u.dot(w) / sine, 0.0, CotangentLaplacian::kMaxCotangent);
            if (cot == 0) continue;
            half[static_cast<size_t>(b)].push_back({c, 0.5 * cot});
            half[static_cast<size_t>(c)].push_back({b, 0.5 * cot});
        }
    }
    out.neighbours.resize(static_cast<size_t>(V));
    for (int i = 0; i < V; ++i) {
        auto& h = half[static_cast<size_t>(i)];
        std::stable_sort(h.begin(), h.end(), [](const CotangentNeighbour& x, const CotangentNeighbour& y) { return x.vertex < y.vertex; });
        auto& row = out.neighbours[static_cast<size_t>(i)];
        for (const CotangentNeighbour& n : h) {
            if (n.vertex == i) continue;  // a triangle with a repeated vertex
            if (!row.empty() && row.back().vertex == n.vertex)
                row.back().weight += n.weight;
            else
                row.push_back(n);
        }
    }
    return out;
}

}  // namespace sdg
