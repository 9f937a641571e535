// What makes a local edit valid (see the header).
#include "sparsedg/core/edited_pose.h"

#include <string>
#include <vector>

namespace sdg {

std::string localEditProblem(const LocalEdit& edit, Eigen::Index K, Eigen::Index vertices) {
    if (edit.change.size() != K)
        return "the local edit has " + std::to_string(edit.change.size()) + " weight changes, expected K = " + std::to_string(K);
    if (!edit.change.allFinite()) return "the local edit has a weight change that is not a finite number";
    if (!(edit.radius > 0) || !std::isfinite(edit.radius))
        return "the local edit's radius must be > 0 and finite, got " + std::to_string(edit.radius);
    if (edit.centres.empty()) return "the local edit has no centre vertex";
    for (int c : edit.centres)
        if (c < 0) return "the local edit has a negative centre vertex (" + std::to_string(c) + ")";
    for (int h : edit.holds)
        if (h < 0) return "the local edit holds a negative vertex (" + std::to_string(h) + ")";
    if (vertices >= 0) {
        std::vector<int> points = edit.centres;
        points.insert(points.end(), edit.holds.begin(), edit.holds.end());
        for (int v : points)
            if (v >= vertices)
                return "the local edit's vertex " + std::to_string(v) + " is not one of the mesh's " + std::to_string(vertices) +
                       " vertices";
    }
    const size_t points = edit.centres.size() + edit.holds.size();
    if (edit.offsets.rows() && (edit.offsets.rows() != static_cast<Eigen::Index>(points) || edit.offsets.cols() != 3))
        return "the local edit has " + std::to_string(edit.centres.size()) + " centres and " + std::to_string(edit.holds.size()) +
               " holds but " + std::to_string(edit.offsets.rows()) + " offsets";
    if (!edit.offsets.allFinite()) return "the local edit has an offset that is not a finite number";
    return {};
}

}  // namespace sdg
