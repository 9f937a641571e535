// Decomposes a tiny two-frame grid through the installed library and prints the component count.
#include <sparsedg/decompose/decomposition.h>
#include <sparsedg/io/make_sequence.h>
#include <sparsedg/pipeline/decompose.h>

#include <cstdio>

int main() {
    const int n = 6;
    sdg::Positions rest((n + 1) * (n + 1), 3);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) rest.row(j * (n + 1) + i) << double(i) / n, double(j) / n, 0.0;
    sdg::Triangles faces(2 * n * n, 3);
    for (int j = 0, k = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i;
            faces.row(k++) << a, a + 1, a + n + 2;
            faces.row(k++) << a, a + n + 2, a + n + 1;
        }
    sdg::Positions bent = rest;
    bent.col(2) = 0.2 * rest.col(0).array().square();
    const sdg::MeshSequence seq = sdg::makeSequence(faces, {rest, bent}, {"rest", "bent"});
    sdg::DecompositionSettings settings;
    settings.solver.components = 2;
    const sdg::Decomposition d = sdg::decompose(seq, settings);
    std::printf("components %d\n", d.componentCount());
    return d.componentCount() == 2 ? 0 : 1;
}
