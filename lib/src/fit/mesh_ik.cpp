// Mesh-based inverse kinematics on a decomposition (see the header).
#include "sparsedg/fit/mesh_ik.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/geometry/rotation_derivatives.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

using Vector9d = Eigen::Matrix<double, 9, 1>;
using Matrix9d = Eigen::Matrix<double, 9, 9>;
// Reductions run over fixed blocks summed in order, so no sum depends on the thread count.
constexpr int kChunk = 512;
// Iterations every candidate start gets before the best one goes on.
constexpr int kTrialIterations = 4;

int chunkCount(int n) { return (n + kChunk - 1) / kChunk; }

Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& v) {
    const double angle = v.norm();
    if (!(angle > 0)) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

// The rotation that takes `from` onto `to` best (Kabsch), identity for fewer than 3 points.
Eigen::Matrix3d rotationOnto(const Positions& from, const Positions& to) {
    if (from.rows() < 3) return Eigen::Matrix3d::Identity();
    return kabsch(from, to).rotation;
}

// rms of `from` after its best rigid motion (a translation for fewer than 3 points) onto `to`.
double rigidRms(const Positions& from, const Positions& to) {
    Positions moved;
    if (from.rows() >= 3) {
        moved = kabsch(from, to).apply(from);
    } else {
        moved = from;
        moved.rowwise() += to.colwise().mean() - from.colwise().mean();
    }
    return std::sqrt((moved - to).squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, to.rows())));
}

}  // namespace

struct MeshIk::Impl {
    const PoseModel& model;
    const Decomposition& d;
    std::unique_ptr<PoseReconstructor> own;  // vertex SPLOCS: the model has none
    const PoseReconstructor* rec = nullptr;
    bool linear = false;  // vertex SPLOCS: J is linear in w
    StretchRepresentation stretch = StretchRepresentation::Linear;
    int V = 0, T = 0, K = 0;
    double totalArea = 0;
    // Per triangle its components' 9 numbers: features c_f^k (deformation gradients) or the
    // gradient of the displacement c^k (vertex SPLOCS, vec column-major).
    std::vector<int> pairStart, pairComponent;
    std::vector<double> pairValue;
    Eigen::VectorXd mean, zero;
    Eigen::MatrixXd precision, restPrecision;  // about the mean / about the rest (second moments)

    Eigen::VectorXd mass;  // lumped vertex areas (a third of each incident triangle's)

    // Handles: z = L^-1 e_h (one column each); the carry's basis (z itself for the harmonic
    // carry, L^-1 M (z + a) for the biharmonic one), its constraint system's inverse and the
    // carry's energy matrix S (d^T Q d = d_h^T S d_h); for the starts' ranking the handles'
    // positions as linear functions of the gradients.
    std::vector<int> handles;
    MeshIkCarry carry = MeshIkCarry::Biharmonic;
    Eigen::MatrixXd z, basis;
    std::vector<int> tauOf;  // per connected component: its translation's unknown, -1 without handles
    int tauCount = 0;
    Eigen::MatrixXd constraintInverse, carryEnergy;
    Eigen::MatrixXd adjoint;  // 3n x T: y_t = sum_f J_f h_ft (up to a translation per component)

    // The blend at (w, R): J_f = R J0_f, and R dJ0_f/dw_k per (triangle, component) pair.
    struct Blend {
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        Matrix3dList j, j0;
        std::vector<double> dj;
    };

