// The kernels of kernels.h. Included, inside namespace sdg::kernels::baseline or
// sdg::kernels::avx2, by kernels.cpp and kernels_avx2.cpp; `Eigen` is the
// including file's Eigen (a renamed copy in the AVX2 build). Not a header of its own.

using Stride = Eigen::OuterStride<>;
using ConstMap = Eigen::Map<const Eigen::MatrixXd, 0, Stride>;
using MutableMap = Eigen::Map<Eigen::MatrixXd, 0, Stride>;

// One product on columns [c0, c0 + w) of out: Eigen, on the calling thread.
static void gemmPanel(bool transposeA, bool transposeB, std::int64_t m, std::int64_t w, std::int64_t k, double alpha,
                      const double* A, std::int64_t lda, const double* B, std::int64_t ldb, double beta, double* out,
                      std::int64_t ldc) {
    MutableMap O(out, m, w, Stride(ldc));
    const ConstMap a(A, transposeA ? k : m, transposeA ? m : k, Stride(lda));
    const ConstMap bm(B, transposeB ? w : k, transposeB ? k : w, Stride(ldb));
    if (beta == 0.0)
        O.setZero();
    else if (beta != 1.0)
        O *= beta;
    if (transposeA && transposeB)
        O.noalias() += alpha * a.transpose() * bm.transpose();
    else if (transposeA)
        O.noalias() += alpha * a.transpose() * bm;
    else if (transposeB)
        O.noalias() += alpha * a * bm.transpose();
    else
        O.noalias() += alpha * a * bm;
}

// Output columns in panels whose width depends on the sizes only, one thread per panel. Eigen's
// own threading (off: EIGEN_DONT_PARALLELIZE) blocks the inner dimension differently with one
// thread than with several, so its sums changed with the thread count (issue 30, item 5); a
// panel's columns get the same blocking, hence the same bits, whoever computes them.
void gemm(bool transposeA, bool transposeB, std::int64_t m, std::int64_t n, std::int64_t k, double alpha,
          const double* A, std::int64_t lda, const double* B, std::int64_t ldb, double beta, double* out, std::int64_t ldc) {
    std::int64_t width = std::max<std::int64_t>(256, (n + 63) / 64);
    width = (width + 7) / 8 * 8;  // whole groups of Eigen's register-blocked columns
    const std::int64_t panels = n > 0 ? (n + width - 1) / width : 0;
    const bool threaded = panels > 1 && static_cast<double>(m) * static_cast<double>(n) * static_cast<double>(k) > 1e6;
#pragma omp parallel for schedule(dynamic, 1) if (threaded)
    for (std::int64_t p = 0; p < panels; ++p) {
        const std::int64_t c0 = p * width, w = std::min(width, n - c0);
        gemmPanel(transposeA, transposeB, m, w, k, alpha, A, lda, transposeB ? B + c0 : B + c0 * ldb, ldb, beta, out + c0 * ldc,
                  ldc);
    }
}

// One element of the ADMM step: z = v max(0, 1 - lambda scale / |v|) per row of the K x b
// block v = c + u; then u += c - z.
static void shrinkElement(int K, int b, bool compat, double scale, const double* __restrict lam,
                          const double* __restrict c, double* __restrict z, double* __restrict u, double* __restrict norm,
                          double* __restrict factor) {
    for (int k = 0; k < K; ++k) norm[k] = 0.0;
    for (int j = 0; j < b; ++j) {
        const double* cj = c + static_cast<std::int64_t>(j) * K;
        const double* uj = u + static_cast<std::int64_t>(j) * K;
        for (int k = 0; k < K; ++k) {
            const double v = cj[k] + uj[k];
            norm[k] += v * v;
        }
    }
    // len = 0 gives t / len = inf (factor 0) or, for t = 0, NaN (factor 0; compat: NaN as the reference).
    // Explicit vectors: std::sqrt's errno handling keeps the compiler from vectorising this loop.
    // max(y, 0) returns its second operand for NaN, as "0 < y ? y : 0" does; results are identical.
    int k0 = 0;
#if defined(SDG_KERNELS_AVX2)
    {
        const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd(), s = _mm256_set1_pd(scale);
        for (; k0 + 4 <= K; k0 += 4) {
            const __m256d t = _mm256_mul_pd(_mm256_loadu_pd(lam + k0), s);
            const __m256d y = _mm256_sub_pd(one, _mm256_div_pd(t, _mm256_sqrt_pd(_mm256_loadu_pd(norm + k0))));
            _mm256_storeu_pd(factor + k0, _mm256_max_pd(y, zero));
        }
    }
#elif defined(__SSE2__)
    {
        const __m128d one = _mm_set1_pd(1.0), zero = _mm_setzero_pd(), s = _mm_set1_pd(scale);
        for (; k0 + 2 <= K; k0 += 2) {
            const __m128d t = _mm_mul_pd(_mm_loadu_pd(lam + k0), s);
            const __m128d y = _mm_sub_pd(one, _mm_div_pd(t, _mm_sqrt_pd(_mm_loadu_pd(norm + k0))));
            _mm_storeu_pd(factor + k0, _mm_max_pd(y, zero));
        }
    }
#endif
    for (int k = k0; k < K; ++k) {
        const double y = 1.0 - (lam[k] * scale) / std::sqrt(norm[k]);
        factor[k] = 0.0 < y ? y : 0.0;
    }
    if (compat) {
        // Only zero blocks can give the reference's 0/0; their norm is exactly 0.
        bool anyZero = false;
        for (int k = 0; k < K; ++k) anyZero |= norm[k] == 0.0;
        if (anyZero)
            for (int k = 0; k < K; ++k)
                if (norm[k] == 0.0 && lam[k] * scale == 0.0) factor[k] = std::numeric_limits<double>::quiet_NaN();
    }
    for (int j = 0; j < b; ++j) {
        const double* cj = c + static_cast<std::int64_t>(j) * K;
        double* zj = z + static_cast<std::int64_t>(j) * K;
        double* uj = u + static_cast<std::int64_t>(j) * K;
        for (int k = 0; k < K; ++k) {
            const double v = (cj[k] + uj[k]) * factor[k];
            zj[k] = v;
            uj[k] += cj[k] - v;
        }
    }
}

