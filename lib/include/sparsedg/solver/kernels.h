#pragma once
// The solver's dense kernels, compiled twice: for the baseline instruction set of the build and,
// in kernels_avx2.cpp, for AVX2 + FMA (used when the CPU has them; chosen at run time, so
// the library still runs on any x86-64). Plain pointers and sizes only: this header includes no
// Eigen, so that the AVX2 translation unit can use its own, renamed, copy of Eigen.
// All matrices are column-major.
#include <cstdint>

namespace sdg::kernels {

// The fused ADMM of the component step (component_step.h): for every chunk of elements,
// `steps` iterations of T = Z - U; Cw = base + scaledInverse T; Z = shrink(Cw + U); U += Cw - Z,
// with Z stored in C (Z = C at the start, C = Z at the end).
struct AdmmArgs {
    int K = 0, b = 0, N = 0, steps = 0;
    bool compat = false;
    const double* scaledInverse = nullptr;  // K x K: rho (W^T W + rho I)^-1
    const double* base = nullptr;           // K x bN: (W^T W + rho I)^-1 W^T (scale X)
    const double* lambda = nullptr;         // K x N
    double shrinkScale = 0;                 // 1 / rho
    double* C = nullptr;                    // K x bN
    double* U = nullptr;                    // K x bN
    // The K x K by K x chunk product in single precision (twice the throughput; its relative
    // error, about 1e-7, is far below the ADMM's own progress per step). Never in compat mode.
    bool singlePrecision = false;
    // Over-relaxation: the Z and U updates use alpha C + (1 - alpha) Z_old (1 = the reference).
    double relaxation = 1.0;
};

// Elements per chunk of admm(): a K x chunk matrix of about 128 KB, so that the chunk's Z, U,
// base and work matrices stay in the L2 cache while all steps run on it.
inline int admmChunkElements(int K, int b) {
    const int block = K * b > 1 ? K * b : 1;
    return 16384 / block > 1 ? 16384 / block : 1;
}

// The products the weight step and the objective need after C changes: XCt = scale X C^T (F x K)
// and gram = C C^T (K x K), summed over the non-zero K-row blocks of C only.
struct ProductsArgs {
    int F = 0, K = 0, b = 0, N = 0;
    double scale = 1;
    const double* X = nullptr;  // F x bN
    const double* C = nullptr;  // K x bN
    double* XCt = nullptr;      // F x K, out
    double* gram = nullptr;     // K x K, out
};

// out = alpha op(A) op(B) + beta out; op(A) is m x k, op(B) is k x n; lda, ldb, ldc leading dims.
void gemm(bool transposeA, bool transposeB, std::int64_t m, std::int64_t n, std::int64_t k, double alpha,
          const double* A, std::int64_t lda, const double* B, std::int64_t ldb, double beta, double* out, std::int64_t ldc);
void admm(const AdmmArgs& args);
void products(const ProductsArgs& args);

// Whether the AVX2 + FMA versions run (CPU support, unless switched off). setSimd(false) forces
// the baseline versions (tests and benchmarks compare them).
bool simdEnabled();
void setSimd(bool enabled);
const char* instructionSet();  // "AVX2+FMA" or "baseline" (SSE2)

// The two builds of the kernels (dispatching above picks one).
namespace baseline {
void gemm(bool, bool, std::int64_t, std::int64_t, std::int64_t, double, const double*, std::int64_t, const double*,
          std::int64_t, double, double*, std::int64_t);
void admm(const AdmmArgs& args);
void products(const ProductsArgs& args);
}  // namespace baseline
namespace avx2 {
bool compiled();  // false if this compiler could not build the AVX2 versions
void gemm(bool, bool, std::int64_t, std::int64_t, std::int64_t, double, const double*, std::int64_t, const double*,
          std::int64_t, double, double*, std::int64_t);
void admm(const AdmmArgs& args);
void products(const ProductsArgs& args);
}  // namespace avx2

}  // namespace sdg::kernels
