#pragma once
// Basic mesh types shared by every part of the core library.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace sdg {

// V x 3 vertex positions, one row per vertex.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
// M x 3 triangle vertex indices (0-based), one row per triangle, counter-clockwise.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
// Per element (triangle or vertex), the indices of the elements it touches (geometry/element_adjacency.h).
using ElementAdjacency = std::vector<std::vector<int>>;

struct TriangleMesh {
    Positions vertices;
    Triangles faces;
};

// A mesh animation: F frames with one shared connectivity. Frame 0 is the reference.
struct MeshSequence {
    Triangles faces;
    std::vector<Positions> frames;
    std::vector<std::string> frameNames;  // file each frame came from (for messages)

    int frameCount() const { return static_cast<int>(frames.size()); }
    int vertexCount() const { return frames.empty() ? 0 : static_cast<int>(frames[0].rows()); }
    int triangleCount() const { return static_cast<int>(faces.rows()); }
    TriangleMesh referenceMesh() const { return {frames.at(0), faces}; }
};

}  // namespace sdg
