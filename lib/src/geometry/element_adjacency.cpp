#include "sparsedg/geometry/element_adjacency.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <utility>

namespace sdg {

std::vector<MeshEdge> meshEdges(const Triangles& faces) {
    // (a, b, triangle) per triangle side, sorted: an edge's sides are adjacent, lowest triangle first.
    std::vector<std::array<int, 3>> sides;
    sides.reserve(static_cast<size_t>(faces.rows()) * 3);
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int c = 0; c < 3; ++c) {
            const auto [a, b] = std::minmax(faces(f, c), faces(f, (c + 1) % 3));
            sides.push_back({a, b, static_cast<int>(f)});
        }
    std::sort(sides.begin(), sides.end());
    std::vector<MeshEdge> edges;
    for (const auto& [a, b, f] : sides) {
        if (!edges.empty() && edges.back().a == a && edges.back().b == b) {
            if (edges.back().right < 0) edges.back().right = f;
        } else {
            edges.push_back({a, b, f, -1});
        }
    }
    return edges;
}

ElementAdjacency triangleAdjacency(const Triangles& faces) {
    ElementAdjacency neighbours(static_cast<size_t>(faces.rows()));
    std::map<std::pair<int, int>, int> firstOwner;
    for (int t = 0; t < faces.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
            const auto edge = std::minmax(faces(t, c), faces(t, (c + 1) % 3));
            auto [it, inserted] = firstOwner.emplace(edge, t);
            if (!inserted) {
                neighbours[static_cast<size_t>(t)].push_back(it->second);
                neighbours[static_cast<size_t>(it->second)].push_back(t);
            }
        }
    return neighbours;
}

ElementAdjacency vertexAdjacency(const Triangles& faces, int vertexCount) {
    ElementAdjacency neighbours(static_cast<size_t>(vertexCount));
    for (int t = 0; t < faces.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
            const int a = faces(t, c), b = faces(t, (c + 1) % 3);
            neighbours[static_cast<size_t>(a)].push_back(b);
            neighbours[static_cast<size_t>(b)].push_back(a);
        }
    for (std::vector<int>& n : neighbours) {
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
    }
    return neighbours;
}

VertexCorners vertexCorners(const Triangles& faces, int vertexCount) {
    VertexCorners incident;
    incident.start.assign(static_cast<size_t>(vertexCount) + 1, 0);
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int k = 0; k < 3; ++k) ++incident.start[static_cast<size_t>(faces(f, k)) + 1];
    std::partial_sum(incident.start.begin(), incident.start.end(), incident.start.begin());
    incident.corners.resize(3 * static_cast<size_t>(faces.rows()));
    std::vector<int> fill(incident.start.begin(), incident.start.end() - 1);
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int k = 0; k < 3; ++k) incident.corners[static_cast<size_t>(fill[static_cast<size_t>(faces(f, k))]++)] = static_cast<int>(3 * f + k);
    return incident;
}

}  // namespace sdg
