// SPLOCS (Neumann et al. 2013) for block size b, docs/method.md section 5.
//
// Layout: X is F x (b N), row = frame, b consecutive columns per element. C, U are K x (b N).
// The compat mode follows the reference implementation's steps (including the NaN of its shrink
// step and its initialisation) up to round-off; the default mode fixes the known defects.
// The solver stage by stage: splocs_stages.h; the component step and its kernels:
// component_step.h, kernels.h.
#include "sparsedg/solver/splocs_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/ordered_sum.h"
#include "sparsedg/solver/kernels.h"
#include "sparsedg/solver/splocs_stages.h"

namespace sdg {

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

// Runs body(i) for i in [0, n) on the OpenMP threads; rethrows the first exception afterwards.
template <class Body>
void parallelFor(int n, Body&& body) {
    std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1)
    for (int i = 0; i < n; ++i) {
        try {
            body(i);
        } catch (...) {
#pragma omp critical(sdg_splocs_error)
            if (!error) error = std::current_exception();
        }
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace


SplocsSolver::SplocsSolver(const Eigen::MatrixXd& X, int b, const ElementDistances& distances, const SplocsParams& params,
                           const ProgressCallback& progress, const ElementAdjacency* adjacency)
    : X_(X), p_(params), b_(b), n_(static_cast<int>(X.cols()) / b), f_(static_cast<int>(X.rows())), k_(params.components),
      distances_(distances), progress_(progress), adjacency_(adjacency), step_(params) {
    if (p_.constraint == WeightConstraint::Automatic)
        throw ParameterError("the weight constraint \"auto\" must be resolved (signed or nonnegative) before solving");
    if (p_.connectedSupports && (!adjacency_ || static_cast<int>(adjacency_->size()) != n_))
        throw ParameterError("connected supports need the adjacency of all " + std::to_string(n_) + " elements");
    islands_.setConstant(p_.connectedSupports ? k_ : 0, p_.connectedSupports ? n_ : 0, false);
    islandCentres_.assign(k_, -1);
    // One scalar scale: the population standard deviation over all entries (ddof 0).
    const double mean = X.mean();
    const double var = (X.array() - mean).square().mean();
    scale_ = var > 0 ? 1.0 / std::sqrt(var) : 1.0;
    dataNormSq_ = scale_ * scale_ * X.squaredNorm();
    noiseFloor_ = p_.compat ? 0.0 : 1e-10 * std::max(1.0, scale_ * X.cwiseAbs().maxCoeff());
    W_ = Eigen::MatrixXd::Zero(f_, k_);
    C_ = Eigen::MatrixXd::Zero(k_, static_cast<Eigen::Index>(b_) * n_);
    U_ = Eigen::MatrixXd::Zero(k_, static_cast<Eigen::Index>(b_) * n_);
    Lambda_ = Eigen::MatrixXd::Zero(k_, n_);
    XCt_ = Eigen::MatrixXd::Zero(f_, k_);
    gramC_ = Eigen::MatrixXd::Zero(k_, k_);
    centres_.assign(k_, 0);
}

SplocsResult SplocsSolver::run() {
    initialise();
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < p_.iterations; ++it) {
        updateWeights();
        updateLambda();
        updateComponents();
        const double e = objective();
        objectives_.push_back(e);
        iterationsRun_ = it + 1;
        reportProgress(progress_, {"iteration", it + 1, p_.iterations, e, {}});
        if (!std::isfinite(e) && !p_.compat)
            throw Error("the decomposition diverged (objective " + std::to_string(e) + " at iteration " +
                        std::to_string(it + 1) + ")");
        // New islands raise the objective once (their share of the data is given up); the
        // components then need iterations to take it over, so that is no convergence.
        if (islandsGrew_) previous = std::numeric_limits<double>::infinity();
        const bool converged =
            p_.tolerance > 0 && std::isfinite(previous) && previous - e <= p_.tolerance * std::abs(previous);
        // Connected supports act on converged components (early ones are broad least-squares
        // fits, connected to anything): from convergence, or half the iterations, on.
        if (p_.connectedSupports && !islandsActive_ && (converged || it + 1 >= p_.iterations / 2)) {
            islandsActive_ = true;
            previous = std::numeric_limits<double>::infinity();
            continue;
        }
        if (converged) break;
        previous = e;
    }
    return result();
}

SplocsResult SplocsSolver::result() const {
    SplocsResult r;
    r.weights = W_;
    r.components = C_ / scale_;
    r.penalties = Lambda_;
    r.centres = centres_;
    r.objective = objectives_;
    r.dataScale = scale_;
    r.iterationsRun = iterationsRun_;
    return r;
}

// Greedy initialisation: one component per round at the element with the most residual energy.
// The residual R = sX - W C is never formed: per element, its energy sum_t ||R_t,i||^2 is kept
// up to date (R_i -> R_i - w c_i changes it by -2 c_i.(R_i^T w) + |w|^2 |c_i|^2), with
// w^T R = s w^T X - (W^T w)^T C from two vector-matrix products per component.
void SplocsSolver::initialise() {
    W_.setZero();
    C_.setZero();
    centres_.assign(k_, 0);
    std::vector<double> energy(n_);
    {
        const Eigen::RowVectorXd colEnergy = X_.colwise().squaredNorm();
        for (int i = 0; i < n_; ++i) energy[i] = scale_ * scale_ * colEnergy.segment(b_ * i, b_).sum();
    }
    std::vector<char> used(n_, 0);
    wtR_.resize(X_.cols());
    for (int k = 0; k < k_; ++k) {
        reportProgress(progress_, {"init", k + 1, k_, 0.0, {}});
        int idx = -1;
        double best = -1;
        for (int i = 0; i < n_; ++i) {
            if (!p_.compat && used[i]) continue;  // default mode: never the same centre twice
            if (energy[i] > best) best = energy[i], idx = i;
        }
        if (idx < 0) idx = 0;
        used[idx] = 1;
        centres_[k] = idx;
        // First singular vector of the F x b residual block, times its singular value: block * v.
        Eigen::MatrixXd block = scale_ * X_.middleCols(b_ * idx, b_);
        if (k > 0) block.noalias() -= W_.leftCols(k) * C_.block(0, b_ * idx, k, b_);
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
        const Eigen::VectorXd wk = wPos.norm() > wNeg.norm() ? wPos : wNeg;
        const double ww = wk.squaredNorm();
        if (ww == 0.0 && !p_.compat) continue;  // nothing left to explain here: a zero component
        const Eigen::VectorXd& d = distances_(idx);
        const Eigen::VectorXd u = k > 0 ? Eigen::VectorXd(W_.leftCols(k).transpose() * wk) : Eigen::VectorXd();
        // w^T R = s w^T X - u^T C (first k rows), as products over column chunks in parallel;
        // then c_i = support_i (R_i^T w) / |w|^2 and the energy update, per element.
        const std::int64_t cols = X_.cols();
        const int chunks = std::max(1, static_cast<int>(std::min<std::int64_t>(256, cols / (64 * b_) + 1)));
#pragma omp parallel for schedule(dynamic, 1)
        for (int ch = 0; ch < chunks; ++ch) {
            const int e0 = static_cast<int>(static_cast<std::int64_t>(n_) * ch / chunks);
            const int e1 = static_cast<int>(static_cast<std::int64_t>(n_) * (ch + 1) / chunks);
            if (e1 <= e0) continue;
            const std::int64_t c0 = static_cast<std::int64_t>(b_) * e0, w = static_cast<std::int64_t>(b_) * (e1 - e0);
            double* r = wtR_.data() + c0;
            kernels::gemm(true, false, 1, w, f_, scale_, wk.data(), f_, X_.data() + c0 * f_, f_, 0.0, r, 1);
            if (k > 0) kernels::gemm(true, false, 1, w, k, -1.0, u.data(), k, C_.data() + c0 * k_, k_, 1.0, r, 1);
            for (int i = e0; i < e1; ++i) {
                const double support = 1.0 - ramp(d(i), p_.dMin, p_.dMax);
                if (support == 0.0) continue;  // c_i = 0: R_i and its energy stay
                double cc = 0, cr = 0;
                for (int j = 0; j < b_; ++j) {
                    const double rj = wtR_(b_ * i + j);
                    const double cj = (rj / ww) * support;
                    C_(k, b_ * i + j) = cj;
                    cc += cj * cj;
                    cr += cj * rj;
                }
                energy[i] += ww * cc - 2.0 * cr;
                if (energy[i] < 0) energy[i] = 0;  // round-off; an energy is a sum of squares
            }
        }
        W_.col(k) = wk;
    }
    updateProducts();
}

// s X C^T and C C^T, summing over the non-zero blocks of C only (C is zero outside the supports).
void SplocsSolver::updateProducts() {
    kernels::ProductsArgs a;
    a.F = f_, a.K = k_, a.b = b_, a.N = n_, a.scale = scale_;
    a.X = X_.data(), a.C = C_.data(), a.XCt = XCt_.data(), a.gram = gramC_.data();
    kernels::products(a);
}

// One Gauss-Seidel pass of exact block updates of the weight columns, on P = R C^T (F x K) and
// C C^T: taking component k out of R again (R -= dw c_k) changes P by -dw (C C^T)_k.
void SplocsSolver::updateWeights() {
    Eigen::MatrixXd P = XCt_;
    P.noalias() -= W_ * gramC_;
    for (int k = 0; k < k_; ++k) {
        const double norm = gramC_(k, k);
        if (norm <= 1e-8) {
            W_.col(k).setZero();  // as the reference: no residual update for a skipped component
            continue;
        }
        // (R + w_k c_k) c_k^T / |c_k|^2
        const Eigen::VectorXd opt = (P.col(k) + W_.col(k) * norm) / norm;
        const Eigen::VectorXd w = projectWeights(opt, p_.constraint, p_.compat ? 0.0 : 1e-12);
        const Eigen::VectorXd dw = w - W_.col(k);
        P.noalias() -= dw * gramC_.row(k);
        W_.col(k) = w;
    }
}

// Lambda_k grows with the distance from the element where component k is largest.
// With the Fast schedule (default mode) a component's centre moves to that element only if that
// does not raise the component's penalty sum_i Lambda_ki |c_i^(k)|, so this step never raises the
// objective. Following the maximum unconditionally lets the supports drift and the objective climb
// (splocs-cyl5k, default mode, K = 20: from iteration 6 on, with either component solver); the
// guard lowers the final objective on every case measured. The reference schedule (Admm) keeps the
// reference's rule.
void SplocsSolver::updateLambda() {
    const int K = k_, b = b_;
    // Block norms |c_i^(k)| (K x N) and, per component, the first element where it is largest
    // (as numpy's argmax).
    Eigen::MatrixXd blockNorm(K, n_);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n_; ++i) {
        const double* Ci = C_.data() + static_cast<Eigen::Index>(i) * b * K;
        for (int k = 0; k < K; ++k) {
            double e = 0;
            for (int j = 0; j < b; ++j) e += Ci[j * K + k] * Ci[j * K + k];
            blockNorm(k, i) = e;
        }
    }
    std::vector<int> idx(K, 0);
    std::vector<double> best(K, -1.0);
    for (int i = 0; i < n_; ++i)
        for (int k = 0; k < K; ++k)
            if (blockNorm(k, i) > best[k]) best[k] = blockNorm(k, i), idx[k] = i;
    const bool guarded = !p_.compat && !step_.isReference();
    // The distance fields of all candidate centres, in parallel (cached; centres rarely move).
    std::vector<const Eigen::VectorXd*> fields(K), current(K, nullptr);
    parallelFor(K, [&](int k) {
        fields[k] = &distances_(idx[k]);
        if (guarded && best[k] > 0 && idx[k] != centres_[k]) current[k] = &distances_(centres_[k]);
    });
    for (int k = 0; k < K; ++k) {
        if (current[k]) {
            double moved = 0, kept = 0;
            for (int i = 0; i < n_; ++i) {
                const double m = blockNorm(k, i);
                if (m == 0.0) continue;
                const double len = std::sqrt(m);
                moved += ramp((*fields[k])(i), p_.dMin, p_.dMax) * len;
                kept += ramp((*current[k])(i), p_.dMin, p_.dMax) * len;
            }
            if (moved > kept) {
                idx[k] = centres_[k];
                fields[k] = current[k];
            }
        }
        if (!p_.compat && best[k] > 0) centres_[k] = idx[k];
        const Eigen::VectorXd& d = *fields[k];
        for (int i = 0; i < n_; ++i) Lambda_(k, i) = p_.lambda * ramp(d(i), p_.dMin, p_.dMax);
    }
    if (islandsActive_) markIslands(blockNorm, best);
}

