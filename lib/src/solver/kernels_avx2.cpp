// The AVX2 + FMA build of the solver's kernels (kernels.h), used only when the CPU has
// both (checked at run time), so the library itself keeps the build's baseline instruction set.
//
// How it stays safe: every standard header is included before the target pragma, so no inline
// or template code shared with other translation units is compiled for AVX2 here; Eigen is
// included after it under another namespace name (SdgEigenAvx2), so none of its instantiations
// can be merged with the baseline ones by the linker; the interface is plain pointers.
#include "sparsedg/solver/kernels.h"

#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(SPARSEDG_NO_AVX2)

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cerrno>
#include <climits>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iosfwd>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>
#include <immintrin.h>
#include <malloc.h>
#include <mm_malloc.h>

#pragma GCC push_options
#pragma GCC target("avx2,fma")
// The target pragma does not define these; Eigen picks its packet types from them.
#ifndef __AVX2__
#define __SSE3__ 1
#define __SSSE3__ 1
#define __SSE4_1__ 1
#define __SSE4_2__ 1
#define __AVX__ 1
#define __AVX2__ 1
#define __FMA__ 1
#define SDG_DEFINED_AVX2_MACROS 1
#endif
#ifdef EIGEN_CORE_H
#error "kernels_avx2.cpp must not see the baseline Eigen"
#endif
#define Eigen SdgEigenAvx2
#include <Eigen/Core>

#define SDG_KERNELS_AVX2 1
namespace sdg::kernels::avx2 {
#include "kernels.inl"
bool compiled() { return true; }
}  // namespace sdg::kernels::avx2

#undef Eigen
#pragma GCC pop_options

#else

namespace sdg::kernels::avx2 {
bool compiled() { return false; }
void gemm(bool, bool, std::int64_t, std::int64_t, std::int64_t, double, const double*, std::int64_t, const double*,
          std::int64_t, double, double*, std::int64_t) {}
void admm(const AdmmArgs&) {}
void products(const ProductsArgs&) {}
}  // namespace sdg::kernels::avx2

#endif
