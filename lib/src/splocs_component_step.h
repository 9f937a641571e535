#pragma once
// The component (C) update of SPLOCS: min_C 1/2 ||X - W C||^2 + sum_ki Lambda_ki ||c_i^(k)||,
// solved by ADMM (METHOD.md section 5). Private to the solver.
#include <Eigen/Core>

#include "sparsedg/splocs_solver.h"

namespace sdg {

class ComponentStep {
public:
    explicit ComponentStep(const SplocsParams& params) : params_(params) {}
    // Updates C in place; U (the scaled dual) is kept across calls, as in the reference.
    void run(const Eigen::MatrixXd& X, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda, int blockSize,
             Eigen::MatrixXd& C, Eigen::MatrixXd& U) const;

private:
    SplocsParams params_;
};

// Z = blockwise shrink(V, lambda * scale): z = v * max(0, 1 - lambda scale / |v|) per b-block.
// compat: a zero block with lambda 0 gives NaN, as the reference's 0/0 does.
void shrinkBlocks(const Eigen::MatrixXd& V, const Eigen::MatrixXd& lambda, double scale, int blockSize, bool compat,
                  Eigen::MatrixXd& Z);

}  // namespace sdg