// Islands of each component: elements at >= 1% of its peak magnitude outside the connected region
// of such elements with the largest sum of magnitudes. They keep a prohibitive penalty (the component step then
// sets them to zero) for as long as the component's centre stays where it was when they were found.
void SplocsSolver::markIslands(const Eigen::MatrixXd& blockNorm, const std::vector<double>& best) {
    constexpr double kFraction = 0.01;
    const double penalty = 1e6 * std::max(1.0, p_.lambda);
    islandsGrew_ = false;
    std::vector<int> region(n_);
    std::vector<int> queue;
    for (int k = 0; k < k_; ++k) {
        if (islandCentres_[k] != centres_[k]) {
            islands_.row(k).setConstant(false);
            islandCentres_[k] = centres_[k];
        }
        if (best[k] > 0) {
            // Connected regions of elements at >= 1% of the peak; the one with the largest sum
            // of magnitudes is the component, the others are islands.
            const double threshold = kFraction * kFraction * best[k];  // blockNorm holds squared norms
            std::fill(region.begin(), region.end(), -1);
            std::vector<double> mass;
            for (int start = 0; start < n_; ++start) {
                if (region[start] >= 0 || blockNorm(k, start) < threshold) continue;
                const int r = static_cast<int>(mass.size());
                mass.push_back(0.0);
                queue.assign(1, start);
                region[start] = r;
                for (size_t head = 0; head < queue.size(); ++head) {
                    mass[r] += std::sqrt(blockNorm(k, queue[head]));
                    for (int j : (*adjacency_)[queue[head]])
                        if (region[j] < 0 && blockNorm(k, j) >= threshold) {
                            region[j] = r;
                            queue.push_back(j);
                        }
                }
            }
            const int main = static_cast<int>(std::max_element(mass.begin(), mass.end()) - mass.begin());
            for (int i = 0; i < n_; ++i)
                if (region[i] >= 0 && region[i] != main && !islands_(k, i)) {
                    islands_(k, i) = true;
                    islandsGrew_ = true;
                }
        }
        for (int i = 0; i < n_; ++i)
            if (islands_(k, i)) Lambda_(k, i) = penalty;
    }
}

