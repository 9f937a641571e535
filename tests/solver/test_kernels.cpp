// The solver's dense kernels (solver/kernels.h): the baseline build against plain Eigen, and the
// AVX2 + FMA build (kernels_avx2.cpp) against the baseline on the same random data; the run-time
// switch between them.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <random>
#include <string>

#include "sparsedg/solver/component_step.h"  // shrinkBlocks, the plain block shrink
#include "sparsedg/solver/kernels.h"

using namespace sdg;

namespace {

double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).norm() / std::max(1e-300, b.norm());
}

// One ADMM sub-problem's inputs: random W (F x K) and X (F x bN), and penalties of which some
// are zero and some large enough to zero whole blocks.
struct Admm {
    int K, b, N;
    Eigen::MatrixXd scaledInverse, base, lambda;
    double rho = 10;
};

Admm admmProblem(int F, int K, int b, int N, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Eigen::MatrixXd W = Eigen::MatrixXd::NullaryExpr(F, K, [&] { return u(rng); });
    const Eigen::MatrixXd X = Eigen::MatrixXd::NullaryExpr(F, static_cast<Eigen::Index>(b) * N, [&] { return g(rng); });
    Admm p{K, b, N, {}, {}, {}};
    Eigen::MatrixXd G = W.transpose() * W;
    G.diagonal().array() += p.rho;
    const Eigen::MatrixXd inverse = G.llt().solve(Eigen::MatrixXd::Identity(K, K));
    p.scaledInverse = p.rho * inverse;
    p.base = inverse * (W.transpose() * X);
    p.lambda = Eigen::MatrixXd::NullaryExpr(K, N, [&] { const double x = u(rng); return x < 0.2 ? 0.0 : 20 * x; });
    return p;
}

kernels::AdmmArgs argsOf(const Admm& p, int steps, Eigen::MatrixXd& C, Eigen::MatrixXd& U) {
    kernels::AdmmArgs a;
    a.K = p.K, a.b = p.b, a.N = p.N, a.steps = steps;
    a.scaledInverse = p.scaledInverse.data(), a.base = p.base.data(), a.lambda = p.lambda.data();
    a.shrinkScale = 1.0 / p.rho;
    a.C = C.data(), a.U = U.data();
    return a;
}

// The steps kernels.h describes, one matrix at a time.
void plainAdmm(const Admm& p, int steps, double relaxation, Eigen::MatrixXd& C, Eigen::MatrixXd& U) {
    Eigen::MatrixXd Z = C, Cw, V;
    for (int it = 0; it < steps; ++it) {
        Cw = p.base + p.scaledInverse * (Z - U);
        Cw = relaxation * Cw + (1 - relaxation) * Z;
        V = Cw + U;
        shrinkBlocks(V, p.lambda, 1.0 / p.rho, p.b, false, Z);
        U += Cw - Z;
    }
    C = Z;
}

}  // namespace

TEST_CASE("the baseline ADMM kernel is the plain loop, over-relaxed or not", "[kernels]") {
    // N above one chunk (admmChunkElements) so that several chunks run.
    const Admm p = admmProblem(20, 8, 9, 600, 3);
    REQUIRE(p.N > kernels::admmChunkElements(p.K, p.b));
    for (double relaxation : {1.0, 1.6}) {
        INFO("relaxation " << relaxation);
        Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p.K, p.b * p.N), U = C, Cp = C, Up = C;
        kernels::AdmmArgs a = argsOf(p, 7, C, U);
        a.relaxation = relaxation;
        kernels::baseline::admm(a);
        plainAdmm(p, 7, relaxation, Cp, Up);
        CHECK(relativeDifference(C, Cp) < 1e-12);
        CHECK(relativeDifference(U, Up) < 1e-12);
        CHECK((C.array() == 0).count() > 0);  // the shrink zeroed some blocks: the test sees it
    }
}

