#include "splocs_component_step.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace sdg {

void shrinkBlocks(const Eigen::MatrixXd& V, const Eigen::MatrixXd& lambda, double scale, int b, bool compat,
                  Eigen::MatrixXd& Z) {
    const int K = static_cast<int>(V.rows());
    const int N = static_cast<int>(V.cols()) / b;
    Z.resize(V.rows(), V.cols());
#pragma omp parallel
    {
        Eigen::VectorXd norm(K), factor(K);
#pragma omp for schedule(static)
        for (int i = 0; i < N; ++i) {
            // Column-major: the K entries of one coordinate are contiguous, so accumulate per column.
            norm.setZero();
            for (int j = 0; j < b; ++j) norm += V.col(b * i + j).cwiseAbs2();
            for (int k = 0; k < K; ++k) {
                const double len = std::sqrt(norm(k));
                const double t = lambda(k, i) * scale;
                if (len > 0)
                    factor(k) = std::max(0.0, 1.0 - t / len);
                else
                    factor(k) = (compat && t == 0) ? std::numeric_limits<double>::quiet_NaN() : 0.0;
            }
            for (int j = 0; j < b; ++j) Z.col(b * i + j) = V.col(b * i + j).cwiseProduct(factor);
        }
    }
}

void ComponentStep::run(const Eigen::MatrixXd& X, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda, int b,
                        Eigen::MatrixXd& C, Eigen::MatrixXd& U) const {
    const int K = static_cast<int>(W.cols());
    const double rho = params_.rho;
    // (W^T W + rho I)^-1 once; each ADMM step is then one K x K by K x bN product.
    Eigen::MatrixXd G = W.transpose() * W;
    G.diagonal().array() += rho;
    const Eigen::MatrixXd inverse = G.llt().solve(Eigen::MatrixXd::Identity(K, K));
    const Eigen::MatrixXd base = inverse * (W.transpose() * X);
    Eigen::MatrixXd Z = C, V(C.rows(), C.cols());
    const Eigen::MatrixXd scaledInverse = rho * inverse;
    for (int it = 0; it < params_.admmIterations; ++it) {
        V = Z - U;
        C = base;
        C.noalias() += scaledInverse * V;
        V = C + U;
        shrinkBlocks(V, lambda, 1.0 / rho, b, params_.compat, Z);
        U += C - Z;
    }
    C = Z;
}

}  // namespace sdg
