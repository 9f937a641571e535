#pragma once
// A small dense quadratic programme with box bounds, the step of the weight fit (fit/weight_fit.h):
// min 1/2 x^T A x + b^T x subject to lo <= x <= hi (lo <= 0 <= hi), A symmetric positive
// definite, by a primal active set started from x = 0 (feasible). Unbounded (every lo -inf,
// every hi +inf): the plain solve of A x = -b.
#include <Eigen/Core>

namespace sdg {

Eigen::VectorXd boxQuadratic(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                             const Eigen::VectorXd& hi);

}  // namespace sdg
