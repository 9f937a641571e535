// As-rigid-as-possible deformation (see the header).
#include "sparsedg/geometry/arap.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/cell_rotations.h"
#include "sparsedg/geometry/cotangent_laplacian.h"

namespace sdg {

namespace {

using Neighbour = CotangentNeighbour;

int findRoot(std::vector<int>& parent, int v) {
    while (parent[static_cast<size_t>(v)] != v) {
        parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
        v = parent[static_cast<size_t>(v)];
    }
    return v;
}

}  // namespace

struct ArapDeformer::Impl {
    Positions rest;
    std::vector<int> handles, pinned;
    CotangentLaplacian laplacian;  // the clamped cotangent weights at rest: per vertex, ascending, > 0
    std::vector<int> freeIndex;                      // per vertex: row in the free system, -1 when held
    std::vector<int> freeVertices;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;

    // The best rotation of each cell for positions x (column-vector convention: R (p_i - p_j)).
    std::vector<Eigen::Matrix3d> rotations(const Positions& x) const { return cellRotations(laplacian, rest, x); }

    double energyWith(const Positions& x, const std::vector<Eigen::Matrix3d>& R) const {
        double e = 0;
        for (size_t i = 0; i < laplacian.neighbours.size(); ++i)
            for (const Neighbour& n : laplacian.neighbours[i]) {
                const Eigen::Vector3d pe = (rest.row(static_cast<Eigen::Index>(i)) - rest.row(n.vertex)).transpose();
                const Eigen::Vector3d xe = (x.row(static_cast<Eigen::Index>(i)) - x.row(n.vertex)).transpose();
                e += n.weight * (xe - R[i] * pe).squaredNorm();
            }
        return e;
    }

    // The free vertices' positions minimising E for rotations R, the held ones as in x.
    void globalStep(Positions& x, const std::vector<Eigen::Matrix3d>& R) const {
        const Eigen::Index n = static_cast<Eigen::Index>(freeVertices.size());
        if (n == 0) return;
        Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
        for (Eigen::Index r = 0; r < n; ++r) {
            const int i = freeVertices[static_cast<size_t>(r)];
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (const Neighbour& nb : laplacian.neighbours[static_cast<size_t>(i)]) {
                const Eigen::Vector3d pe = (rest.row(i) - rest.row(nb.vertex)).transpose();
                sum += 0.5 * nb.weight * (R[static_cast<size_t>(i)] + R[static_cast<size_t>(nb.vertex)]) * pe;
                if (freeIndex[static_cast<size_t>(nb.vertex)] < 0) sum += nb.weight * x.row(nb.vertex).transpose();
            }
            b.row(r) = sum.transpose();
        }
        const Eigen::MatrixXd solved = solver.solve(b);
        for (Eigen::Index r = 0; r < n; ++r) x.row(freeVertices[static_cast<size_t>(r)]) = solved.row(r);
    }
};

ArapDeformer::ArapDeformer(const Positions& rest, const Triangles& faces, std::vector<int> handles)
    : impl_(std::make_unique<Impl>()) {
    const int V = static_cast<int>(rest.rows());
    if (V == 0) throw ParameterError("ARAP: the mesh has no vertices");
    if (!rest.allFinite()) throw InputError("ARAP: the rest positions are not all finite");
    if (handles.empty()) throw ParameterError("ARAP: at least one handle is needed");
    std::vector<char> isHandle(static_cast<size_t>(V), 0);
    for (int h : handles) {
        if (h < 0 || h >= V) throw ParameterError("ARAP: handle vertex " + std::to_string(h) + " is out of range (0.." + std::to_string(V - 1) + ")");
        if (isHandle[static_cast<size_t>(h)]) throw ParameterError("ARAP: vertex " + std::to_string(h) + " is a handle twice");
        isHandle[static_cast<size_t>(h)] = 1;
    }
    Impl& m = *impl_;
    m.rest = rest;
    m.handles = std::move(handles);

    for (Eigen::Index t = 0; t < faces.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int v = faces(t, k);
            if (v < 0 || v >= V) throw ParameterError("ARAP: triangle " + std::to_string(t) + " has vertex " + std::to_string(v) + ", out of range");
        }
    // The clamped cotangent weights (geometry/cotangent_laplacian.h).
    m.laplacian = clampedCotangentLaplacian(rest, faces);

    // Parts by weighted edges; one pin for each part without a handle.
    std::vector<int> parent(static_cast<size_t>(V));
    std::iota(parent.begin(), parent.end(), 0);
    for (int i = 0; i < V; ++i)
        for (const Neighbour& n : m.laplacian.neighbours[static_cast<size_t>(i)]) {
            const int a = findRoot(parent, i), b = findRoot(parent, n.vertex);
            if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);  // the root is the part's lowest vertex
        }
    std::vector<char> partHeld(static_cast<size_t>(V), 0);
    for (int h : m.handles) partHeld[static_cast<size_t>(findRoot(parent, h))] = 1;
    std::vector<char> held = isHandle;
    for (int i = 0; i < V; ++i)
        if (findRoot(parent, i) == i && !partHeld[static_cast<size_t>(i)]) {
            m.pinned.push_back(i);
            held[static_cast<size_t>(i)] = 1;
        }