TEST_CASE("AVX2 and baseline kernels agree", "[kernels][simd]") {
    if (!kernels::avx2::compiled()) {
        WARN("the AVX2 kernels were not compiled: only the baseline kernels are tested");
        return;
    }
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
        WARN("no AVX2 + FMA on this CPU: only the baseline kernels are tested");
        return;
    }
    const Admm p = admmProblem(30, 12, 9, 700, 21);
    for (bool single : {false, true}) {
        INFO("single precision " << single);
        Eigen::MatrixXd Cv = Eigen::MatrixXd::Zero(p.K, p.b * p.N), Uv = Cv, Cb = Cv, Ub = Cv;
        kernels::AdmmArgs a = argsOf(p, 10, Cv, Uv);
        a.singlePrecision = single;
        a.relaxation = single ? 1.6 : 1.0;  // as the Fast schedule runs it
        kernels::avx2::admm(a);
        a.C = Cb.data(), a.U = Ub.data();
        kernels::baseline::admm(a);
        // Double precision: round-off (FMA rounds differently); single-precision products: ~1e-7.
        CHECK(relativeDifference(Cv, Cb) < (single ? 1e-5 : 1e-12));
        CHECK(relativeDifference(Uv, Ub) < (single ? 1e-5 : 1e-12));
    }

    // The products, with a zero row and zero blocks that the kernels skip.
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    const Eigen::MatrixXd X = Eigen::MatrixXd::NullaryExpr(30, 6300, [&] { return g(rng); });
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(12, 6300);
    C.middleCols(900, 1800) = Eigen::MatrixXd::NullaryExpr(12, 1800, [&] { return g(rng); });
    C.row(3).setZero();
    kernels::ProductsArgs pa;
    Eigen::MatrixXd XCtV(30, 12), gramV(12, 12), XCtB(30, 12), gramB(12, 12);
    pa.F = 30, pa.K = 12, pa.b = 9, pa.N = 700, pa.scale = 0.8, pa.X = X.data(), pa.C = C.data();
    pa.XCt = XCtV.data(), pa.gram = gramV.data();
    kernels::avx2::products(pa);
    pa.XCt = XCtB.data(), pa.gram = gramB.data();
    kernels::baseline::products(pa);
    const Eigen::MatrixXd XCt = 0.8 * X * C.transpose(), gram = C * C.transpose();
    CHECK(relativeDifference(XCtV, XCt) < 1e-13);
    CHECK(relativeDifference(XCtB, XCt) < 1e-13);
    CHECK(relativeDifference(gramV, gram) < 1e-13);
    CHECK(relativeDifference(gramB, gram) < 1e-13);

    // gemm in every transpose combination, with a beta that keeps part of the output.
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(37, 53), B = Eigen::MatrixXd::Random(53, 101),
                          start = Eigen::MatrixXd::Random(37, 101);
    const Eigen::MatrixXd At = A.transpose(), Bt = B.transpose();
    const Eigen::MatrixXd expected = 1.5 * A * B - 0.5 * start;
    for (bool ta : {false, true})
        for (bool tb : {false, true}) {
            INFO("transpose A " << ta << ", B " << tb);
            const Eigen::MatrixXd& a = ta ? At : A;
            const Eigen::MatrixXd& b = tb ? Bt : B;
            Eigen::MatrixXd Ov = start, Ob = start;
            kernels::avx2::gemm(ta, tb, 37, 101, 53, 1.5, a.data(), a.rows(), b.data(), b.rows(), -0.5, Ov.data(), 37);
            kernels::baseline::gemm(ta, tb, 37, 101, 53, 1.5, a.data(), a.rows(), b.data(), b.rows(), -0.5, Ob.data(), 37);
            CHECK(relativeDifference(Ov, expected) < 1e-14);
            CHECK(relativeDifference(Ob, expected) < 1e-14);
        }
}

TEST_CASE("the run-time switch picks the baseline or the AVX2 build", "[kernels][simd]") {
    const bool initially = kernels::simdEnabled();
    const Admm p = admmProblem(10, 6, 3, 300, 9);
    auto run = [&](void (*kernel)(const kernels::AdmmArgs&)) {
        Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p.K, p.b * p.N), U = C;
        kernel(argsOf(p, 5, C, U));
        return C;
    };
    kernels::setSimd(false);
    CHECK_FALSE(kernels::simdEnabled());
    CHECK(std::string(kernels::instructionSet()).rfind("baseline", 0) == 0);
    CHECK(run(kernels::admm) == run(kernels::baseline::admm));  // the same code: bit for bit
    kernels::setSimd(true);
    if (kernels::simdEnabled()) {
        CHECK(std::string(kernels::instructionSet()) == "AVX2+FMA");
        CHECK(run(kernels::admm) == run(kernels::avx2::admm));
    }
    kernels::setSimd(initially);
    CHECK(kernels::simdEnabled() == initially);
}
