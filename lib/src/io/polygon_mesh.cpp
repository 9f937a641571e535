#include "sparsedg/io/polygon_mesh.h"

#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

Triangles triangulate(const std::vector<std::vector<int>>& polygons) {
    size_t count = 0;
    for (const auto& p : polygons) {
        if (p.size() < 3) throw Error("triangulate: polygon with " + std::to_string(p.size()) + " vertices");
        count += p.size() - 2;
    }
    Triangles t(static_cast<Eigen::Index>(count), 3);
    Eigen::Index row = 0;
    for (const auto& p : polygons)
        for (size_t i = 1; i + 1 < p.size(); ++i) t.row(row++) << p[0], p[i], p[i + 1];
    return t;
}

}  // namespace sdg
