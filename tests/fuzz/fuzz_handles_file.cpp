// libFuzzer target for the handles file of `sparsedg fit --handles` (io/handles_file.h), for a
// mesh of 1000 vertices. Every input must either parse into distinct in-range vertices with
// finite targets or throw sdg::InputError; any other exception, a sanitizer report or a broken
// invariant is a bug. Build and run with tests/fuzz/run_fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/handles_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    constexpr int kVertices = 1000;
    try {
        const sdg::VertexTargets t = sdg::parseHandles(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt", kVertices);
        if (t.vertices.empty() || t.positions.rows() != static_cast<Eigen::Index>(t.vertices.size()) || !t.positions.allFinite()) std::abort();
        std::vector<bool> seen(kVertices, false);
        for (int v : t.vertices) {
            if (v < 0 || v >= kVertices || seen[static_cast<size_t>(v)]) std::abort();
            seen[static_cast<size_t>(v)] = true;
        }
    } catch (const sdg::InputError&) {
    }
    return 0;
}
