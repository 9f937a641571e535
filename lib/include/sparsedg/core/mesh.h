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

// An input's surface attributes (texture coordinates, normal slots, materials, polygons, the
// file's vertex order): core/surface.h says what each field means and what is computed from them.
using Texcoords = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

// An OBJ mtllib file: its name as the OBJ wrote it and, when it was a readable file beside the
// input, its text (copied next to exported OBJ files) and the absolute path of the folder it was
// read from (where the texture images it names are found: io/material_textures.h); empty text
// and folder when it was not.
struct MaterialLibrary {
    std::string name;
    std::string text;
    std::string folder;
    bool operator==(const MaterialLibrary& o) const { return name == o.name && text == o.text && folder == o.folder; }
};

// An OBJ grouping line (o, g or s) as the input wrote it, kept in place: before the face
// `polygon` (the number of faces before it; the face count: after the last face).
struct GroupLine {
    int polygon = 0;
    std::string line;  // "o Tube", "g upper", "s off", without comment and surrounding blanks
    bool operator==(const GroupLine& o) const { return polygon == o.polygon && line == o.line; }
};

struct Surface {
    // (u, v) in OBJ's (and OpenGL's) convention, v up from the image's bottom: an OBJ's vt lines
    // in file order (a third coordinate w is dropped), or a scene's first UV channel, one row per
    // distinct (vertex, uv) (Assimp gives glTF's v already flipped to this convention).
    Texcoords texcoords;
    Triangles cornerTexcoords;  // M x 3 rows of `texcoords`, -1: none; 0 rows: no corner has one

    // Normal slots: corners that share a slot share one normal, which exports recompute from
    // each pose (area-weighted over the slot's triangles); the input's normal vectors are not
    // kept. OBJ: the vn index of each corner (normalCount = the number of vn lines, so that the
    // indices written back are the input's); scenes: a vertex's copies with the same normal.
    Triangles cornerNormals;  // M x 3 slots in 0 .. normalCount - 1, -1: none; 0 rows: no normals
    int normalCount = 0;

    // Material groups: names (OBJ usemtl, a scene's material names) in order of first use, and
    // each triangle's (-1: none, as before an OBJ's first usemtl). Empty: no materials.
    std::vector<std::string> materials;
    std::vector<int> triangleMaterials;
    std::vector<MaterialLibrary> materialLibraries;  // OBJ mtllib, in file order

    // The input's faces: corner counts of its polygons in file order, each polygon's triangles
    // consecutive in the triangle list (fan: (c0, c1, c2), (c0, c2, c3), ...). Empty: triangles.
    std::vector<int> polygonSizes;

    // An OBJ's o, g and s lines, in file order, each before the face it preceded.
    std::vector<GroupLine> groupLines;

    // Per vertex of the input as the file numbers them (a scene's vertices as Assimp splits
    // them, pieces in order): the mesh vertex it became, -1 when it was dropped. Empty: the
    // mesh's vertices are the file's, in its order (OBJ, OFF, PLY).
    std::vector<int> sourceVertices;

    bool hasTexcoords() const { return cornerTexcoords.rows() > 0; }
    bool hasNormals() const { return cornerNormals.rows() > 0; }
    bool hasMaterials() const { return !triangleMaterials.empty(); }
    bool hasPolygons() const { return !polygonSizes.empty(); }
    bool empty() const {
        return !hasTexcoords() && !hasNormals() && !hasMaterials() && materialLibraries.empty() && !hasPolygons() &&
               sourceVertices.empty() && groupLines.empty();
    }
    bool operator==(const Surface& o) const;
    bool operator!=(const Surface& o) const { return !(*this == o); }
};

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
    Surface surface;                       // what the input says about frame 0's surface (core/surface.h)

    int frameCount() const { return static_cast<int>(frames.size()); }
    int vertexCount() const { return frames.empty() ? 0 : static_cast<int>(frames[0].rows()); }
    int triangleCount() const { return static_cast<int>(faces.rows()); }
    TriangleMesh referenceMesh() const { return {frames.at(0), faces}; }
};

}  // namespace sdg