    explicit Impl(const PoseModel& m) : model(m), d(m.decomposition()) {
        linear = d.representation().posesAreDisplacements();
        if (linear) {
            own = std::make_unique<PoseReconstructor>(d.reference, d.faces);
            rec = own.get();
        } else {
            rec = m.reconstructor();
        }
        V = static_cast<int>(d.reference.rows());
        T = static_cast<int>(d.faces.rows());
        K = d.componentCount();
        stretch = d.settings.stretch;
        mass = Eigen::VectorXd::Zero(V);
        for (int f = 0; f < T; ++f) {
            totalArea += rec->area(f);
            for (int corner = 0; corner < 3; ++corner) mass(d.faces(f, corner)) += rec->area(f) / 3.0;
        }
        if (!(totalArea > 0)) throw InputError("mesh IK: the reference has no area");

        const Eigen::MatrixXd& c = d.solution.components;
        pairStart.assign(1, 0);
        for (int f = 0; f < T; ++f) {
            for (int k = 0; k < K; ++k) {
                Vector9d value;
                if (!linear) {
                    value = c.block(k, 9 * f, 1, 9).transpose();
                } else {
                    Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
                    for (int corner = 0; corner < 3; ++corner)
                        g += c.block(k, 3 * d.faces(f, corner), 1, 3).transpose() *
                             (rec->weightedGradient(f).row(corner) / rec->area(f));
                    value = Eigen::Map<const Vector9d>(g.data());
                }
                if ((value.array() == 0.0).all()) continue;
                pairComponent.push_back(k);
                for (int a = 0; a < 9; ++a) pairValue.push_back(value(a));
            }
            pairStart.push_back(static_cast<int>(pairComponent.size()));
        }

        // The prior: the training weights' mean and covariance, with a ridge of a thousandth of
        // the mean variance (directions the few training frames do not span stay possible).
        const Eigen::MatrixXd& w = d.solution.weights;
        const int F = static_cast<int>(w.rows());
        mean = F > 0 ? Eigen::VectorXd(w.colwise().mean().transpose()) : Eigen::VectorXd::Zero(K);
        zero = Eigen::VectorXd::Zero(K);
        const auto inverse = [this](Eigen::MatrixXd cov) {
            const double ridge = 1e-3 * std::max(cov.trace() / std::max(K, 1), 1e-12);
            cov.diagonal().array() += ridge;
            Eigen::MatrixXd p = cov.ldlt().solve(Eigen::MatrixXd::Identity(K, K));
            return Eigen::MatrixXd(0.5 * (p + p.transpose()));
        };
        Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(K, K), moments = Eigen::MatrixXd::Zero(K, K);
        if (F > 0) {
            const Eigen::MatrixXd centred = w.rowwise() - mean.transpose();
            cov = centred.transpose().lazyProduct(centred) / F;
            moments = w.transpose().lazyProduct(w) / F;
        }
        precision = inverse(cov);
        restPrecision = inverse(moments);
    }

    int n() const { return static_cast<int>(handles.size()); }
    const Eigen::VectorXd& centre(const MeshIkOptions& o) const { return o.priorAtRest ? zero : mean; }
    const Eigen::MatrixXd& precisionOf(const MeshIkOptions& o) const { return o.priorAtRest ? restPrecision : precision; }

