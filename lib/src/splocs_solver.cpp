// SPLOCS (Neumann et al. 2013) for block size b, METHOD.md section 5.
//
// Layout: X is F x (b N), row = frame, b consecutive columns per element. C, Z, U are K x (b N).
// The compat mode follows the reference implementation operation for operation (including the
// NaN of its shrink step and its initialisation); the default mode fixes the known defects.
#include "sparsedg/splocs_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sparsedg/errors.h"
#include "splocs_component_step.h"

namespace sdg {

void validate(const SplocsParams& p, int elementCount) {
    auto fail = [](const std::string& what) { throw ParameterError(what); };
    if (p.components < 1) fail("K (number of components) must be at least 1, got " + std::to_string(p.components));
    if (p.components > elementCount)
        fail("K = " + std::to_string(p.components) + " is larger than the number of mesh elements (" +
             std::to_string(elementCount) + ")");
    if (!(p.dMin >= 0) || !std::isfinite(p.dMin)) fail("d_min must be a finite number >= 0, got " + std::to_string(p.dMin));
    if (!(p.dMax > p.dMin) || !std::isfinite(p.dMax))
        fail("d_max must be finite and larger than d_min (d_min = " + std::to_string(p.dMin) +
             ", d_max = " + std::to_string(p.dMax) + ")");
    if (!(p.lambda >= 0) || !std::isfinite(p.lambda)) fail("lambda must be a finite number >= 0, got " + std::to_string(p.lambda));
    if (!(p.rho > 0) || !std::isfinite(p.rho)) fail("rho must be a finite number > 0, got " + std::to_string(p.rho));
    if (p.iterations < 1) fail("iterations must be at least 1, got " + std::to_string(p.iterations));
    if (p.admmIterations < 1) fail("ADMM iterations must be at least 1, got " + std::to_string(p.admmIterations));
    if (!(p.tolerance >= 0) || !std::isfinite(p.tolerance))
        fail("tolerance must be a finite number >= 0, got " + std::to_string(p.tolerance));
}

namespace {

// Support falloff in [0, 1]: 0 inside d_min, 1 beyond d_max (and for unreachable elements).
double ramp(double d, double dMin, double dMax) {
    if (!(d < dMax)) return 1.0;  // also +inf (another connected component)
    return std::clamp((d - dMin) / (dMax - dMin), 0.0, 1.0);
}

// Projection onto the weight constraint set (the reference's project_weight for NonNegative).
Eigen::VectorXd projectWeights(Eigen::VectorXd w, WeightConstraint constraint, double noiseFloor) {
    if (constraint == WeightConstraint::NonNegative) w = w.cwiseMax(0.0);
    const double m = constraint == WeightConstraint::NonNegative ? w.maxCoeff() : w.cwiseAbs().maxCoeff();
    // The reference divides by any non-zero maximum, which turns round-off into a full-scale
    // weight vector; the default mode treats a maximum below the noise floor as zero.
    if (m == 0.0 || m <= noiseFloor) return Eigen::VectorXd::Zero(w.size());
    return w / m;
}

class Solver {
public:
    Solver(const Eigen::MatrixXd& X, int b, const ElementDistances& distances, const SplocsParams& params,
           const ProgressCallback& progress)
        : p_(params), b_(b), n_(static_cast<int>(X.cols()) / b), f_(static_cast<int>(X.rows())), k_(params.components),
          distances_(distances), progress_(progress) {
        // One scalar scale: the population standard deviation over all entries (ddof 0).
        const double mean = X.mean();
        const double var = (X.array() - mean).square().mean();
        result_.dataScale = var > 0 ? 1.0 / std::sqrt(var) : 1.0;
        X_ = X * result_.dataScale;
        noiseFloor_ = p_.compat ? 0.0 : 1e-10 * std::max(1.0, X_.cwiseAbs().maxCoeff());
    }

    SplocsResult run() {
        initialise();
        Eigen::MatrixXd U = Eigen::MatrixXd::Zero(k_, b_ * n_);
        Lambda_.resize(k_, n_);
        ComponentStep step(p_);
        double previous = std::numeric_limits<double>::infinity();
        for (int it = 0; it < p_.iterations; ++it) {
            updateWeights();
            updateLambda();
            step.run(X_, W_, Lambda_, b_, C_, U);
            R_.noalias() = X_ - W_ * C_;
            const double e = objective();
            result_.objective.push_back(e);
            result_.iterationsRun = it + 1;
            reportProgress(progress_, {"iteration", it + 1, p_.iterations, e, {}});
            if (!std::isfinite(e) && !p_.compat)
                throw Error("the decomposition diverged (objective " + std::to_string(e) + " at iteration " +
                            std::to_string(it + 1) + ")");
            if (p_.tolerance > 0 && std::isfinite(previous) && previous - e <= p_.tolerance * std::abs(previous)) break;
            previous = e;
        }
        result_.weights = W_;
        result_.components = C_ / result_.dataScale;
        result_.lambda = Lambda_;
        result_.centres = centres_;
        return std::move(result_);
    }

private:
    double blockNormSq(const Eigen::MatrixXd& M, int row, int element) const {
        return M.row(row).segment(b_ * element, b_).squaredNorm();
    }

