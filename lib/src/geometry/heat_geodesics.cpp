// Heat method geodesics (docs/method.md section 6): factor once, then three back-substitutions per
// source (Neumann heat, Dirichlet heat on open meshes, Poisson).
#include "sparsedg/geometry/heat_geodesics.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/mesh_validation.h"

namespace sdg {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
// LLT (not LDLT): it fails loudly if a matrix is not positive definite. AMD keeps fill-in low.
using Cholesky = Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;


// Everything that does not depend on the source: geometry per face and the three factorizations.
class HeatSolver {
public:
    HeatSolver(const Positions& vertices, const Triangles& faces, const HeatGeodesicsOptions& options)
        : options_(options), faces_(faces), vertexCount_(static_cast<int>(vertices.rows())) {
        const int V = vertexCount_, F = static_cast<int>(faces.rows());
        if (F == 0) throw ParameterError("heat geodesics: the mesh has no triangles");
        for (int f = 0; f < F; ++f)
            for (int k = 0; k < 3; ++k)
                if (faces(f, k) < 0 || faces(f, k) >= V)
                    throw ParameterError("heat geodesics: face " + std::to_string(f) + " refers to vertex " +
                                         std::to_string(faces(f, k)) + ", mesh has " + std::to_string(V));

        component_ = vertexComponents(faces, V);  // ids in order of each component's first vertex
        const int componentCount = V == 0 ? 0 : *std::max_element(component_.begin(), component_.end()) + 1;
        pinned_.assign(static_cast<size_t>(componentCount), -1);
        for (int v = 0; v < V; ++v)
            if (pinned_[component_[v]] < 0) pinned_[component_[v]] = v;

        // Per-face gradient basis, divergence weights, cotan Laplacian and lumped mass.
        gradient_.resize(static_cast<size_t>(F));
        divergence_.resize(static_cast<size_t>(F));
        Eigen::VectorXd mass = Eigen::VectorXd::Zero(V);
        std::vector<Eigen::Triplet<double>> laplacian;
        laplacian.reserve(static_cast<size_t>(12) * F);
        double edgeSum = 0;
        for (int f = 0; f < F; ++f) {
            const Eigen::Vector3d p[3] = {vertices.row(faces(f, 0)).transpose(), vertices.row(faces(f, 1)).transpose(),
                                          vertices.row(faces(f, 2)).transpose()};
            const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
            const double doubleArea = normal.norm();
            edgeSum += (p[1] - p[0]).norm() + (p[2] - p[1]).norm() + (p[0] - p[2]).norm();
            // Zero-area faces are rejected by validation; here they simply contribute nothing.
            if (!(doubleArea > 0)) {
                for (int k = 0; k < 3; ++k) gradient_[f][k].setZero(), divergence_[f][k].setZero();
                continue;
            }
            const Eigen::Vector3d n = normal / doubleArea;
            double cot[3];
            for (int k = 0; k < 3; ++k) {
                const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
                cot[k] = a.dot(b) / a.cross(b).norm();
            }
            for (int k = 0; k < 3; ++k) {
                const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
                // Edge opposite corner k, counter-clockwise: grad u = sum_k u_k (n x e_k) / 2A.
                gradient_[f][k] = n.cross(p[k2] - p[k1]) / doubleArea;
                // Integrated divergence at corner k: 1/2 [cot(angle at k2) e1 + cot(angle at k1) e2].
                divergence_[f][k] = 0.5 * (cot[k2] * (p[k1] - p[k]) + cot[k1] * (p[k2] - p[k]));
                const int i = faces(f, k1), j = faces(f, k2);
                const double w = 0.5 * cot[k];
                laplacian.emplace_back(i, j, w);
                laplacian.emplace_back(j, i, w);
                laplacian.emplace_back(i, i, -w);
                laplacian.emplace_back(j, j, -w);
                mass[faces(f, k)] += doubleArea / 6.0;
            }
        }
        SparseMatrix L(V, V);
        L.setFromTriplets(laplacian.begin(), laplacian.end());
        laplacian = {};

        // Unique edges: boundary vertices and the mean edge length.
        std::vector<std::uint64_t> edges;
        edges.reserve(static_cast<size_t>(3) * F);
        for (int f = 0; f < F; ++f)
            for (int k = 0; k < 3; ++k) {
                const auto [a, b] = std::minmax(faces(f, k), faces(f, (k + 1) % 3));
                edges.push_back(static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b));
            }
        std::sort(edges.begin(), edges.end());
        boundary_.assign(static_cast<size_t>(V), 0);
        double uniqueSum = 0;
        size_t uniqueCount = 0;
        for (size_t e = 0; e < edges.size();) {
            size_t end = e;
            while (end < edges.size() && edges[end] == edges[e]) ++end;
            const int a = static_cast<int>(edges[e] >> 32), b = static_cast<int>(edges[e] & 0xffffffffu);
            uniqueSum += (vertices.row(a) - vertices.row(b)).norm();
            ++uniqueCount;
            if (end - e == 1) hasBoundary_ = true, boundary_[a] = boundary_[b] = 1;
            e = end;
        }
        // Compat: the reference averages the three edges of every face (interior edges twice).
        const double h = options.compat ? (F > 0 ? edgeSum / (3.0 * F) : 0.0)
                                        : (uniqueCount > 0 ? uniqueSum / static_cast<double>(uniqueCount) : 0.0);
        const double t = options.timeFactor * h * h;
        if (!(t > 0) || !std::isfinite(t))
            throw ParameterError("heat geodesics: heat time must be positive (time factor " +
                                 std::to_string(options.timeFactor) + ", mean edge length " + std::to_string(h) + ")");
        useDirichlet_ = hasBoundary_ && options.averageBoundaryConditions && !options.compat;