    void setHandles(const std::vector<int>& vertices, MeshIkCarry how) {
        if (vertices.empty()) throw InputError("mesh IK: no handles");
        std::vector<char> seen(V, 0);
        for (size_t i = 0; i < vertices.size(); ++i) {
            const int v = vertices[i];
            if (v < 0 || v >= V)
                throw InputError("handle " + std::to_string(i) + ": vertex " + std::to_string(v) + " is out of range (0.." +
                                 std::to_string(V - 1) + ")");
            if (seen[v]) throw InputError("handle " + std::to_string(i) + ": vertex " + std::to_string(v) + " is repeated");
            seen[v] = 1;
        }
        handles = vertices;
        carry = how;
        const int count = n();
        z = Eigen::MatrixXd::Zero(V, count);
        for (int t = 0; t < count; ++t) z(handles[t], t) = 1.0;
        rec->solveLaplacian(z);
        const std::vector<int>& component = rec->vertexComponentIds();
        tauOf.assign(rec->componentCount(), -1);
        tauCount = 0;
        for (int h : handles)
            if (tauOf[component[h]] < 0) tauOf[component[h]] = tauCount++;
        // The carry d of the handles' misfit: harmonic, L d = E^T mu, d = z mu + tau; or
        // biharmonic, L M^-1 L d = E^T mu: with s = M^-1 L d, L s = E^T mu, s = z mu + a (a per
        // component, so that 1^T M s = 0 and L d = M s is solvable), d = L^-1 M s + tau. Either
        // way d = basis mu + tau, the multipliers of each component summing to 0.
        basis = z;
        if (carry == MeshIkCarry::Biharmonic) {
            const int C = rec->componentCount();
            Eigen::VectorXd componentMass = Eigen::VectorXd::Zero(C);
            for (int v = 0; v < V; ++v) componentMass(component[v]) += mass(v);
            for (int t = 0; t < count; ++t) {
                const int c = component[handles[t]];
                double moment = 0;
                for (int v = 0; v < V; ++v)
                    if (component[v] == c) moment += mass(v) * z(v, t);
                const double a = -moment / componentMass(c);
                for (int v = 0; v < V; ++v) basis(v, t) = component[v] == c ? mass(v) * (z(v, t) + a) : 0.0;
            }
            rec->solveLaplacian(basis);
        }
        // [D E; E^T 0] [mu; tau] = [wanted - y_h; 0], D = basis at the handles.
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(count + tauCount, count + tauCount);
        for (int t = 0; t < count; ++t) {
            for (int s = 0; s < count; ++s) m(t, s) = 0.5 * (basis(handles[t], s) + basis(handles[s], t));
            const int tau = count + tauOf[component[handles[t]]];
            m(t, tau) = m(tau, t) = 1.0;
        }
        constraintInverse = m.fullPivLu().inverse();
        // The carry's energy d^T Q d = mu^T d_h = d_h^T S d_h (Q = L, or L M^-1 L).
        carryEnergy = 0.5 * (constraintInverse.topLeftCorner(count, count) + constraintInverse.topLeftCorner(count, count).transpose());
        adjoint = Eigen::MatrixXd::Zero(3 * count, T);
#pragma omp parallel for schedule(static)
        for (int f = 0; f < T; ++f)
            for (int corner = 0; corner < 3; ++corner) {
                const int v = d.faces(f, corner);
                const Eigen::Vector3d g = rec->weightedGradient(f).row(corner).transpose();
                for (int t = 0; t < count; ++t) adjoint.block<3, 1>(3 * t, f) += z(v, t) * g;
            }
    }

    void requireHandles() const {
        if (handles.empty()) throw ParameterError("mesh IK: set the handles first");
    }

    Positions normalisedTargets(const Positions& targets) const {
        requireHandles();
        if (targets.rows() != n())
            throw InputError(std::to_string(targets.rows()) + " targets for " + std::to_string(n()) + " handles");
        if (!targets.allFinite()) throw InputError("mesh IK: a target is not finite");
        return d.normalization.toNormalised(targets);
    }