    m.freeIndex.assign(static_cast<size_t>(V), -1);
    for (int i = 0; i < V; ++i)
        if (!held[static_cast<size_t>(i)]) {
            m.freeIndex[static_cast<size_t>(i)] = static_cast<int>(m.freeVertices.size());
            m.freeVertices.push_back(i);
        }
    const Eigen::Index n = static_cast<Eigen::Index>(m.freeVertices.size());
    if (n == 0) return;
    std::vector<Eigen::Triplet<double>> entries;
    for (Eigen::Index r = 0; r < n; ++r) {
        const int i = m.freeVertices[static_cast<size_t>(r)];
        double diagonal = 0;
        for (const Neighbour& nb : m.laplacian.neighbours[static_cast<size_t>(i)]) {
            diagonal += nb.weight;
            const int c = m.freeIndex[static_cast<size_t>(nb.vertex)];
            if (c >= 0) entries.emplace_back(static_cast<int>(r), c, -nb.weight);
        }
        entries.emplace_back(static_cast<int>(r), static_cast<int>(r), diagonal);
    }
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    m.solver.compute(L);
    if (m.solver.info() != Eigen::Success) throw InputError("ARAP: the constrained system could not be factored");
}

ArapDeformer::~ArapDeformer() = default;
ArapDeformer::ArapDeformer(ArapDeformer&&) noexcept = default;
ArapDeformer& ArapDeformer::operator=(ArapDeformer&&) noexcept = default;

Positions ArapDeformer::deform(const Positions& handleTargets, int iterations, const Positions* start,
                               std::vector<double>* energies) const {
    const Impl& m = *impl_;
    if (handleTargets.rows() != static_cast<Eigen::Index>(m.handles.size()))
        throw ParameterError("ARAP: " + std::to_string(handleTargets.rows()) + " targets for " + std::to_string(m.handles.size()) + " handles");
    if (!handleTargets.allFinite()) throw InputError("ARAP: the handle targets are not all finite");
    if (iterations < 0) throw ParameterError("ARAP: the iteration count must be >= 0");
    if (start && start->rows() != m.rest.rows()) throw ParameterError("ARAP: the start has the wrong vertex count");
    if (start && !start->allFinite()) throw InputError("ARAP: the start positions are not all finite");
    Positions x = start ? *start : m.rest;
    for (size_t h = 0; h < m.handles.size(); ++h) x.row(m.handles[h]) = handleTargets.row(static_cast<Eigen::Index>(h));
    if (energies) {
        energies->clear();
        energies->push_back(energy(x));
    }
    for (int it = 0; it < iterations; ++it) {
        m.globalStep(x, m.rotations(x));
        if (energies) energies->push_back(energy(x));
    }
    return x;
}

double ArapDeformer::energy(const Positions& x) const {
    if (x.rows() != impl_->rest.rows()) throw ParameterError("ARAP: the positions have the wrong vertex count");
    return impl_->energyWith(x, impl_->rotations(x));
}

const std::vector<int>& ArapDeformer::handles() const { return impl_->handles; }
const std::vector<int>& ArapDeformer::pinned() const { return impl_->pinned; }

double ArapDeformer::weight(int i, int j) const {
    const Impl& m = *impl_;
    if (i < 0 || i >= static_cast<int>(m.laplacian.neighbours.size())) return 0;
    for (const Neighbour& n : m.laplacian.neighbours[static_cast<size_t>(i)])
        if (n.vertex == j) return n.weight;
    return 0;
}

}  // namespace sdg