        // Rows/columns of constrained vertices become identity rows: same size, no index maps,
        // and the right-hand side carries the constraint value (0).
        auto assemble = [&](double diagonalMass, double laplacianScale, const std::vector<char>& fixed) {
            std::vector<Eigen::Triplet<double>> triplets;
            triplets.reserve(static_cast<size_t>(L.nonZeros()) + V);
            for (int c = 0; c < L.outerSize(); ++c)
                for (SparseMatrix::InnerIterator it(L, c); it; ++it)
                    if (!fixed[it.row()] && !fixed[it.col()])
                        triplets.emplace_back(it.row(), it.col(), laplacianScale * it.value());
            for (int v = 0; v < V; ++v) {
                // Unreferenced vertices have no mass and no Laplacian row: keep them regular.
                if (fixed[v] || mass[v] == 0) triplets.emplace_back(v, v, 1.0);
                else if (diagonalMass != 0) triplets.emplace_back(v, v, diagonalMass * mass[v]);
            }
            SparseMatrix A(V, V);
            A.setFromTriplets(triplets.begin(), triplets.end());
            return A;
        };
        auto factor = [&](Cholesky& solver, const SparseMatrix& A, const char* what) {
            solver.compute(A);
            if (solver.info() != Eigen::Success)
                throw Error(std::string("heat geodesics: the ") + what +
                            " matrix is not positive definite (degenerate mesh?)");
        };
        const std::vector<char> none(static_cast<size_t>(V), 0);
        factor(heatNeumann_, assemble(1.0, -t, none), "heat");
        if (useDirichlet_) factor(heatDirichlet_, assemble(1.0, -t, boundary_), "Dirichlet heat");
        std::vector<char> pinned(static_cast<size_t>(V), 0);
        for (int v : pinned_) pinned[v] = 1;
        factor(poisson_, assemble(0.0, -1.0, pinned), "Poisson");
    }

    int vertexCount() const { return vertexCount_; }

    Eigen::VectorXd distances(int source) const {
        const int V = vertexCount_;
        if (source < 0 || source >= V)
            throw ParameterError("heat geodesics: source vertex " + std::to_string(source) + " is out of range [0, " +
                                 std::to_string(V) + ")");
        Eigen::VectorXd delta = Eigen::VectorXd::Zero(V);
        delta[source] = 1.0;
        Eigen::VectorXd u = heatNeumann_.solve(delta);
        if (useDirichlet_ && !boundary_[source]) {
            u += heatDirichlet_.solve(delta);  // delta is 0 on the boundary: u = 0 there
            u *= 0.5;
        }
        // A source on the boundary has the Dirichlet solution 0: the mean is u_N / 2, same field.

        Eigen::VectorXd divergence = Eigen::VectorXd::Zero(V);
        for (int f = 0; f < faces_.rows(); ++f) {
            const int a = faces_(f, 0), b = faces_(f, 1), c = faces_(f, 2);
            const auto& g = gradient_[f];
            const Eigen::Vector3d grad = u[a] * g[0] + u[b] * g[1] + u[c] * g[2];
            // Scale by the largest component first: u far from the source can be subnormal.
            const double scale = grad.cwiseAbs().maxCoeff();
            if (!(scale > 0) || !std::isfinite(scale)) continue;
            const Eigen::Vector3d scaled = grad / scale;
            const Eigen::Vector3d X = -scaled / scaled.norm();
            const auto& d = divergence_[f];
            divergence[a] += d[0].dot(X);
            divergence[b] += d[1].dot(X);
            divergence[c] += d[2].dot(X);
        }
        // L phi = div  <=>  (-L) phi = -div, with phi = 0 at one pinned vertex per component.
        divergence = -divergence;
        for (int v : pinned_) divergence[v] = 0;
        Eigen::VectorXd phi = poisson_.solve(divergence);

        const int own = component_[source];
        double shift = phi[source];
        if (options_.compat) {
            shift = std::numeric_limits<double>::infinity();
            for (int v = 0; v < V; ++v)
                if (component_[v] == own) shift = std::min(shift, phi[v]);
        }
        for (int v = 0; v < V; ++v)
            phi[v] = component_[v] == own ? phi[v] - shift : std::numeric_limits<double>::infinity();
        return phi;
    }

private:
    HeatGeodesicsOptions options_;
    Triangles faces_;
    int vertexCount_ = 0;
    std::vector<int> component_;   // per vertex
    std::vector<int> pinned_;      // per component: the vertex with phi = 0 in the Poisson solve
    std::vector<char> boundary_;   // per vertex: on a boundary edge
    bool hasBoundary_ = false;
    bool useDirichlet_ = false;
    std::vector<std::array<Eigen::Vector3d, 3>> gradient_;    // per face and corner
    std::vector<std::array<Eigen::Vector3d, 3>> divergence_;  // per face and corner
    Cholesky heatNeumann_, heatDirichlet_, poisson_;
};