    // y += basis mu + tau so that y's handle rows become `wanted` (one column of y per coordinate
    // of each right-hand side; wanted n x cols).
    template <typename Matrix>
    void constrain(Matrix& y, const Eigen::MatrixXd& wanted) const {
        const int count = n(), cols = static_cast<int>(y.cols());
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count + tauCount, cols);
        for (int t = 0; t < count; ++t) rhs.row(t) = wanted.row(t) - y.row(handles[t]);
        const Eigen::MatrixXd solution = constraintInverse.lazyProduct(rhs);
        const Eigen::MatrixXd lambda = solution.topRows(count);
        const std::vector<int>& component = rec->vertexComponentIds();
#pragma omp parallel for schedule(static)
        for (int v = 0; v < V; ++v) {
            Eigen::RowVectorXd add = basis.row(v).lazyProduct(lambda);
            const int tau = tauOf[component[v]];
            if (tau >= 0) add += solution.row(count + tau);
            y.row(v) += add;
        }
    }

    // q_f = sum_k w_k c_f^k.
    Vector9d featuresOf(int f, const Eigen::VectorXd& w) const {
        Vector9d q = Vector9d::Zero();
        for (int p = pairStart[f]; p < pairStart[f + 1]; ++p)
            q.noalias() += w(pairComponent[p]) * Eigen::Map<const Vector9d>(&pairValue[9 * p]);
        return q;
    }

    Eigen::Matrix3d tangentProjector(int f) const {
        const Eigen::Vector3d& normal = rec->gradientOperator().normal(f);
        return Eigen::Matrix3d::Identity() - normal * normal.transpose();
    }

    // J0_f and, when asked, dvec(J0_f)/dq (not for a triangle no component reaches: no pair
    // reads it, and its J0 is the rest's).
    Eigen::Matrix3d decodeOne(int f, const Vector9d& q, Matrix9d* derivative) const {
        if (pairStart[f] == pairStart[f + 1]) return linear ? tangentProjector(f) : Eigen::Matrix3d::Identity();
        if (linear) {
            if (derivative) derivative->setIdentity();
            return tangentProjector(f) + Eigen::Map<const Eigen::Matrix3d>(q.data());
        }
        Eigen::Matrix3d j;
        decodeTriangleFeatures(q.data(), stretch, j, derivative);
        return j;
    }

    void decode(const Eigen::VectorXd& w, const Eigen::Matrix3d& r, bool derivatives, Blend& out) const {
        out.rotation = r;
        out.j.resize(T);
        out.j0.resize(T);
        out.dj.resize(derivatives ? pairValue.size() : 0);
#pragma omp parallel for schedule(static)
        for (int f = 0; f < T; ++f) {
            Matrix9d m;
            out.j0[f] = decodeOne(f, featuresOf(f, w), derivatives ? &m : nullptr);
            out.j[f] = r * out.j0[f];
            if (!derivatives) continue;
            for (int p = pairStart[f]; p < pairStart[f + 1]; ++p) {
                const Vector9d change = m * Eigen::Map<const Vector9d>(&pairValue[9 * p]);
                Eigen::Map<Eigen::Matrix3d>(&out.dj[9 * p]) = r * Eigen::Map<const Eigen::Matrix3d>(change.data());
            }
        }
    }

    // The handles' metric: the carry's energy over the area, and the reach's mean square of the
    // misfit with each component's mean removed (no term sees a translation: the plain solve has
    // none of its own).
    Eigen::MatrixXd handleMetric(const MeshIkOptions& o) const {
        const int count = n();
        const std::vector<int>& component = rec->vertexComponentIds();
        Eigen::MatrixXd metric = (o.carryWeight / totalArea) * carryEnergy;
        std::vector<int> size(tauCount, 0);
        for (int h : handles) ++size[tauOf[component[h]]];
        for (int t = 0; t < count; ++t)
            for (int u = 0; u < count; ++u) {
                const int c = tauOf[component[handles[t]]];
                const double centred = (t == u ? 1.0 : 0.0) - (c == tauOf[component[handles[u]]] ? 1.0 / size[c] : 0.0);
                metric(t, u) += o.reachWeight / count * centred;
            }
        return metric;
    }

    // The handles' term of the handles' misfit (n x 3, per coordinate).
    double carryTerm(const Eigen::MatrixXd& gap, const MeshIkOptions& o) const {
        const Eigen::MatrixXd metric = handleMetric(o);
        double e = 0;
        for (int a = 0; a < 3; ++a) e += gap.col(a).dot(metric * gap.col(a));
        return e;
    }

    // (grad_f x - J_f) P_f.
    Eigen::Matrix3d misfit(int f, const Positions& x, const Eigen::Matrix3d& j) const {
        Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
        const double area = rec->area(f);
        for (int corner = 0; corner < 3; ++corner)
            g += x.row(d.faces(f, corner)).transpose() * (rec->weightedGradient(f).row(corner) / area);
        Eigen::Matrix3d e = g - j;
        const Eigen::Vector3d& normal = rec->gradientOperator().normal(f);
        e -= (e * normal) * normal.transpose();
        return e;
    }

    double dataTerm(const Positions& x, const Blend& b) const {
        const int chunks = chunkCount(T);
        std::vector<double> part(chunks, 0.0);
#pragma omp parallel for schedule(static)
        for (int c = 0; c < chunks; ++c) {
            double s = 0;
            for (int f = c * kChunk; f < std::min(T, (c + 1) * kChunk); ++f) s += rec->area(f) * misfit(f, x, b.j[f]).squaredNorm();
            part[c] = s;
        }
        double total = 0;
        for (double p : part) total += p;
        return total / totalArea;
    }

    double priorTerm(const Eigen::VectorXd& w, const MeshIkOptions& o) const {
        if (!(o.prior > 0) || K == 0) return 0.0;
        const Eigen::VectorXd e = w - centre(o);
        return o.prior / K * e.dot(precisionOf(o) * e);
    }

    // The Gauss-Newton system of the data term at (b, x): half-gradient g and matrix h over the
    // parameters [w; theta] (theta: the rotation's increment R exp([theta]x), when `rotation`).
    void gaussNewton(const Blend& b, const Positions& x, const Eigen::MatrixXd& gap, bool rotation, const MeshIkOptions& o,
                     Eigen::MatrixXd& h, Eigen::VectorXd& g) const {
        const int P = K + (rotation ? 3 : 0);
        const int chunks = chunkCount(T);
        std::vector<Eigen::MatrixXd> hPart(chunks);
        std::vector<Eigen::VectorXd> gPart(chunks);
        Eigen::Matrix3d axes[3];
        for (int a = 0; a < 3; ++a) axes[a] = skew(Eigen::Vector3d::Unit(a));
#pragma omp parallel for schedule(static)
        for (int c = 0; c < chunks; ++c) {
            Eigen::MatrixXd hc = Eigen::MatrixXd::Zero(P, P);
            Eigen::VectorXd gc = Eigen::VectorXd::Zero(P);
            std::vector<int> index;
            std::vector<Eigen::Matrix3d, Eigen::aligned_allocator<Eigen::Matrix3d>> derivative;
            for (int f = c * kChunk; f < std::min(T, (c + 1) * kChunk); ++f) {
                index.clear();
                derivative.clear();
                const Eigen::Vector3d& normal = rec->gradientOperator().normal(f);
                const auto project = [&](Eigen::Matrix3d m) {
                    m -= (m * normal) * normal.transpose();
                    return m;
                };
                for (int p = pairStart[f]; p < pairStart[f + 1]; ++p) {
                    index.push_back(pairComponent[p]);
                    derivative.push_back(project(Eigen::Map<const Eigen::Matrix3d>(&b.dj[9 * p])));
                }
                if (rotation)
                    for (int a = 0; a < 3; ++a) {
                        index.push_back(K + a);
                        derivative.push_back(project(rotationDerivative(b, f, axes[a])));
                    }
                if (index.empty()) continue;
                const double area = rec->area(f);
                const Eigen::Matrix3d e = misfit(f, x, b.j[f]);
                for (size_t i = 0; i < index.size(); ++i) {
                    gc(index[i]) -= area * e.cwiseProduct(derivative[i]).sum();
                    for (size_t k = 0; k <= i; ++k) {
                        const double value = area * derivative[i].cwiseProduct(derivative[k]).sum();
                        hc(index[i], index[k]) += value;
                        if (k != i) hc(index[k], index[i]) += value;
                    }
                }
            }
            hPart[c] = std::move(hc);
            gPart[c] = std::move(gc);
        }
        h = Eigen::MatrixXd::Zero(P, P);
        g = Eigen::VectorXd::Zero(P);
        for (int c = 0; c < chunks; ++c) {
            h += hPart[c];
            g += gPart[c];
        }

        // - B^T L^-1 B: the right-hand sides the derivatives make (V x 3P), solved: the
        // derivatives of the plain solve's positions (up to a translation, which no term sees).
        const VertexCorners& incident = rec->vertexCorners();
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(V, 3 * P);
#pragma omp parallel for schedule(static)
        for (int v = 0; v < V; ++v)
            for (int corner = incident.start[v]; corner < incident.start[v + 1]; ++corner) {
                const int f = incident.corners[corner] / 3, k = incident.corners[corner] % 3;
                const Eigen::Vector3d gv = rec->weightedGradient(f).row(k).transpose();
                for (int p = pairStart[f]; p < pairStart[f + 1]; ++p) {
                    const Eigen::Vector3d add = Eigen::Map<const Eigen::Matrix3d>(&b.dj[9 * p]) * gv;
                    for (int a = 0; a < 3; ++a) rhs(v, 3 * pairComponent[p] + a) += add(a);
                }
                if (rotation)
                    for (int axis = 0; axis < 3; ++axis) {
                        const Eigen::Vector3d add = rotationDerivative(b, f, axes[axis]) * gv;
                        for (int a = 0; a < 3; ++a) rhs(v, 3 * (K + axis) + a) += add(a);
                    }
            }
        Eigen::MatrixXd solved = rhs;
        rec->solveLaplacian(solved);
        const int vChunks = chunkCount(V);
        std::vector<Eigen::MatrixXd> part(vChunks);
#pragma omp parallel for schedule(static)
        for (int c = 0; c < vChunks; ++c) {
            Eigen::MatrixXd hc = Eigen::MatrixXd::Zero(P, P);
            for (int v = c * kChunk; v < std::min(V, (c + 1) * kChunk); ++v)
                for (int j = 0; j < P; ++j)
                    for (int a = 0; a < 3; ++a) {
                        const double bj = rhs(v, 3 * j + a);
                        if (bj == 0.0) continue;
                        for (int k = 0; k < P; ++k) hc(j, k) += bj * solved(v, 3 * k + a);
                    }
            part[c] = std::move(hc);
        }
        for (int c = 0; c < vChunks; ++c) h -= part[c];
        // The carry: the handles' misfit moves by - dy_h/dp_j.
        const int count = n();
        Eigen::MatrixXd moved(count, 3 * P);
        for (int t = 0; t < count; ++t) moved.row(t) = solved.row(handles[t]);
        const Eigen::MatrixXd metric = handleMetric(o);
        const Eigen::MatrixXd weighted = metric.lazyProduct(moved);
        const Eigen::MatrixXd pull = metric.lazyProduct(gap);
        Eigen::MatrixXd hHandles = Eigen::MatrixXd::Zero(P, P);
        Eigen::VectorXd gHandles = Eigen::VectorXd::Zero(P);
        for (int j = 0; j < P; ++j)
            for (int a = 0; a < 3; ++a) {
                gHandles(j) -= moved.col(3 * j + a).dot(pull.col(a));
                for (int k = 0; k < P; ++k) hHandles(j, k) += moved.col(3 * j + a).dot(weighted.col(3 * k + a));
            }
        h = 0.5 * (h + h.transpose()).eval() / totalArea + 0.5 * (hHandles + hHandles.transpose());
        g = g / totalArea + gHandles;
    }

    // d(R exp([theta]x) J0_f)/dtheta_a at theta = 0: R [e_a]x J0_f.
    Eigen::Matrix3d rotationDerivative(const Blend& b, int f, const Eigen::Matrix3d& axis) const {
        return b.rotation * axis * b.j0[f];
    }
    struct Run {
        Eigen::VectorXd w;
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        Positions y;           // the plain solve's positions
        Eigen::MatrixXd gap;   // wanted - y at the handles
        double objective = 0, data = 0;
        int iterations = 0;
    };

    Run evaluate(const Positions& wanted, const Eigen::VectorXd& w, const Eigen::Matrix3d& r, const MeshIkOptions& o,
                 bool derivatives, Blend& b) const {
        Run out;
        out.w = w;
        out.r = r;
        decode(w, r, derivatives, b);
        out.y = rec->fromGradients(b.j, d.reference);
        out.gap.resize(n(), 3);
        for (int t = 0; t < n(); ++t) out.gap.row(t) = wanted.row(t) - out.y.row(handles[t]);
        out.data = dataTerm(out.y, b);
        out.objective = out.data + carryTerm(out.gap, o) + priorTerm(w, o);
        return out;
    }

    // Levenberg-Marquardt on (w, theta) with x eliminated, from (w, r).
    // `progress` hears of each linearisation (step `done` + its number) and may cancel; no effect on w.
    Run run(const Positions& wanted, const Eigen::VectorXd& w0, const Eigen::Matrix3d& r0, const MeshIkOptions& o,
            const ProgressCallback& progress = {}, int done = 0) const {
        if (w0.size() != K) throw ParameterError("expected " + std::to_string(K) + " weights, got " + std::to_string(w0.size()));
        if (!(o.prior >= 0) || !std::isfinite(o.prior)) throw ParameterError("the prior's weight must be finite and >= 0");
        if (!(o.carryWeight >= 0) || !std::isfinite(o.carryWeight) || !(o.reachWeight >= 0) || !std::isfinite(o.reachWeight))
            throw ParameterError("the carry's and the reach's weights must be finite and >= 0");
        const bool rotation = o.freeRotation && o.refineRotation && n() >= 3;
        const int P = K + (rotation ? 3 : 0);
        Blend b, trialBlend;
        Run current = evaluate(wanted, w0, r0, o, true, b);
        current.iterations = 1;
        double lambda = 0, nu = 2;
        for (int iteration = 0; iteration < o.maxIterations && P > 0 && current.objective > 0; ++iteration) {
            if (progress) reportProgress(progress, ProgressInfo{"mesh IK", done + iteration + 1, 0, current.objective, {}, false});
            Eigen::MatrixXd h;
            Eigen::VectorXd g;
            gaussNewton(b, current.y, current.gap, rotation, o, h, g);
            if (o.prior > 0 && K > 0) {
                h.topLeftCorner(K, K) += (o.prior / K) * precisionOf(o);
                g.head(K) += (o.prior / K) * (precisionOf(o) * (current.w - centre(o)));
            }
            const double scale = std::max(h.diagonal().maxCoeff(), 1e-300);
            bool accepted = false, converged = false;
            for (int attempt = 0; attempt < 30 && !accepted; ++attempt) {
                Eigen::MatrixXd damped = h;
                damped.diagonal().array() += lambda * h.diagonal().array().max(1e-9 * scale) + 1e-12 * scale;
                const Eigen::VectorXd step = damped.ldlt().solve(-g);
                const double predicted = -(2.0 * g.dot(step) + step.dot(h * step));
                if (!(predicted > 1e-15 * current.objective) || !step.allFinite()) {
                    converged = true;
                    break;
                }
                const Eigen::VectorXd w = current.w + step.head(K);
                const Eigen::Matrix3d r = rotation ? Eigen::Matrix3d(current.r * rotationFromVector(step.tail<3>())) : current.r;
                Run trial = evaluate(wanted, w, r, o, true, trialBlend);
                if (trial.objective < current.objective) {
                    const double rho = (current.objective - trial.objective) / predicted;
                    converged = (current.objective - trial.objective) < o.tolerance * current.objective;
                    trial.iterations = current.iterations + 1;
                    current = std::move(trial);
                    std::swap(b, trialBlend);
                    lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
                    nu = 2;
                    accepted = true;
                } else {
                    lambda = lambda == 0 ? 1e-6 : lambda * nu;
                    nu *= 2;
                }
            }
            if (!accepted || converged) break;
        }
        return current;
    }

    // The handles' positions for the weights w (R = I), up to a translation per component.
    Positions handlePositions(const Eigen::VectorXd& w) const {
        const int count = n();
        Eigen::VectorXd y = Eigen::VectorXd::Zero(3 * count);
        for (int f = 0; f < T; ++f) {
            const Eigen::Matrix3d j = decodeOne(f, featuresOf(f, w), nullptr);
            for (int t = 0; t < count; ++t) y.segment<3>(3 * t) += j * adjoint.block<3, 1>(3 * t, f);
        }
        Positions out(count, 3);
        for (int t = 0; t < count; ++t) out.row(t) = y.segment<3>(3 * t).transpose();
        return out;
    }

    struct Candidate {
        int frame = -1;  // -1: the prior's mean
        Eigen::VectorXd w;
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    };

    // The prior's mean, then the training frames whose handles fit best (rigidly), ties by index.
    std::vector<Candidate> candidates(const Positions& wanted, const MeshIkOptions& o) const {
        const bool rotation = o.freeRotation && n() >= 3;
        std::vector<Candidate> out;
        Candidate first;
        first.w = centre(o);
        if (rotation) first.r = rotationOnto(handlePositions(first.w), wanted);
        out.push_back(first);
        const Eigen::MatrixXd& weights = d.solution.weights;
        const int F = static_cast<int>(weights.rows());
        if (o.starts <= 1 || F == 0) return out;
        std::vector<double> rms(F);
        std::vector<Positions> placed(F);
#pragma omp parallel for schedule(static)
        for (int f = 0; f < F; ++f) {
            placed[f] = handlePositions(weights.row(f).transpose());
            rms[f] = rigidRms(placed[f], wanted);
        }
        std::vector<int> order(F);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rms[a] < rms[b]; });
        for (int i = 0; i < std::min(F, o.starts - 1); ++i) {
            Candidate c;
            c.frame = order[i];
            c.w = weights.row(order[i]).transpose();
            if (rotation) c.r = rotationOnto(placed[order[i]], wanted);
            out.push_back(c);
        }
        return out;
    }

    MeshIkResult result(const Run& best, int start, int iterations, const Positions& targets, const Positions& wanted) const {
        Positions x = best.y;
        constrain(x, wanted);
        MeshIkResult out;
        out.weights = best.w;
        out.rotation = best.r;
        out.pose = d.normalization.toInput(x);
        out.objective = best.objective;
        out.dataTerm = best.data;
        out.iterations = iterations;
        out.start = start;
        for (int t = 0; t < n(); ++t)
            out.worstHandleDistance = std::max(out.worstHandleDistance, (out.pose.row(handles[t]) - targets.row(t)).norm());
        return out;
    }
};

