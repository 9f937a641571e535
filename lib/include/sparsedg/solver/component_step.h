#pragma once
// The component (C) update of SPLOCS: ADMM on min_C 1/2 ||s X - W C||^2 + sum_ki Lambda_ki ||c_i^(k)||
// (docs/method.md section 5), the data scaled by s = 1/std(X). One stage of SplocsSolver
// (splocs_stages.h).
//
// ADMM steps: C = (W^T W + rho I)^-1 (W^T X + rho (Z - U)), Z = shrink(C + U, Lambda/rho),
// U += C - Z, with Z = C at the start and C = Z at the end, U kept across calls. Every step is
// column-local, so a call runs all its steps on one cache-sized chunk of elements before the
// next chunk (one pass over memory per call, no full-size temporaries; kernels.inl).
//
// Two schedules of it (SplocsParams::componentSolver):
// - Admm, the reference: admmIterations steps in double precision, exactly as the reference.
// - Fast: half the steps (rounded up), over-relaxed (the Z and U updates use
//   alpha C + (1 - alpha) Z_old, alpha = 1.8), with the K x K by K x bN product in single
//   precision. The same sub-problem and the same fixed point; together with the guarded centre
//   update of the solver (splocs_solver.cpp, updateLambda) it ends with a lower objective than the
//   reference schedule on every case measured (tests/solver/test_component_step.cpp).
#include <Eigen/Core>
#include <cstdint>
#include <functional>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/solver/splocs_params.h"

namespace sdg {

struct ComponentStepStats {
    double innerIterations = 0;   // ADMM steps done
    double usefulFlops = 0;       // flops of the steps as performed (the product in float counts the same)
    double productFlops = 0;      // the K x F by F x bN product that forms the right-hand side
    std::int64_t elements = 0;
    double seconds = 0;           // wall time of the last call
};

class ComponentStep {
public:
    explicit ComponentStep(const SplocsParams& params);
    // X: the unscaled data (F x bN); the sub-problem uses scale * X. Updates C in place; U (the
    // scaled dual) is kept across calls, as in the reference.
    // `poll`, when given, is called a few times per call between slices of elements (whole
    // chunks, so the result is the same); it may throw to cancel.
    void run(const Eigen::MatrixXd& X, double scale, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda,
             int blockSize, Eigen::MatrixXd& C, Eigen::MatrixXd& U, const std::function<void()>& poll = {});
    const ComponentStepStats& stats() const { return stats_; }
    bool isReference() const { return reference_; }  // the reference schedule (Admm)
    int steps() const;
    double relaxation() const { return reference_ ? 1.0 : 1.8; }

private:
    SplocsParams params_;
    bool reference_;
    ComponentStepStats stats_;
    Eigen::MatrixXd base_;  // K x bN right-hand side, kept to avoid reallocating it every call
};

// Z = blockwise shrink(V, lambda * scale): z = v * max(0, 1 - lambda scale / |v|) per b-block.
// compat: a zero block with lambda 0 gives NaN, as the reference's 0/0 does. (The plain version
// of what the ADMM kernel does per element; the tests compare them.)
void shrinkBlocks(const Eigen::MatrixXd& V, const Eigen::MatrixXd& lambda, double scale, int blockSize, bool compat,
                  Eigen::MatrixXd& Z);

}  // namespace sdg
