#include "sparsedg/io/make_sequence.h"

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/mesh_validation.h"

namespace sdg {

MeshSequence makeSequence(Triangles faces, std::vector<Positions> frames, std::vector<std::string> names) {
    if (frames.empty()) throw InputError("no frames");
    if (names.empty())
        for (size_t f = 0; f < frames.size(); ++f) names.push_back("frame " + std::to_string(f));
    if (names.size() != frames.size())
        throw InputError(std::to_string(names.size()) + " frame names for " + std::to_string(frames.size()) + " frames");
    for (size_t f = 0; f < frames.size(); ++f) {
        if (frames[f].rows() != frames[0].rows())
            throw InputError(names[f], 0, "has " + std::to_string(frames[f].rows()) + " vertices but " + names[0] + " has " +
                                              std::to_string(frames[0].rows()));
        for (Eigen::Index i = 0; i < frames[f].rows(); ++i)
            if (!frames[f].row(i).allFinite())
                throw InputError(names[f], 0, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
    // Only the reference needs the geometric checks: later frames may legitimately degenerate.
    validateReferenceMesh({frames[0], faces}, names[0]);
    MeshSequence sequence;
    sequence.faces = std::move(faces);
    sequence.frames = std::move(frames);
    sequence.frameNames = std::move(names);
    return sequence;
}

}  // namespace sdg