    // Greedy initialisation: one component per round at the element with the most residual energy.
    void initialise() {
        R_ = X_;
        W_ = Eigen::MatrixXd::Zero(f_, k_);
        C_ = Eigen::MatrixXd::Zero(k_, b_ * n_);
        centres_.assign(k_, 0);
        std::vector<char> used(n_, 0);
        for (int k = 0; k < k_; ++k) {
            reportProgress(progress_, {"init", k + 1, k_, 0.0, {}});
            const Eigen::RowVectorXd colEnergy = R_.colwise().squaredNorm();
            int idx = -1;
            double best = -1;
            for (int i = 0; i < n_; ++i) {
                if (!p_.compat && used[i]) continue;  // default mode: never the same centre twice
                const double e = colEnergy.segment(b_ * i, b_).sum();
                if (e > best) best = e, idx = i;
            }
            if (idx < 0) idx = 0;
            used[idx] = 1;
            centres_[k] = idx;
            // First singular vector of the F x b residual block, times its singular value: block * v.
            const Eigen::MatrixXd block = R_.middleCols(b_ * idx, b_);
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(block.transpose() * block);
            const Eigen::VectorXd v = eig.eigenvectors().col(b_ - 1);
            Eigen::VectorXd w = block * v;
            // Entries that are zero in exact arithmetic come out as +-1e-21 round-off, and their
            // sign alone decides whether -w projects to a full-scale noise vector. The reference's
            // trace depends on LAPACK's round-off there; zeroing them makes that choice the
            // deterministic one the reference's trace shows (splocs-cyl5k, K = 50, component 15).
            const double wMax = w.cwiseAbs().maxCoeff();
            for (Eigen::Index t = 0; t < w.size(); ++t)
                if (std::abs(w(t)) <= 1e-14 * wMax) w(t) = 0.0;
            Eigen::VectorXd wPos = projectWeights(w, p_.constraint, noiseFloor_);
            Eigen::VectorXd wNeg = projectWeights(-w, p_.constraint, noiseFloor_);
            Eigen::VectorXd wk = wPos.norm() > wNeg.norm() ? wPos : wNeg;
            const double ww = wk.squaredNorm();
            if (ww == 0.0 && !p_.compat) continue;  // nothing left to explain here: a zero component
            const Eigen::VectorXd& d = distances_(idx);
            Eigen::RowVectorXd ck = (wk.transpose() * R_) / ww;
            for (int i = 0; i < n_; ++i) ck.segment(b_ * i, b_) *= 1.0 - ramp(d(i), p_.dMin, p_.dMax);
            W_.col(k) = wk;
            C_.row(k) = ck;
            R_.noalias() -= wk * ck;
        }
    }

    // One Gauss-Seidel pass of exact block updates of the weight columns.
    void updateWeights() {
        for (int k = 0; k < k_; ++k) {
            const double norm = C_.row(k).squaredNorm();
            if (norm <= 1e-8) {
                W_.col(k).setZero();
                continue;
            }
            R_.noalias() += W_.col(k) * C_.row(k);
            const Eigen::VectorXd opt = R_ * C_.row(k).transpose() / norm;
            W_.col(k) = projectWeights(opt, p_.constraint, p_.compat ? 0.0 : 1e-12);
            R_.noalias() -= W_.col(k) * C_.row(k);
        }
    }

    // Lambda_k grows with the distance from the element where component k is largest.
    void updateLambda() {
        for (int k = 0; k < k_; ++k) {
            int idx = 0;
            double best = -1;
            for (int i = 0; i < n_; ++i) {
                const double e = blockNormSq(C_, k, i);
                if (e > best) best = e, idx = i;  // first maximum, as numpy's argmax
            }
            if (!p_.compat && best > 0) centres_[k] = idx;
            const Eigen::VectorXd& d = distances_(idx);
            for (int i = 0; i < n_; ++i) Lambda_(k, i) = p_.lambda * ramp(d(i), p_.dMin, p_.dMax);
        }
    }

    double objective() const {
        double sparsity = 0;
        for (int k = 0; k < k_; ++k)
            for (int i = 0; i < n_; ++i) sparsity += Lambda_(k, i) * std::sqrt(blockNormSq(C_, k, i));
        return R_.squaredNorm() + sparsity;
    }

    SplocsParams p_;
    int b_, n_, f_, k_;
    const ElementDistances& distances_;
    const ProgressCallback& progress_;
    Eigen::MatrixXd X_, R_, W_, C_, Lambda_;
    std::vector<int> centres_;
    double noiseFloor_ = 0;
    SplocsResult result_;
};

}  // namespace

SplocsResult solveSplocs(const Eigen::MatrixXd& X, int blockSize, const ElementDistances& distances,
                         const SplocsParams& params, const ProgressCallback& progress) {
    if (blockSize < 1 || X.cols() % blockSize != 0)
        throw ParameterError("the data matrix has " + std::to_string(X.cols()) + " columns, not a multiple of the block size " +
                             std::to_string(blockSize));
    if (X.rows() < 1) throw ParameterError("the data matrix has no frames");
    if (!X.allFinite()) throw InputError("the data matrix contains NaN or infinite values");
    validate(params, static_cast<int>(X.cols() / blockSize));
    Solver solver(X, blockSize, distances, params, progress);
    return solver.run();
}

}  // namespace sdg
