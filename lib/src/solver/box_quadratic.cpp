#include "sparsedg/solver/box_quadratic.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

namespace sdg {

Eigen::VectorXd boxQuadratic(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                             const Eigen::VectorXd& hi) {
    const int n = static_cast<int>(b.size());
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    bool bounded = false;
    for (int i = 0; i < n; ++i) bounded |= std::isfinite(lo(i)) || std::isfinite(hi(i));
    if (!bounded) return a.ldlt().solve(-b);
    std::vector<int> state(n, 0);  // 0 free, -1 at lo, +1 at hi
    for (int guard = 0; guard < 20 * n + 20; ++guard) {
        std::vector<int> free;
        for (int i = 0; i < n; ++i)
            if (state[i] == 0) free.push_back(i);
        const int m = static_cast<int>(free.size());
        Eigen::VectorXd candidate = x;
        if (m > 0) {
            Eigen::MatrixXd aff(m, m);
            Eigen::VectorXd rhs(m);
            for (int r = 0; r < m; ++r) {
                rhs(r) = -b(free[r]);
                for (int i = 0; i < n; ++i)
                    if (state[i] != 0) rhs(r) -= a(free[r], i) * x(i);
                for (int c = 0; c < m; ++c) aff(r, c) = a(free[r], free[c]);
            }
            const Eigen::VectorXd solution = aff.ldlt().solve(rhs);
            for (int r = 0; r < m; ++r) candidate(free[r]) = solution(r);
        }
        // Walk towards the candidate until the first bound.
        double step = 1.0;
        int blocking = -1;
        for (int i : free) {
            const double d = candidate(i) - x(i);
            if (d > 0 && x(i) + d > hi(i) && (hi(i) - x(i)) / d < step) step = (hi(i) - x(i)) / d, blocking = i;
            if (d < 0 && x(i) + d < lo(i) && (lo(i) - x(i)) / d < step) step = (lo(i) - x(i)) / d, blocking = i;
        }
        for (int i : free) x(i) += step * (candidate(i) - x(i));
        if (blocking >= 0) {
            const bool upper = candidate(blocking) > x(blocking) || x(blocking) >= hi(blocking);
            state[blocking] = upper ? 1 : -1;
            x(blocking) = upper ? hi(blocking) : lo(blocking);
            continue;
        }
        // At the minimum of the free subspace: release the bound whose multiplier has the wrong sign.
        const Eigen::VectorXd gradient = a * x + b;
        int release = -1;
        double worst = 0;
        for (int i = 0; i < n; ++i) {
            const double pull = state[i] < 0 ? -gradient(i) : state[i] > 0 ? gradient(i) : 0.0;
            if (pull > worst) worst = pull, release = i;
        }
        if (release < 0) break;
        state[release] = 0;
    }
    return x;
}

}  // namespace sdg