// Per-source results behind a mutex. unordered_map nodes are stable, so returned references
// stay valid while other sources are inserted. Computing happens outside the lock.
class DistanceCache {
public:
    template <class Compute>
    const Eigen::VectorXd& get(int key, Compute&& compute) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = values_.find(key);
            if (it != values_.end()) return it->second;
        }
        Eigen::VectorXd value = compute();
        std::lock_guard<std::mutex> lock(mutex_);
        return values_.emplace(key, std::move(value)).first->second;  // keeps a concurrent twin
    }

private:
    std::mutex mutex_;
    std::unordered_map<int, Eigen::VectorXd> values_;
};

// The paper's split: triangle i = (a, b, c) becomes (a, b, g), (b, c, g), (c, a, g), g = V + i.
std::pair<Positions, Triangles> splitAtCentroids(const Positions& vertices, const Triangles& faces) {
    const int V = static_cast<int>(vertices.rows()), F = static_cast<int>(faces.rows());
    for (int f = 0; f < F; ++f)
        for (int k = 0; k < 3; ++k)
            if (faces(f, k) < 0 || faces(f, k) >= V)
                throw ParameterError("triangle geodesics: face " + std::to_string(f) + " refers to vertex " +
                                     std::to_string(faces(f, k)) + ", mesh has " + std::to_string(V));
    Positions split(V + F, 3);
    split.topRows(V) = vertices;
    Triangles splitFaces(3 * F, 3);
    for (int f = 0; f < F; ++f) {
        const int a = faces(f, 0), b = faces(f, 1), c = faces(f, 2), g = V + f;
        split.row(g) = (vertices.row(a) + vertices.row(b) + vertices.row(c)) / 3.0;
        splitFaces.row(3 * f) << a, b, g;
        splitFaces.row(3 * f + 1) << b, c, g;
        splitFaces.row(3 * f + 2) << c, a, g;
    }
    return {std::move(split), std::move(splitFaces)};
}

}  // namespace

struct HeatGeodesics::Impl {
    HeatSolver solver;
    DistanceCache cache;
    Impl(const Positions& v, const Triangles& f, const HeatGeodesicsOptions& o) : solver(v, f, o) {}
};

HeatGeodesics::HeatGeodesics(const Positions& vertices, const Triangles& faces, const HeatGeodesicsOptions& options)
    : impl_(std::make_unique<Impl>(vertices, faces, options)) {}
HeatGeodesics::~HeatGeodesics() = default;
HeatGeodesics::HeatGeodesics(HeatGeodesics&&) noexcept = default;
HeatGeodesics& HeatGeodesics::operator=(HeatGeodesics&&) noexcept = default;

const Eigen::VectorXd& HeatGeodesics::distancesFrom(int source) const {
    // An out-of-range source is never cached; distances() throws the ParameterError.
    return impl_->cache.get(source, [&] { return impl_->solver.distances(source); });
}

int HeatGeodesics::vertexCount() const { return impl_->solver.vertexCount(); }

struct TriangleGeodesics::Impl {
    int vertexCount, triangleCount;
    HeatSolver solver;
    DistanceCache cache;
    Impl(const Positions& v, const Triangles& f, const HeatGeodesicsOptions& o)
        : vertexCount(static_cast<int>(v.rows())), triangleCount(static_cast<int>(f.rows())),
          solver([&] {
              auto [splitVertices, splitFaces] = splitAtCentroids(v, f);
              return HeatSolver(splitVertices, splitFaces, o);
          }()) {}
};

TriangleGeodesics::TriangleGeodesics(const Positions& vertices, const Triangles& faces,
                                     const HeatGeodesicsOptions& options)
    : impl_(std::make_unique<Impl>(vertices, faces, options)) {}
TriangleGeodesics::~TriangleGeodesics() = default;
TriangleGeodesics::TriangleGeodesics(TriangleGeodesics&&) noexcept = default;
TriangleGeodesics& TriangleGeodesics::operator=(TriangleGeodesics&&) noexcept = default;

const Eigen::VectorXd& TriangleGeodesics::distancesFrom(int source) const {
    if (source < 0 || source >= impl_->triangleCount)
        throw ParameterError("triangle geodesics: source triangle " + std::to_string(source) +
                             " is out of range [0, " + std::to_string(impl_->triangleCount) + ")");
    // Only the centroid entries are kept: the split mesh's full vectors would double the memory.
    return impl_->cache.get(source, [&] {
        return Eigen::VectorXd(impl_->solver.distances(impl_->vertexCount + source).tail(impl_->triangleCount));
    });
}

int TriangleGeodesics::triangleCount() const { return impl_->triangleCount; }

}  // namespace sdg
