#pragma once
// The component (C) update of SPLOCS: min_C 1/2 ||s X - W C||^2 + sum_ki Lambda_ki ||c_i^(k)||
// (METHOD.md section 5), the data scaled by s = 1/std(X). Private to the solver (and its
// benchmark and tests).
//
// Two solvers of the same sub-problem:
// - Admm: the reference schedule. admmIterations steps of
//   C = (W^T W + rho I)^-1 (W^T X + rho (Z - U)), Z = shrink(C + U, Lambda/rho), U += C - Z,
//   with Z = C at the start and C = Z at the end, U kept across calls. Every step is column-local,
//   so the step runs all its iterations on one cache-sized chunk of elements before the next
//   chunk (one pass over memory per call, no full-size temporaries).
// - Fast: the sub-problem separates over elements (N group lassos of K groups of size b with the
//   shared Gram matrix W^T W). Per element: block coordinate descent over the rows that are
//   non-zero (the active set), warm-started from the current C, each row update the exact
//   minimiser in that row; rows outside the active set are checked against the optimality
//   condition ||(W^T X - W^T W C)_k|| <= Lambda_k and added when they violate it. Elements whose
//   C block is zero and passes that check (outside every support) cost O(K b).
#include <Eigen/Core>
#include <cstdint>

#include "sparsedg/splocs_solver.h"

namespace sdg {

struct ComponentStepStats {
    double innerIterations = 0;   // Admm: steps; Fast: coordinate sweeps per element that needed work (mean)
    double maxInnerIterations = 0;  // Fast: the most sweeps any element needed
    double usefulFlops = 0;       // flops of the inner iterations as performed (excluding the W^T X product)
    double productFlops = 0;      // the K x F x bN product W^T X (both solvers need it)
    std::int64_t activeElements = 0;  // Fast: elements that were not screened out
    std::int64_t elements = 0;
    double seconds = 0;           // wall time of the last call
};

class ComponentStep {
public:
    explicit ComponentStep(const SplocsParams& params);
    // X: the unscaled data (F x bN); the sub-problem uses scale * X. Updates C in place; U (the
    // scaled dual of ADMM) is kept across calls, as in the reference (unused by Fast).
    void run(const Eigen::MatrixXd& X, double scale, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda,
             int blockSize, Eigen::MatrixXd& C, Eigen::MatrixXd& U);
    const ComponentStepStats& stats() const { return stats_; }
    bool usesAdmm() const { return admm_; }

    // Fast solver: an element's sweeps stop when no row changed by more than `tolerance` times the
    // largest row, or after maxSweeps sweeps (0: admmIterations, the reference's inner count).
    double tolerance = 1e-6;
    int maxSweeps = 0;

private:
    void runAdmm(const Eigen::MatrixXd& X, double scale, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda, int b,
                 Eigen::MatrixXd& C, Eigen::MatrixXd& U, bool singlePrecision = false);
    void runFast(const Eigen::MatrixXd& X, double scale, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda, int b,
                 Eigen::MatrixXd& C);

    SplocsParams params_;
    bool admm_;
    ComponentStepStats stats_;
    Eigen::MatrixXd base_;  // K x bN work matrix, kept to avoid reallocating it every call
};

// Z = blockwise shrink(V, lambda * scale): z = v * max(0, 1 - lambda scale / |v|) per b-block.
// compat: a zero block with lambda 0 gives NaN, as the reference's 0/0 does.
void shrinkBlocks(const Eigen::MatrixXd& V, const Eigen::MatrixXd& lambda, double scale, int blockSize, bool compat,
                  Eigen::MatrixXd& Z);

}  // namespace sdg
