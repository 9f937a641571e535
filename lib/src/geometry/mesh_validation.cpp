#include "sparsedg/geometry/mesh_validation.h"

#include <Eigen/Geometry>
#include <OpenMesh/Core/Mesh/TriConnectivity.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/triangle_quality.h"

namespace sdg {

namespace {

// Connectivity only (the part of TriMesh_ArrayKernelT that add_face uses): positions are not
// needed to judge manifoldness, and OpenMesh's point property trips -Wmaybe-uninitialized.
using OMesh = OpenMesh::TriConnectivity;

std::string faceText(const Triangles& faces, Eigen::Index f) {
    return "face " + std::to_string(f) + " (" + std::to_string(faces(f, 0)) + " " + std::to_string(faces(f, 1)) + " " +
           std::to_string(faces(f, 2)) + ")";
}

// OpenMesh prints "complex edge" to omerr on add_face failures; we report them ourselves.
class QuietOpenMesh {
public:
    QuietOpenMesh() : wasEnabled_(::omerr().is_enabled()) { ::omerr().disable(); }
    ~QuietOpenMesh() {
        if (wasEnabled_) ::omerr().enable();
    }
    QuietOpenMesh(const QuietOpenMesh&) = delete;
    QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

private:
    bool wasEnabled_;
};

// Why OpenMesh refused face f, given the faces added before it (for the error message only).
std::string nonManifoldReason(const Triangles& faces, Eigen::Index f) {
    for (int k = 0; k < 3; ++k) {
        const int a = faces(f, k), b = faces(f, (k + 1) % 3);
        int undirected = 0, sameDirection = 0;
        for (Eigen::Index g = 0; g < f; ++g)
            for (int j = 0; j < 3; ++j) {
                const int c = faces(g, j), d = faces(g, (j + 1) % 3);
                if (c == a && d == b) ++sameDirection, ++undirected;
                else if (c == b && d == a) ++undirected;
            }
        const std::string edge = "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
        if (undirected >= 2) return edge + " would be shared by more than two faces";
        if (sameDirection > 0) return edge + " is used in the same direction by another face (duplicate face or flipped orientation)";
    }
    return "a vertex would become non-manifold (faces meeting only at a vertex in a way that cannot be oriented)";
}

}  // namespace

void validateReferenceMesh(const TriangleMesh& mesh, const std::string& name) {
    const Positions& v = mesh.vertices;
    const Triangles& faces = mesh.faces;
    const Eigen::Index nv = v.rows();
    if (nv == 0) throw InputError(name, 0, "the mesh has no vertices");
    if (faces.rows() == 0) throw InputError(name, 0, "the mesh has no triangles");
    for (Eigen::Index i = 0; i < nv; ++i)
        if (!v.row(i).allFinite()) throw InputError(name, 0, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");

    std::vector<char> used(static_cast<size_t>(nv), 0);
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int idx = faces(f, k);
            if (idx < 0 || idx >= nv)
                throw InputError(name, 0, faceText(faces, f) + ": vertex index " + std::to_string(idx) + " out of range (" +
                                              std::to_string(nv) + " vertices)");
            used[static_cast<size_t>(idx)] = 1;
        }
        if (faces(f, 0) == faces(f, 1) || faces(f, 1) == faces(f, 2) || faces(f, 0) == faces(f, 2))
            throw InputError(name, 0, faceText(faces, f) + " repeats a vertex");
    }

    // Zero-area test relative to the mean, so it does not depend on the mesh's units.
    const Eigen::VectorXd area = triangleAreas(v, faces);
    double total = 0.0;
    for (Eigen::Index f = 0; f < faces.rows(); ++f) total += area(f);
    const double mean = total / static_cast<double>(faces.rows());
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        if (!(area(f) >= 1e-12 * mean) || mean == 0.0)
            throw InputError(name, 0, faceText(faces, f) + " has zero area (" + std::to_string(area(f)) +
                                          ", mean triangle area " + std::to_string(mean) + ")");

    for (Eigen::Index i = 0; i < nv; ++i)
        if (!used[static_cast<size_t>(i)])
            throw InputError(name, 0, "vertex " + std::to_string(i) + " is not used by any triangle (unreferenced vertex)");

    // OpenMesh is the judge of manifoldness: whatever it cannot build, later stages cannot use.
    OMesh om;
    std::vector<OMesh::VertexHandle> handles(static_cast<size_t>(nv));
    for (Eigen::Index i = 0; i < nv; ++i) handles[static_cast<size_t>(i)] = om.new_vertex();
    QuietOpenMesh quiet;
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
        OMesh::FaceHandle h = om.add_face(handles[static_cast<size_t>(faces(f, 0))], handles[static_cast<size_t>(faces(f, 1))],
                                          handles[static_cast<size_t>(faces(f, 2))]);
        if (!h.is_valid())
            throw InputError(name, 0, "non-manifold input at " + faceText(faces, f) + ": " + nonManifoldReason(faces, f));
    }
}

std::vector<int> vertexComponents(const Triangles& faces, int vertexCount, int* count) {
    std::vector<int> parent(static_cast<size_t>(std::max(vertexCount, 0)));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];  // path halving
        return x;
    };
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = faces(f, k), b = faces(f, (k + 1) % 3);
            if (a < 0 || a >= vertexCount || b < 0 || b >= vertexCount)
                throw InputError("face " + std::to_string(f) + ": vertex index out of range (" + std::to_string(vertexCount) + " vertices)");
            const int ra = find(a), rb = find(b);
            if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
    // Number components in order of their lowest vertex, so ids are deterministic.
    std::vector<int> id(parent.size(), -1);
    int next = 0;
    for (int i = 0; i < vertexCount; ++i) {
        const int r = find(i);
        if (id[r] < 0) id[r] = next++;
        id[i] = id[r];
    }
    if (count) *count = next;
    return id;
}

int boundaryEdgeCount(const Triangles& faces) {
    std::vector<std::pair<int, int>> edges;
    edges.reserve(static_cast<size_t>(faces.rows()) * 3);
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int k = 0; k < 3; ++k) edges.push_back(std::minmax(faces(f, k), faces(f, (k + 1) % 3)));
    std::sort(edges.begin(), edges.end());
    int boundary = 0;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        if (j - i == 1) ++boundary;
        i = j;
    }
    return boundary;
}

}  // namespace sdg
