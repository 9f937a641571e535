#include "sparsedg/core/memory_estimate.h"

#include <unistd.h>

#include <cstdio>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

std::uint64_t estimateDecompositionBytes(int frames, int elements, int b, int components, int vertices) {
    const std::uint64_t F = frames, N = elements, K = components, V = vertices;
    // Checked against the peaks `sparsedg bench` prints (a little above both): ict-facehead
    // K = 100, 832 MB measured, 1.1 GB estimated; the Face-size synthetic sequence K = 50, 2.5 GB
    // measured, 2.6 GB estimated.
    const std::uint64_t data = F * b * N;            // X (the residual is never formed)
    const std::uint64_t admm = 6 * K * b * N;        // C (= Z), U, base, work chunks, the result and its copy
    const std::uint64_t lambda = K * N;              // per-element penalties
    const std::uint64_t geodesics = 2 * K * N + 60 * (N + V);  // cached distance fields, factors
    return 8 * (data + admm + lambda + geodesics) + F * V * 3 * 8;
}

std::uint64_t availableMemoryBytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size) : 0;
}

void checkMemory(std::uint64_t bytes) {
    const std::uint64_t available = availableMemoryBytes();
    if (available > 0 && bytes > available * 8 / 10) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "this decomposition needs about %.1f GB of memory, more than the %.1f GB this machine can spare; "
                      "use fewer components (K) or frames",
                      bytes / 1e9, available * 0.8 / 1e9);
        throw ParameterError(text);
    }
}

}  // namespace sdg