void SplocsSolver::updateComponents() {
    const auto poll = [this] {
        ProgressInfo info{"component step", iterationsRun_ + 1, p_.iterations, 0.0, {}};
        info.pollOnly = true;
        reportProgress(progress_, info);
    };
    step_.run(X_, scale_, W_, Lambda_, b_, C_, U_, progress_ ? std::function<void()>(poll) : std::function<void()>());
    updateProducts();
}

double SplocsSolver::objective() const {
    const int K = k_, b = b_;
    // In fixed order (core/ordered_sum.h): a reduction clause sums in an order that depends on
    // the thread count, and the objective decides convergence.
    const double sparsity = orderedSum<double>(
        n_, orderedBlockCount(n_, 1024, 64), [] { return 0.0; },
        [&](std::int64_t i0, std::int64_t i1, double& sum) {
            for (std::int64_t i = i0; i < i1; ++i) {
                const double* Ci = C_.data() + static_cast<Eigen::Index>(i) * b * K;
                for (int k = 0; k < K; ++k) {
                    double e = 0;
                    for (int j = 0; j < b; ++j) e += Ci[j * K + k] * Ci[j * K + k];
                    sum += Lambda_(k, i) * std::sqrt(e);
                }
            }
        });
    // ||sX - WC||^2 = ||sX||^2 - 2 <W, sX C^T> + <W^T W, C C^T>
    const Eigen::MatrixXd WtW = W_.transpose() * W_;
    const double data = dataNormSq_ - 2.0 * W_.cwiseProduct(XCt_).sum() + WtW.cwiseProduct(gramC_).sum();
    return (data < 0 ? 0.0 : data) + sparsity;  // NaN stays NaN
}


SplocsResult solveSplocs(const Eigen::MatrixXd& X, int blockSize, const ElementDistances& distances,
                         const SplocsParams& params, const ProgressCallback& progress,
                         const ElementAdjacency* adjacency) {
    if (blockSize < 1 || X.cols() % blockSize != 0)
        throw ParameterError("the data matrix has " + std::to_string(X.cols()) + " columns, not a multiple of the block size " +
                             std::to_string(blockSize));
    if (X.rows() < 1) throw ParameterError("the data matrix has no frames");
    if (!X.allFinite()) throw InputError("the data matrix contains NaN or infinite values");
    validate(params, static_cast<int>(X.cols() / blockSize));
    SplocsSolver solver(X, blockSize, distances, params, progress, adjacency);
    return solver.run();
}

}  // namespace sdg
