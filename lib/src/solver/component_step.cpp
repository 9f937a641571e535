#include "sparsedg/solver/component_step.h"

#include "sparsedg/solver/kernels.h"

#include <Eigen/Cholesky>
#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace sdg {

namespace {
// Cancellation checks per component step: about 0.05 s apart on ict-facehead at K = 100.
constexpr int kPollSlices = 16;
constexpr int kChunksPerThread = 16;
}  // namespace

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

ComponentStep::ComponentStep(const SplocsParams& params)
    : params_(params), reference_(usesReferenceSchedule(params)) {}

int ComponentStep::steps() const { return reference_ ? params_.admmIterations : (params_.admmIterations + 1) / 2; }

void ComponentStep::run(const Eigen::MatrixXd& X, double scale, const Eigen::MatrixXd& W, const Eigen::MatrixXd& lambda,
                        int b, Eigen::MatrixXd& C, Eigen::MatrixXd& U, const std::function<void()>& poll) {
    const auto start = std::chrono::steady_clock::now();
    const int K = static_cast<int>(W.cols());
    const int N = static_cast<int>(C.cols() / b);
    const double rho = params_.rho;
    // (W^T W + rho I)^-1 once; each ADMM step is then one K x K by K x bN product.
    Eigen::MatrixXd G = W.transpose() * W;
    G.diagonal().array() += rho;
    const Eigen::MatrixXd inverse = G.llt().solve(Eigen::MatrixXd::Identity(K, K));
    // base = (W^T W + rho I)^-1 W^T (scale X): one K x F by F x bN product.
    const Eigen::MatrixXd left = (scale * inverse) * W.transpose();
    base_.resize(K, C.cols());
    kernels::gemm(false, false, K, C.cols(), X.rows(), 1.0, left.data(), K, X.data(), X.rows(), 0.0, base_.data(), K);
    const Eigen::MatrixXd scaledInverse = rho * inverse;
    kernels::AdmmArgs a;
    a.K = K, a.b = b, a.N = N, a.steps = steps(), a.compat = params_.compat;
    a.scaledInverse = scaledInverse.data(), a.base = base_.data(), a.lambda = lambda.data(), a.shrinkScale = 1.0 / rho;
    a.C = C.data(), a.U = U.data();
    a.singlePrecision = !reference_ && !params_.compat;
    a.relaxation = relaxation();
    // With a poll: slices of whole chunks (the chunks of one call over all elements), at least
    // kChunksPerThread chunks per thread each so that the threads' shares stay balanced.
    int perSlice = N;
    if (poll) {
        const int perChunk = kernels::admmChunkElements(K, b);
        const int chunks = (N + perChunk - 1) / perChunk;
        perSlice = perChunk * std::max(kChunksPerThread * omp_get_max_threads(), (chunks + kPollSlices - 1) / kPollSlices);
    }
    for (int e0 = 0; e0 < N; e0 += perSlice) {
        kernels::AdmmArgs slice = a;
        const std::int64_t first = static_cast<std::int64_t>(K) * b * e0;
        slice.N = std::min(perSlice, N - e0);
        slice.base = a.base + first, slice.C = a.C + first, slice.U = a.U + first;
        slice.lambda = a.lambda + static_cast<std::int64_t>(K) * e0;
        kernels::admm(slice);
        if (poll) poll();
    }
    stats_ = ComponentStepStats();
    stats_.elements = N;
    stats_.innerIterations = a.steps;
    stats_.productFlops = 2.0 * K * static_cast<double>(X.rows()) * static_cast<double>(X.cols());
    stats_.usefulFlops = static_cast<double>(a.steps) * (2.0 * K * K + 8.0 * K) * static_cast<double>(C.cols());
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sdg
