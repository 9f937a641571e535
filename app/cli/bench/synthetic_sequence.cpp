#include "bench/synthetic_sequence.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/make_sequence.h"

namespace sdg::cli::bench {

MeshSequence syntheticSequence(int triangles, int frames, unsigned seed) {
    if (triangles < 8 || frames < 2) throw ParameterError("--synthetic needs at least 8 triangles and 2 frames");
    const double aspect = 0.75;
    const int ny = std::max(1, static_cast<int>(std::sqrt(triangles * aspect / 2.0)));
    const int nx = std::max(1, triangles / (2 * ny));
    // The triangles the cells do not make (fewer than 2 ny), one ear per boundary edge: below
    // the bottom edges, then above the top ones (2 nx >= 2 ny edges for this aspect).
    const int extra = triangles - 2 * nx * ny;
    if (extra > 2 * nx) throw ParameterError("--synthetic: " + std::to_string(triangles) + " triangles do not fit the grid");
    const int V = (nx + 1) * (ny + 1) + extra;
    Positions ref(V, 3);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) ref.row(j * (nx + 1) + i) << static_cast<double>(i) / nx, aspect * j / ny, 0.0;
    Triangles faces(triangles, 3);
    int f = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
            faces.row(f++) << a, b, d;
            faces.row(f++) << a, d, c;
        }
    for (int e = 0; e < extra; ++e) {
        const int v = (nx + 1) * (ny + 1) + e;
        if (e < nx) {  // below bottom edge e, whose cell runs it e -> e+1: (e+1, e, v)
            ref.row(v) << (e + 0.5) / nx, -0.5 * aspect / ny, 0.0;
            faces.row(f++) << e + 1, e, v;
        } else {  // above top edge i, whose cell runs it i+1 -> i: (i, i+1, v)
            const int i = e - nx, top = ny * (nx + 1) + i;
            ref.row(v) << (i + 0.5) / nx, aspect + 0.5 * aspect / ny, 0.0;
            faces.row(f++) << top, top + 1, v;
        }
    }
    // Bumps: centre, radius, and per frame an amplitude from a few random sinusoids.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int bumps = 24;
    struct Bump {
        double x, y, r, freq[3], phase[3], amp, twist;
    };
    std::vector<Bump> bs;
    for (int k = 0; k < bumps; ++k) {
        Bump b{};
        b.x = u(rng), b.y = aspect * u(rng), b.r = 0.06 + 0.12 * u(rng);
        for (int t = 0; t < 3; ++t) b.freq[t] = 0.5 + 3.0 * u(rng), b.phase[t] = 6.283 * u(rng);
        b.amp = 0.02 + 0.06 * u(rng), b.twist = 0.5 * (u(rng) - 0.5);
        bs.push_back(b);
    }
    std::vector<Positions> out(frames);
    out[0] = ref;
#pragma omp parallel for schedule(static)
    for (int fr = 1; fr < frames; ++fr) {
        const double time = static_cast<double>(fr) / frames;
        Positions x = ref;
        for (const Bump& b : bs) {
            double a = 0;
            for (int t = 0; t < 3; ++t) a += std::sin(6.283 * b.freq[t] * time + b.phase[t]);
            a = std::max(0.0, a / 3.0);  // active part of the time only: local in space and time
            if (a == 0) continue;
            for (int v = 0; v < V; ++v) {
                const double dx = ref(v, 0) - b.x, dy = ref(v, 1) - b.y;
                const double r2 = (dx * dx + dy * dy) / (b.r * b.r);
                if (r2 >= 1) continue;
                const double fall = (1 - r2) * (1 - r2);
                const double angle = b.twist * a * fall;
                x(v, 0) += std::cos(angle) * dx - std::sin(angle) * dy - dx;
                x(v, 1) += std::sin(angle) * dx + std::cos(angle) * dy - dy;
                x(v, 2) += b.amp * a * fall;
            }
        }
        out[fr] = x;
    }
    std::vector<std::string> names;
    for (int fr = 0; fr < frames; ++fr) names.push_back("synthetic frame " + std::to_string(fr));
    return makeSequence(std::move(faces), std::move(out), std::move(names));
}

}  // namespace sdg::cli::bench
