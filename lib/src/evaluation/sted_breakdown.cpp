// Where STED_s comes from (see the header).
#include "sparsedg/evaluation/sted_breakdown.h"

#include <algorithm>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

StedBreakdown stedBreakdown(const std::vector<Positions>& original, const std::vector<Positions>& reconstructed,
                            const Triangles& faces, const std::vector<std::vector<bool>>& moving) {
    StedBreakdown b;
    b.perFrame = stedSpatialPerFrame(original, reconstructed, faces);
    b.perVertex = stedSpatialPerVertex(original, reconstructed, faces);
    const Eigen::Index vertices = b.perVertex.size();
    if (moving.empty() || vertices == 0) return b;
    const double total = b.perVertex.sum();
    constexpr int kOverlapClasses = 5;  // 0, 1, 2, 3, 4 or more components
    std::vector<int> count(vertices, 0);
    for (size_t k = 0; k < moving.size(); ++k) {
        if (static_cast<Eigen::Index>(moving[k].size()) != vertices)
            throw ParameterError("STED breakdown: component " + std::to_string(k) + " has " +
                                 std::to_string(moving[k].size()) + " vertices, expected " + std::to_string(vertices));
        double sum = 0;
        int n = 0;
        for (Eigen::Index v = 0; v < vertices; ++v)
            if (moving[k][v]) sum += b.perVertex(v), ++n, ++count[v];
        b.componentMean.push_back(n > 0 ? sum / n : 0.0);
        b.componentShare.push_back(total > 0 ? sum / total : 0.0);
        b.componentMoving.push_back(static_cast<double>(n) / static_cast<double>(vertices));
    }
    b.overlapVertices.assign(kOverlapClasses, 0.0);
    b.overlapMean.assign(kOverlapClasses, 0.0);
    for (Eigen::Index v = 0; v < vertices; ++v) {
        const int c = std::min(count[v], kOverlapClasses - 1);
        b.overlapVertices[c] += 1;
        b.overlapMean[c] += b.perVertex(v);
    }
    for (int c = 0; c < kOverlapClasses; ++c) {
        if (b.overlapVertices[c] > 0) b.overlapMean[c] /= b.overlapVertices[c];
        b.overlapVertices[c] /= static_cast<double>(vertices);
    }
    return b;
}

}  // namespace sdg