void admm(const AdmmArgs& args) {
    const int K = args.K, b = args.b, N = args.N, steps = args.steps;
    const bool compat = args.compat;
    const double shrinkScale = args.shrinkScale;
    const ConstMap scaledInverse(args.scaledInverse, K, K, Stride(K));
    // Every ADMM step is column-local: run all steps on one chunk of elements, then the next.
    const int perChunk = admmChunkElements(K, b);
    const int chunks = (N + perChunk - 1) / perChunk;
    const std::int64_t cols = static_cast<std::int64_t>(b) * N;
#pragma omp parallel
    {
        Eigen::MatrixXd T(K, static_cast<Eigen::Index>(perChunk) * b), Cw(K, static_cast<Eigen::Index>(perChunk) * b);
        Eigen::MatrixXf Tf, Cf, inverseF;
        if (args.singlePrecision) {
            Tf.resize(K, static_cast<Eigen::Index>(perChunk) * b);
            Cf.resize(K, static_cast<Eigen::Index>(perChunk) * b);
            inverseF = scaledInverse.cast<float>();
        }
        std::vector<double> norm(K), factor(K);
        MutableMap Call(args.C, K, cols, Stride(K)), Uall(args.U, K, cols, Stride(K));
        const ConstMap Ball(args.base, K, cols, Stride(K));
#pragma omp for schedule(static)
        for (int ch = 0; ch < chunks; ++ch) {
            const int e0 = ch * perChunk, e1 = std::min(N, e0 + perChunk);
            const Eigen::Index c0 = static_cast<Eigen::Index>(b) * e0, w = static_cast<Eigen::Index>(b) * (e1 - e0);
            auto Z = Call.middleCols(c0, w);
            auto Uc = Uall.middleCols(c0, w);
            const auto Bc = Ball.middleCols(c0, w);
            auto Tc = T.leftCols(w);
            auto Cc = Cw.leftCols(w);
            double* const zData = args.C + c0 * K;
            double* const uData = args.U + c0 * K;
            const double* const cData = Cw.data();
            for (int it = 0; it < steps; ++it) {
                const double alpha = args.relaxation;
                if (args.singlePrecision) {
                    auto Tfc = Tf.leftCols(w);
                    auto Cfc = Cf.leftCols(w);
                    Tfc = (Z - Uc).template cast<float>();
                    Cfc.noalias() = inverseF * Tfc;
                    if (alpha != 1.0)  // one pass: C, then alpha C + (1 - alpha) Z_old
                        Cc = alpha * (Bc + Cfc.template cast<double>()) + (1.0 - alpha) * Z;
                    else
                        Cc = Bc + Cfc.template cast<double>();
                } else {
                    Tc = Z - Uc;
                    Cc = Bc;
                    Cc.noalias() += scaledInverse * Tc;
                    if (alpha != 1.0) Cc = alpha * Cc + (1.0 - alpha) * Z;
                }
                // Z = blockwise shrink(C + U, lambda / rho); U += C - Z.
                for (int e = 0; e < e1 - e0; ++e) {
                    const std::int64_t first = static_cast<std::int64_t>(b) * e * K;
                    shrinkElement(K, b, compat, shrinkScale, args.lambda + static_cast<std::int64_t>(e0 + e) * K, cData + first,
                                  zData + first, uData + first, norm.data(), factor.data());
                }
            }
        }
    }
}

