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

// One of several sequences trained on as one set (io/training_set.h): frames firstFrame ..
// firstFrame + frameCount - 1 of the set. Temporal things (rotation lifting, STED_t, the held-out
// split) restart at its first frame.
struct SequenceRange {
    std::string name;    // what the studio and evaluate show: the folder's or file's name
    std::string origin;  // the input path as given
    int firstFrame = 0;
    int frameCount = 0;
};

// A mesh animation: F frames with one shared connectivity. Frame 0 is the reference.
struct MeshSequence {
    Triangles faces;
    std::vector<Positions> frames;
    std::vector<std::string> frameNames;  // file each frame came from (for messages)
    double framesPerSecond = 0.0;         // the rate the frames were sampled at; 0: not known
    std::vector<SequenceRange> sequences;  // several sequences in one set; empty: one sequence

    int frameCount() const { return static_cast<int>(frames.size()); }
    int vertexCount() const { return frames.empty() ? 0 : static_cast<int>(frames[0].rows()); }
    int triangleCount() const { return static_cast<int>(faces.rows()); }
    TriangleMesh referenceMesh() const { return {frames.at(0), faces}; }
};

}  // namespace sdg
