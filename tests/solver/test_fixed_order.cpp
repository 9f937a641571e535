// Fixed-order sums (issue 30, item 5): the solver's kernels (GEMM, the products after a component
// step) and core/ordered_sum.h give the same bits with 1, 2 and 3 threads, in both builds of the
// kernels, and are still the products they stand for. Eigen's own threaded GEMM did not: with a
// depth above its blocking (about 320) one thread and two summed in different orders.
#include <catch2/catch.hpp>
#include <Eigen/Core>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "sparsedg/core/ordered_sum.h"
#include "sparsedg/core/thread_scope.h"
#include "sparsedg/solver/kernels.h"

using namespace sdg;

namespace {

bool sameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

// Both builds of the kernels when the CPU has AVX2 (the dispatching ones otherwise).
std::vector<bool> simdChoices() {
    const bool simd = kernels::simdEnabled();
    return simd ? std::vector<bool>{true, false} : std::vector<bool>{false};
}

}  // namespace

TEST_CASE("the solver's GEMM has the same bits with 1, 2 and 3 threads", "[fixedorder][kernels]") {
    // K x F by F x bN as the component step's base, with a depth above Eigen's blocking.
    const int m = 20, k = 1000, n = 3000;
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(m, k), B = Eigen::MatrixXd::Random(k, n);
    const Eigen::MatrixXd exact = 0.5 * A * B;
    const bool simd = kernels::simdEnabled();
    for (bool useSimd : simdChoices()) {
        kernels::setSimd(useSimd);
        INFO(kernels::instructionSet());
        std::vector<Eigen::MatrixXd> out;
        for (int threads : {1, 2, 3}) {
            const ThreadScope scope(threads);
            Eigen::MatrixXd o(m, n);
            kernels::gemm(false, false, m, n, k, 0.5, A.data(), m, B.data(), k, 0.0, o.data(), m);
            out.push_back(o);
        }
        CHECK(relativeDifference(out[0], exact) < 1e-13);
        CHECK(sameBits(out[0], out[1]));
        CHECK(sameBits(out[0], out[2]));
        // Transposed B (n x k stored) and beta = 1: the panels' offsets into B and out.
        const Eigen::MatrixXd Bt = B.transpose();
        std::vector<Eigen::MatrixXd> acc;
        for (int threads : {1, 2}) {
            const ThreadScope scope(threads);
            Eigen::MatrixXd o = Eigen::MatrixXd::Ones(m, n);
            kernels::gemm(false, true, m, n, k, 0.5, A.data(), m, Bt.data(), n, 1.0, o.data(), m);
            acc.push_back(o);
        }
        CHECK(relativeDifference(acc[0], (exact.array() + 1.0).matrix()) < 1e-13);
        CHECK(sameBits(acc[0], acc[1]));
    }
    kernels::setSimd(simd);
}

TEST_CASE("the products after a component step have the same bits with 1, 2 and 3 threads", "[fixedorder][kernels]") {
    // Sparse C as after a component step: zero blocks, and rows zero in some elements only.
    const int F = 40, K = 12, b = 9, N = 5000;
    const Eigen::MatrixXd X = Eigen::MatrixXd::Random(F, b * N);
    Eigen::MatrixXd C = Eigen::MatrixXd::Random(K, b * N);
    for (int i = 0; i < N; ++i)
        for (int r = 0; r < K; ++r)
            if ((i * 7 + r * 13) % 5 != 0) C.block(r, b * i, 1, b).setZero();
    const Eigen::MatrixXd XCt = 0.8 * X * C.transpose(), gram = C * C.transpose();
    const bool simd = kernels::simdEnabled();
    for (bool useSimd : simdChoices()) {
        kernels::setSimd(useSimd);
        INFO(kernels::instructionSet());
        std::vector<Eigen::MatrixXd> xct, g;
        for (int threads : {1, 2, 3, 2}) {
            const ThreadScope scope(threads);
            Eigen::MatrixXd outX(F, K), outG(K, K);
            kernels::ProductsArgs a;
            a.F = F, a.K = K, a.b = b, a.N = N, a.scale = 0.8, a.X = X.data(), a.C = C.data();
            a.XCt = outX.data(), a.gram = outG.data();
            kernels::products(a);
            xct.push_back(outX);
            g.push_back(outG);
        }
        CHECK(relativeDifference(xct[0], XCt) < 1e-13);
        CHECK(relativeDifference(g[0], gram) < 1e-13);
        for (size_t r = 1; r < xct.size(); ++r) {
            INFO("run " << r);
            CHECK(sameBits(xct[0], xct[r]));
            CHECK(sameBits(g[0], g[r]));
        }
    }
    kernels::setSimd(simd);
}

TEST_CASE("orderedSum adds the blocks' partials in block order whatever the thread count", "[fixedorder]") {
    // Terms of very different sizes, so that another order of the additions changes the bits.
    const int n = 100000;
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = (i % 3 == 0 ? 1e8 : 1e-3) * (1.0 + 1e-3 * (i % 97));
    const int blocks = orderedBlockCount(n, 1024, 64);
    CHECK(blocks == 64);
    CHECK(orderedBlockCount(100, 1024, 64) == 1);
    CHECK(orderedBlockCount(0, 1024, 64) == 1);
    // The same sum formed serially: each block in index order, then the blocks in order.
    double serial = 0;
    for (int blk = 0; blk < blocks; ++blk) {
        double part = 0;
        for (std::int64_t i = orderedBlockBegin(n, blocks, blk); i < orderedBlockBegin(n, blocks, blk + 1); ++i) part += x[i];
        serial = blk == 0 ? part : serial + part;
    }
    for (int threads : {1, 2, 3}) {
        const ThreadScope scope(threads);
        const double sum = orderedSum<double>(n, blocks, [] { return 0.0; }, [&](std::int64_t i0, std::int64_t i1, double& s) {
            for (std::int64_t i = i0; i < i1; ++i) s += x[i];
        });
        INFO(threads << " threads");
        CHECK(std::memcmp(&sum, &serial, sizeof sum) == 0);
    }
    // An exception in a block reaches the caller.
    CHECK_THROWS_AS(orderedSum<double>(n, blocks, [] { return 0.0; },
                                       [](std::int64_t i0, std::int64_t, double&) {
                                           if (i0 > 0) throw std::runtime_error("block");
                                       }),
                    std::runtime_error);
}
