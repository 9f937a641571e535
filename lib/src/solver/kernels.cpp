// The baseline build of the solver's kernels and the run-time choice between it and the AVX2
// build (kernels.h).
#include "sparsedg/solver/kernels.h"

#include <Eigen/Core>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

namespace sdg::kernels {

namespace baseline {
#include "kernels.inl"
}  // namespace baseline

namespace {

bool cpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

std::atomic<bool>& simdSwitch() {
    static std::atomic<bool> enabled{avx2::compiled() && cpuHasAvx2()};
    return enabled;
}

}  // namespace

bool simdEnabled() { return simdSwitch().load(std::memory_order_relaxed); }

void setSimd(bool enabled) { simdSwitch().store(enabled && avx2::compiled() && cpuHasAvx2()); }

const char* instructionSet() { return simdEnabled() ? "AVX2+FMA" : "baseline"; }

void gemm(bool ta, bool tb, std::int64_t m, std::int64_t n, std::int64_t k, double alpha, const double* A, std::int64_t lda,
          const double* B, std::int64_t ldb, double beta, double* out, std::int64_t ldc) {
    if (simdEnabled())
        avx2::gemm(ta, tb, m, n, k, alpha, A, lda, B, ldb, beta, out, ldc);
    else
        baseline::gemm(ta, tb, m, n, k, alpha, A, lda, B, ldb, beta, out, ldc);
}

void admm(const AdmmArgs& args) {
    if (simdEnabled())
        avx2::admm(args);
    else
        baseline::admm(args);
}

void products(const ProductsArgs& args) {
    if (simdEnabled())
        avx2::products(args);
    else
        baseline::products(args);
}

}  // namespace sdg::kernels
