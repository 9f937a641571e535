// The kernels of splocs_kernels.h. Included, inside namespace sdg::kernels::baseline or
// sdg::kernels::avx2, by splocs_kernels.cpp and splocs_kernels_avx2.cpp; `Eigen` is the
// including file's Eigen (a renamed copy in the AVX2 build). Not a header of its own.

using Stride = Eigen::OuterStride<>;
using ConstMap = Eigen::Map<const Eigen::MatrixXd, 0, Stride>;
using MutableMap = Eigen::Map<Eigen::MatrixXd, 0, Stride>;

void gemm(bool transposeA, bool transposeB, std::int64_t m, std::int64_t n, std::int64_t k, double alpha,
          const double* A, std::int64_t lda, const double* B, std::int64_t ldb, double beta, double* out, std::int64_t ldc) {
    MutableMap O(out, m, n, Stride(ldc));
    const ConstMap a(A, transposeA ? k : m, transposeA ? m : k, Stride(lda));
    const ConstMap bm(B, transposeB ? n : k, transposeB ? k : n, Stride(ldb));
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

// One element of the ADMM step: z = v max(0, 1 - lambda scale / |v|) per row of the K x b
// block v = c + u; then u += c - z.
static void shrinkElement(int K, int b, bool compat, double scale,
                                                                     const double* __restrict lam, const double* __restrict c,
                                                                     double* __restrict z, double* __restrict u,
                                                                     double* __restrict norm, double* __restrict factor) {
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
    static const int chunkDoubles = std::getenv("SDG_CHUNK") ? std::atoi(std::getenv("SDG_CHUNK")) : 4096;  // TEMP
    const int K = args.K, b = args.b, N = args.N, steps = args.steps;
    const bool compat = args.compat;
    const double shrinkScale = args.shrinkScale;
    const ConstMap scaledInverse(args.scaledInverse, K, K, Stride(K));
    // Every ADMM step is column-local: run all steps on one chunk of elements (a K x chunk
    // matrix of about 32 KB, so the chunk's Z, U, base and work matrices stay in cache), then
    // the next chunk.
    const int perChunk = std::max(1, chunkDoubles / std::max(1, K * b));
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
                if (args.singlePrecision) {
                    auto Tfc = Tf.leftCols(w);
                    auto Cfc = Cf.leftCols(w);
                    Tfc = (Z - Uc).template cast<float>();
                    Cfc.noalias() = inverseF * Tfc;
                    Cc = Bc + Cfc.template cast<double>();
                } else {
                    Tc = Z - Uc;
                    Cc = Bc;
                    Cc.noalias() += scaledInverse * Tc;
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

// BS: the block size at compile time (0: args.b at run time).
template <int BS>
FastTotals fastBlocks(const FastArgs& args) {
    const int b = BS > 0 ? BS : args.b;
    const int K = args.K, N = args.N;
    const double* G = args.G;
    std::vector<double> diag(K);
    for (int k = 0; k < K; ++k) diag[k] = G[static_cast<std::int64_t>(k) * K + k];
    const double tol2 = args.tolerance * args.tolerance;
    const int maxSweeps = args.maxSweeps;
    double sweepsSum = 0, sweepsMax = 0, flops = 0;
    std::int64_t active = 0;
#pragma omp parallel reduction(+ : sweepsSum, flops, active) reduction(max : sweepsMax)
    {
        // Per element: the active rows A (m of them) in compact arrays with leading dimension K:
        // cA, gA (m x b: the rows of C_i and of the gradient B_i - G C_i), GA (m x m: G[A, A]).
        const size_t Kb = static_cast<size_t>(K) * b;
        std::vector<double> cA(Kb), gA(Kb), gFull(Kb), GA(static_cast<size_t>(K) * K);
        std::vector<int> A;
        A.reserve(K);
        std::vector<char> inA(K, 0);
        double r[BS > 0 ? BS : 64], delta[4 * (BS > 0 ? BS : 64)];  // delta: the changes of a group of 4 rows
        std::vector<double> rDyn, deltaDyn;
        double* rp = r;
        double* dp = delta;
        if (BS == 0 && b > 64) {
            rDyn.resize(b), deltaDyn.resize(4 * static_cast<size_t>(b));
            rp = rDyn.data(), dp = deltaDyn.data();
        }
#pragma omp for schedule(dynamic, 32)
        for (int i = 0; i < N; ++i) {
            double* Ci = args.C + static_cast<std::int64_t>(i) * b * K;  // K x b
            const double* Bi = args.B + static_cast<std::int64_t>(i) * b * K;
            const double* lam = args.lambda + static_cast<std::int64_t>(i) * K;
            A.clear();
            for (int k = 0; k < K; ++k) {
                bool nonzero = false;
                for (int j = 0; j < b; ++j) nonzero |= Ci[j * K + k] != 0.0;
                if (nonzero) {
                    const int q = static_cast<int>(A.size());
                    for (int j = 0; j < b; ++j) cA[j * K + q] = Ci[j * K + k];
                    A.push_back(k);
                    inA[k] = 1;
                }
            }
            if (A.empty()) {
                // C_i = 0 is optimal iff ||(W^T X)_k|| <= Lambda_k for every live row.
                bool zeroOptimal = true;
                for (int k = 0; k < K && zeroOptimal; ++k) {
                    if (!(diag[k] > 0)) continue;
                    double n2 = 0;
                    for (int j = 0; j < b; ++j) n2 += Bi[j * K + k] * Bi[j * K + k];
                    zeroOptimal = n2 <= lam[k] * lam[k];
                }
                flops += 2.0 * K * b;
                if (zeroOptimal) continue;
            }
            ++active;
            int sweeps = 0;
            for (int pass = 0;; ++pass) {
                int m = static_cast<int>(A.size());
                // The gradient of every row: gFull = B_i - G[:, A] C_A.
                std::copy(Bi, Bi + Kb, gFull.begin());
                for (int q = 0; q < m; ++q) {
                    const double* Gq = G + static_cast<std::int64_t>(A[q]) * K;
                    for (int j = 0; j < b; ++j) {
                        const double v = cA[j * K + q];
                        if (v == 0.0) continue;
                        double* gj = &gFull[static_cast<size_t>(j) * K];
                        for (int k = 0; k < K; ++k) gj[k] -= Gq[k] * v;
                    }
                }
                flops += 2.0 * K * b * m;
                // Rows at zero that violate optimality join the active set.
                bool added = false;
                for (int k = 0; k < K; ++k) {
                    if (inA[k] || !(diag[k] > 0)) continue;
                    double n2 = 0;
                    for (int j = 0; j < b; ++j) n2 += gFull[j * K + k] * gFull[j * K + k];
                    if (n2 > lam[k] * lam[k]) {
                        for (int j = 0; j < b; ++j) cA[j * K + m] = 0.0;
                        A.push_back(k);
                        inA[k] = 1;
                        ++m;
                        added = true;
                    }
                }
                if ((pass > 0 && !added) || m == 0 || sweeps >= maxSweeps) break;
                // G[A, A] with leading dimension m, so that it stays in the L1 cache.
                for (int q2 = 0; q2 < m; ++q2) {
                    const double* Gq = G + static_cast<std::int64_t>(A[q2]) * K;
                    double* GAq = &GA[static_cast<size_t>(q2) * m];
                    for (int q = 0; q < m; ++q) GAq[q] = Gq[A[q]];
                }
                for (int j = 0; j < b; ++j)
                    for (int q = 0; q < m; ++q) gA[j * K + q] = gFull[j * K + A[q]];
                // Sweeps over the active rows, each row set to its exact minimiser (Gauss-Seidel).
                // Rows go in groups of up to 4: a row first takes the changes of the earlier rows
                // of its group into its own gradient (a few numbers), and the group's changes then
                // reach all gradients in one rank-4 update, 4 multiply-adds per gradient entry
                // loaded instead of 1. The same arithmetic as one row at a time, up to round-off.
                while (sweeps < maxSweeps) {
                    ++sweeps;
                    double change = 0, size = 0;
                    for (int p0 = 0; p0 < m; p0 += 4) {
                        const int group = std::min(4, m - p0);
                        for (int t = 0; t < group; ++t) {
                            const int p = p0 + t, k = A[p];
                            const double gkk = diag[k];
                            double* dt = dp + t * b;
                            double d2 = 0, n2 = 0;
                            if (gkk > 0) {
                                double r2 = 0;
                                for (int j = 0; j < b; ++j) {
                                    double gj = gA[j * K + p];
                                    for (int s = 0; s < t; ++s) gj -= GA[static_cast<size_t>(p0 + s) * m + p] * dp[s * b + j];
                                    rp[j] = gj + gkk * cA[j * K + p];
                                    r2 += rp[j] * rp[j];
                                }
                                const double len = std::sqrt(r2);
                                const double f = len > lam[k] ? (1.0 - lam[k] / len) / gkk : 0.0;
                                for (int j = 0; j < b; ++j) {
                                    const double v = rp[j] * f;
                                    dt[j] = v - cA[j * K + p];
                                    d2 += dt[j] * dt[j];
                                    n2 += v * v;
                                }
                            } else {
                                // A dead component (W_k = 0): only the penalty depends on c_k.
                                for (int j = 0; j < b; ++j) {
                                    dt[j] = -cA[j * K + p];
                                    d2 += dt[j] * dt[j];
                                }
                            }
                            for (int j = 0; j < b; ++j) cA[j * K + p] += dt[j];
                            change = std::max(change, d2);
                            size = std::max(size, n2);
                        }
                        const double* G0 = &GA[static_cast<size_t>(p0) * m];
                        for (int j = 0; j < b; ++j) {
                            double* gj = &gA[static_cast<size_t>(j) * K];
                            if (group == 4) {
                                const double d0 = dp[j], d1 = dp[b + j], d2 = dp[2 * b + j], d3 = dp[3 * b + j];
                                if (d0 == 0.0 && d1 == 0.0 && d2 == 0.0 && d3 == 0.0) continue;
                                const double *G1 = G0 + m, *G2 = G1 + m, *G3 = G2 + m;
                                for (int q = 0; q < m; ++q) gj[q] -= G0[q] * d0 + G1[q] * d1 + G2[q] * d2 + G3[q] * d3;
                            } else {
                                for (int t = 0; t < group; ++t) {
                                    const double dj = dp[t * b + j];
                                    if (dj == 0.0) continue;
                                    const double* Gt = G0 + static_cast<size_t>(t) * m;
                                    for (int q = 0; q < m; ++q) gj[q] -= Gt[q] * dj;
                                }
                            }
                        }
                    }
                    flops += static_cast<double>(m) * (2.0 * b * m + 10.0 * b);
                    if (change <= tol2 * size) break;
                }
                // Rows that went to zero leave the active set (the next check may bring them back).
                int kept = 0;
                for (int q = 0; q < m; ++q) {
                    bool nonzero = false;
                    for (int j = 0; j < b; ++j) nonzero |= cA[j * K + q] != 0.0;
                    if (!nonzero) {
                        inA[A[q]] = 0;
                        continue;
                    }
                    if (kept != q)
                        for (int j = 0; j < b; ++j) cA[j * K + kept] = cA[j * K + q];
                    A[kept++] = A[q];
                }
                A.resize(kept);
            }
            for (size_t t = 0; t < Kb; ++t) Ci[t] = 0.0;
            for (size_t q = 0; q < A.size(); ++q) {
                inA[A[q]] = 0;
                for (int j = 0; j < b; ++j) Ci[j * K + A[q]] = cA[j * K + q];
            }
            sweepsSum += sweeps;
            sweepsMax = std::max(sweepsMax, static_cast<double>(sweeps));
        }
    }
    FastTotals t;
    t.sweeps = sweepsSum;
    t.maxSweeps = sweepsMax;
    t.flops = flops;
    t.active = active;
    return t;
}

FastTotals fast(const FastArgs& args) {
    if (args.b == 3) return fastBlocks<3>(args);
    if (args.b == 9) return fastBlocks<9>(args);
    return fastBlocks<0>(args);
}

void products(const ProductsArgs& args) {
    const int F = args.F, K = args.K, b = args.b, N = args.N;
    MutableMap XCt(args.XCt, F, K, Stride(F)), gram(args.gram, K, K, Stride(K));
    XCt.setZero();
    gram.setZero();
#pragma omp parallel
    {
        Eigen::MatrixXd xc = Eigen::MatrixXd::Zero(F, K), gc = Eigen::MatrixXd::Zero(K, K);
        std::vector<int> rows;
        rows.reserve(K);
        std::vector<char> nonzero(K);
        std::vector<double> cm(static_cast<size_t>(K) * b);  // the non-zero rows, row-major m x b
#pragma omp for schedule(dynamic, 64) nowait
        for (int i = 0; i < N; ++i) {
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
#pragma omp critical(sdg_kernels_products)
        {
            XCt += xc;
            gram += gc;
        }
    }
    XCt *= args.scale;
    gram.template triangularView<Eigen::StrictlyLower>() = gram.transpose();
}
