// libFuzzer target for the result-file reader (io/result_file.h): the bytes are an HDF5 file held
// in memory (HDF5's core driver with a file image, loadDecompositionFromMemory), read as a
// SparseDG result with every check of loadDecomposition. Every input must either load into a
// decomposition whose parts fit together or throw sdg::InputError; any other exception, a
// sanitizer report or a broken invariant is a bug. Build and run with tests/fuzz/run_fuzz.sh; the
// seeds (tests/fuzz/corpus/result_file) are small result files of versions 2 and 3.
#include <cstdint>
#include <cstdlib>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/result_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const sdg::Decomposition d = sdg::loadDecompositionFromMemory(data, size, "fuzz.h5");
        const Eigen::Index V = d.reference.rows();
        if (d.faces.rows() > 0 && (d.faces.minCoeff() < 0 || d.faces.maxCoeff() >= V)) std::abort();
        if (d.solution.weights.cols() != d.componentCount() || d.solution.components.rows() != d.componentCount()) std::abort();
        if (!sdg::surfaceInconsistency(d.surface, V, d.faces).empty()) std::abort();
        if (!d.poses.empty() && d.poses.componentCount() != d.componentCount()) std::abort();
    } catch (const sdg::InputError&) {
        // Rejected input: the expected outcome for most fuzz data.
    }
    return 0;
}