MeshIk::MeshIk(const PoseModel& model) : impl_(std::make_unique<Impl>(model)) {}
MeshIk::~MeshIk() = default;
MeshIk::MeshIk(MeshIk&&) noexcept = default;
MeshIk& MeshIk::operator=(MeshIk&&) noexcept = default;

void MeshIk::setHandles(const std::vector<int>& vertices, MeshIkCarry carry) { impl_->setHandles(vertices, carry); }

MeshIkResult MeshIk::solve(const Positions& targets, const MeshIkOptions& options, const ProgressCallback& progress) const {
    const Positions wanted = impl_->normalisedTargets(targets);
    int iterations = 0, start = -1;
    Impl::Run best;
    bool have = false;
    // A few iterations from every candidate, then the best one on to convergence.
    MeshIkOptions trial = options;
    trial.maxIterations = std::min(options.maxIterations, kTrialIterations);
    for (const Impl::Candidate& c : impl_->candidates(wanted, options)) {
        Impl::Run r = impl_->run(wanted, c.w, c.r, trial, progress, iterations);
        iterations += r.iterations;
        if (!have || r.objective < best.objective) {  // ties: the earlier candidate
            best = std::move(r);
            start = c.frame;
            have = true;
        }
    }
    if (options.maxIterations > trial.maxIterations) {
        MeshIkOptions rest = options;
        rest.maxIterations = options.maxIterations - trial.maxIterations;
        best = impl_->run(wanted, best.w, best.r, rest, progress, iterations);
        iterations += best.iterations;
    }
    return impl_->result(best, start, iterations, targets, wanted);
}

