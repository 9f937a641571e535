// A displacement carried over a region of the surface (see the header).
#include "sparsedg/geometry/region_carry.h"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

struct RegionCarry::Impl {
    Eigen::Index vertices = 0;
    std::vector<int> points;
    CarryOrder order = CarryOrder::Harmonic;
    std::vector<int> freeVertices;  // the region's vertices that are not points: the unknowns
    // rhs = coupling * values: how the points' values drive the free vertices (F x P).
    Eigen::SparseMatrix<double> coupling;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    // BoundedBiharmonic: each point's biharmonic coordinate at the free vertices (F x P), the
    // field that is 1 at the point and 0 at the other points and outside the region.
    Eigen::MatrixXd coordinates;
    // Biharmonic orders: A^T (F x rows) with A = M^-1/2 L over the rows that touch a free vertex,
    // and each row's vertex and scale 1 / sqrt(mass): for fitLaplacian's right-hand side.
    Eigen::SparseMatrix<double> rowsToFree;
    std::vector<int> rowVertices;
    std::vector<double> rowScales;
};

RegionCarry::RegionCarry(const CotangentLaplacian& laplacian, const std::vector<char>& inRegion, std::vector<int> points,
                         CarryOrder order)
    : impl_(std::make_unique<Impl>()) {
    const auto& neighbours = laplacian.neighbours;
    const int V = static_cast<int>(neighbours.size());
    if (static_cast<int>(inRegion.size()) != V || laplacian.mass.size() != V)
        throw ParameterError("the carry's region has " + std::to_string(inRegion.size()) + " vertices, the mesh " + std::to_string(V));
    Impl& m = *impl_;
    m.vertices = V;
    m.order = order;
    // Per vertex: its unknown's index (>= 0), its point's (-2 - p), or -1 when held at 0.
    std::vector<int> index(static_cast<size_t>(V), -1);
    for (size_t p = 0; p < points.size(); ++p) {
        const int v = points[p];
        if (v < 0 || v >= V) throw ParameterError("the carry's point " + std::to_string(v) + " is out of range (0.." + std::to_string(V - 1) + ")");
        if (!inRegion[static_cast<size_t>(v)]) throw ParameterError("the carry's point " + std::to_string(v) + " is outside its region");
        if (index[static_cast<size_t>(v)] != -1) throw ParameterError("the carry's point " + std::to_string(v) + " is given twice");
        index[static_cast<size_t>(v)] = -2 - static_cast<int>(p);
    }
    for (int v = 0; v < V; ++v)
        if (inRegion[static_cast<size_t>(v)] && index[static_cast<size_t>(v)] == -1) {
            index[static_cast<size_t>(v)] = static_cast<int>(m.freeVertices.size());
            m.freeVertices.push_back(v);
        }
    m.points = std::move(points);
    const int F = static_cast<int>(m.freeVertices.size()), P = static_cast<int>(m.points.size());
    if (F == 0) return;

    // The Laplacian's rows: L_kk = sum_j w_kj, L_kj = -w_kj; `rows` gets the free and point columns.
    using Triplets = std::vector<Eigen::Triplet<double>>;
    auto lapRow = [&](int k, double scale, int row, Triplets& free, Triplets& fixed) {
        double diagonal = 0;
        for (const CotangentNeighbour& n : neighbours[static_cast<size_t>(k)]) {
            diagonal += n.weight;
            const int j = index[static_cast<size_t>(n.vertex)];
            if (j >= 0) free.emplace_back(row, j, -scale * n.weight);
            else if (j <= -2) fixed.emplace_back(row, -2 - j, -scale * n.weight);
        }
        const int j = index[static_cast<size_t>(k)];
        if (j >= 0) free.emplace_back(row, j, scale * diagonal);
        else if (j <= -2) fixed.emplace_back(row, -2 - j, scale * diagonal);
    };
    Eigen::SparseMatrix<double> system(F, F);
    Triplets free, fixed;
    if (order == CarryOrder::Harmonic) {
        // L_FF u_F = -L_FP values.
        for (int r = 0; r < F; ++r) lapRow(m.freeVertices[static_cast<size_t>(r)], 1.0, r, free, fixed);
        system.setFromTriplets(free.begin(), free.end());
        m.coupling.resize(F, P);
        m.coupling.setFromTriplets(fixed.begin(), fixed.end());
        m.coupling *= -1.0;
    } else {
        // Q = L M^-1 L = A^T A with A = M^-1/2 L over the rows that touch a free vertex (the free
        // vertices and their neighbours): Q_FF u_F = -Q_FP values.
        std::vector<char> touches(static_cast<size_t>(V), 0);
        for (const int v : m.freeVertices) {
            touches[static_cast<size_t>(v)] = 1;
            for (const CotangentNeighbour& n : neighbours[static_cast<size_t>(v)]) touches[static_cast<size_t>(n.vertex)] = 1;
        }
        double meanMass = laplacian.mass.sum() / std::max(1, V);
        if (!(meanMass > 0)) meanMass = 1;
        int rows = 0;
        for (int k = 0; k < V; ++k)
            if (touches[static_cast<size_t>(k)]) {
                const double mass = laplacian.mass(k) > 0 ? laplacian.mass(k) : meanMass;
                m.rowVertices.push_back(k);
                m.rowScales.push_back(1.0 / std::sqrt(mass));
                lapRow(k, m.rowScales.back(), rows++, free, fixed);
            }
        Eigen::SparseMatrix<double> a(rows, F), b(rows, P);
        a.setFromTriplets(free.begin(), free.end());
        b.setFromTriplets(fixed.begin(), fixed.end());
        const Eigen::SparseMatrix<double> at = a.transpose();
        system = at * a;
        m.coupling = -(at * b);
        m.rowsToFree = at;
    }
    // A tiny screening keeps a free part without weights solvable (its field is then 0); it only
    // shrinks the field, so the maximum principle stays.
    double trace = 0;
    for (int r = 0; r < F; ++r) trace += system.coeff(r, r);
    const double ridge = 1e-14 * (trace > 0 ? trace / F : 1.0);
    for (int r = 0; r < F; ++r) system.coeffRef(r, r) += ridge;
    m.solver.compute(system);
    if (m.solver.info() != Eigen::Success) throw InputError("the carry's system over the region could not be factored");
    if (order == CarryOrder::BoundedBiharmonic && P > 0) m.coordinates = m.solver.solve(Eigen::MatrixXd(m.coupling));
}