// Fixed-order sums (issue 30, item 5): the elements fall into blocks whose boundaries depend on
// N, F and K only; one thread forms a block's partial products in element order, and the
// partials are added in block order afterwards, so the bits do not depend on the thread count or
// on timing. (Adding them in an ordered region instead made every hand-over a wake-up: 50 times
// slower on a loaded machine.)
void products(const ProductsArgs& args) {
    const int F = args.F, K = args.K, b = args.b, N = args.N;
    MutableMap XCt(args.XCt, F, K, Stride(F)), gram(args.gram, K, K, Stride(K));
    // At most 64 blocks of at least 64 elements, their partials (F x K and K x K) within about
    // 128 MB, but at least 4 (the per-thread partials this replaces took threads x F x K).
    const std::int64_t partialSize = std::max<std::int64_t>(1, static_cast<std::int64_t>(F + K) * K);
    const int byMemory = static_cast<int>(std::max<std::int64_t>(4, (std::int64_t{1} << 24) / partialSize));
    const int blocks = std::max(1, std::min({N / 64, 64, byMemory}));
    std::vector<Eigen::MatrixXd> xcs(static_cast<size_t>(blocks)), gcs(static_cast<size_t>(blocks));
#pragma omp parallel if (blocks > 1)
    {
        std::vector<int> rows;
        rows.reserve(K);
        std::vector<char> nonzero(K);
        std::vector<double> cm(static_cast<size_t>(K) * b);  // the non-zero rows, row-major m x b
#pragma omp for schedule(dynamic, 1)
        for (int block = 0; block < blocks; ++block) {
            Eigen::MatrixXd& xc = xcs[static_cast<size_t>(block)];
            Eigen::MatrixXd& gc = gcs[static_cast<size_t>(block)];
            xc.setZero(F, K);
            gc.setZero(K, K);
            const int i0 = static_cast<int>(static_cast<std::int64_t>(N) * block / blocks);
            const int i1 = static_cast<int>(static_cast<std::int64_t>(N) * (block + 1) / blocks);
            for (int i = i0; i < i1; ++i) {
                const double* Ci = args.C + static_cast<std::int64_t>(i) * b * K;
                for (int k = 0; k < K; ++k) nonzero[k] = 0;
                for (int j = 0; j < b; ++j)
                    for (int k = 0; k < K; ++k) nonzero[k] |= Ci[j * K + k] != 0.0;
                rows.clear();
                for (int k = 0; k < K; ++k)
                    if (nonzero[k]) rows.push_back(k);
                if (rows.empty()) continue;
                const int m = static_cast<int>(rows.size());
                for (int q = 0; q < m; ++q)
                    for (int j = 0; j < b; ++j) cm[static_cast<size_t>(q) * b + j] = Ci[j * K + rows[q]];
                const double* Xi = args.X + static_cast<std::int64_t>(i) * b * F;
                for (int q = 0; q < m; ++q) {
                    double* out = xc.data() + static_cast<std::int64_t>(rows[q]) * F;
                    const double* cq = &cm[static_cast<size_t>(q) * b];
                    for (int j = 0; j < b; ++j) {
                        const double v = cq[j];
                        if (v == 0.0) continue;
                        const double* xj = Xi + static_cast<std::int64_t>(j) * F;
                        for (int f = 0; f < F; ++f) out[f] += v * xj[f];
                    }
                    double* g = gc.data() + static_cast<std::int64_t>(rows[q]) * K;
                    for (int q2 = 0; q2 <= q; ++q2) {
                        const double* c2 = &cm[static_cast<size_t>(q2) * b];
                        double sum = 0;
                        for (int j = 0; j < b; ++j) sum += cq[j] * c2[j];
                        g[rows[q2]] += sum;  // upper triangle of column rows[q] (rows[q2] <= rows[q])
                    }
                }
            }
        }
    }
    // In block order. On the calling thread: a second worksharing loop would make every thread wait
    // for the slowest at one more barrier (tens of ms on a loaded machine), for at most
    // blocks x (F + K) x K additions.
    XCt = xcs[0];
    gram = gcs[0];
    for (int block = 1; block < blocks; ++block) {
        XCt += xcs[static_cast<size_t>(block)];
        gram += gcs[static_cast<size_t>(block)];
    }
    XCt *= args.scale;
    gram.template triangularView<Eigen::StrictlyLower>() = gram.transpose();
}