MeshIkResult MeshIk::solveFrom(const Positions& targets, const Eigen::VectorXd& weights, const Eigen::Matrix3d& rotation,
                               const MeshIkOptions& options, const ProgressCallback& progress) const {
    const Positions wanted = impl_->normalisedTargets(targets);
    const Impl::Run r = impl_->run(wanted, weights, rotation, options, progress);
    return impl_->result(r, -1, r.iterations, targets, wanted);
}

double MeshIk::objective(const Positions& targets, const Eigen::VectorXd& weights, const Eigen::Matrix3d& rotation,
                         const MeshIkOptions& options) const {
    const Positions wanted = impl_->normalisedTargets(targets);
    if (weights.size() != impl_->K) throw ParameterError("expected " + std::to_string(impl_->K) + " weights");
    Impl::Blend b;
    return impl_->evaluate(wanted, weights, rotation, options, false, b).objective;
}

const Eigen::VectorXd& MeshIk::priorMean() const { return impl_->mean; }
const Eigen::MatrixXd& MeshIk::priorPrecision() const { return impl_->precision; }

HandleFit fitHandlesMeshIk(const PoseModel& model, const VertexTargets& targets, const MeshIkOptions& options,
                           const Eigen::VectorXd* start, const ProgressCallback& progress) {
    checkHandleTargets(targets);
    MeshIk ik(model);
    ik.setHandles(targets.vertices, options.carry);
    MeshIkResult r;
    if (start) {
        r = ik.solveFrom(targets.positions, *start, Eigen::Matrix3d::Identity(), options, progress);
    } else {
        r = ik.solve(targets.positions, options, progress);
    }
    HandleFit out;
    out.fit.weights = r.weights;
    out.fit.objective = r.objective;
    out.fit.iterations = r.iterations;
    out.pose = r.pose;
    out.motion.rotation = r.rotation;
    measureHandles(model, targets, out);
    return out;
}

}  // namespace sdg