RegionCarry::~RegionCarry() = default;
RegionCarry::RegionCarry(RegionCarry&&) noexcept = default;
RegionCarry& RegionCarry::operator=(RegionCarry&&) noexcept = default;

Positions RegionCarry::carry(const Positions& values) const {
    const Impl& m = *impl_;
    if (values.rows() != static_cast<Eigen::Index>(m.points.size()) || values.cols() != 3)
        throw ParameterError("the carry has " + std::to_string(m.points.size()) + " points but " + std::to_string(values.rows()) + " values");
    Positions out = Positions::Zero(m.vertices, 3);
    for (size_t p = 0; p < m.points.size(); ++p) out.row(m.points[p]) = values.row(static_cast<Eigen::Index>(p));
    if (m.freeVertices.empty() || m.points.empty()) return out;
    if (m.order == CarryOrder::BoundedBiharmonic) {
        // Coefficients >= 0 that sum to at most 1: the coordinates' small negative lobes cut
        // off, and where they sum past 1 (an overshoot) scaled back to 1.
        for (size_t r = 0; r < m.freeVertices.size(); ++r) {
            Eigen::RowVectorXd w = m.coordinates.row(static_cast<Eigen::Index>(r)).cwiseMax(0.0);
            const double sum = w.sum();
            if (sum > 1) w /= sum;
            out.row(m.freeVertices[r]) = w * values;
        }
        return out;
    }
    const Eigen::MatrixXd rhs = m.coupling * values;
    const Eigen::MatrixXd solved = m.solver.solve(rhs);
    for (size_t r = 0; r < m.freeVertices.size(); ++r) out.row(m.freeVertices[r]) = solved.row(static_cast<Eigen::Index>(r));
    return out;
}

Positions RegionCarry::fitLaplacian(const Positions& target, const Positions& values) const {
    const Impl& m = *impl_;
    if (m.order == CarryOrder::Harmonic) throw ParameterError("a harmonic carry has no Laplacian to fit (biharmonic orders only)");
    if (values.rows() != static_cast<Eigen::Index>(m.points.size()) || values.cols() != 3)
        throw ParameterError("the carry has " + std::to_string(m.points.size()) + " points but " + std::to_string(values.rows()) + " values");
    if (target.rows() != m.vertices || target.cols() != 3)
        throw ParameterError("a Laplacian target of " + std::to_string(target.rows()) + " rows for a mesh of " + std::to_string(m.vertices) +
                             " vertices");
    Positions out = Positions::Zero(m.vertices, 3);
    for (size_t p = 0; p < m.points.size(); ++p) out.row(m.points[p]) = values.row(static_cast<Eigen::Index>(p));
    if (m.freeVertices.empty()) return out;
    // min |M^-1/2 (L u - target)|^2 over the free vertices: A^T A u_F = A^T M^-1/2 target + coupling values.
    Eigen::MatrixXd scaled(static_cast<Eigen::Index>(m.rowVertices.size()), 3);
    for (size_t r = 0; r < m.rowVertices.size(); ++r) scaled.row(static_cast<Eigen::Index>(r)) = m.rowScales[r] * target.row(m.rowVertices[r]);
    Eigen::MatrixXd rhs = m.rowsToFree * scaled;
    if (!m.points.empty()) rhs += m.coupling * values;
    const Eigen::MatrixXd solved = m.solver.solve(rhs);
    for (size_t r = 0; r < m.freeVertices.size(); ++r) out.row(m.freeVertices[r]) = solved.row(static_cast<Eigen::Index>(r));
    return out;
}

const std::vector<int>& RegionCarry::points() const { return impl_->points; }
CarryOrder RegionCarry::order() const { return impl_->order; }

}  // namespace sdg
