// Several sequences as one training set, io/training_set.h.
#include "sparsedg/io/training_set.h"

#include <filesystem>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/importer.h"

namespace sdg {

std::string sequenceName(const std::string& path) {
    std::filesystem::path p = std::filesystem::u8path(path);
    // "a/b/" names b, not the empty component after the separator.
    while (p.has_relative_path() && p.filename().empty()) p = p.parent_path();
    const std::string name = p.filename().u8string();
    return name.empty() || name == "." ? path : name;
}

MeshSequence concatenateSequences(std::vector<MeshSequence> parts, const std::vector<std::string>& origins) {
    if (parts.empty()) throw InputError("no sequences to train on");
    if (origins.size() != parts.size())
        throw ParameterError(std::to_string(origins.size()) + " origins for " + std::to_string(parts.size()) + " sequences");
    if (parts.size() == 1 && parts[0].sequences.empty()) return std::move(parts[0]);
    MeshSequence set;
    set.faces = parts[0].faces;
    set.framesPerSecond = parts[0].framesPerSecond;  // the rate of the first, as its frame 0 is the reference
    set.surface = parts[0].surface;  // the first's surface, as its frame 0 is the reference
    const int vertices = parts[0].vertexCount();
    for (size_t i = 0; i < parts.size(); ++i) {
        MeshSequence& part = parts[i];
        if (part.vertexCount() != vertices)
            throw InputError(origins[i], 0, "has " + std::to_string(part.vertexCount()) + " vertices but " + origins[0] +
                                                " has " + std::to_string(vertices) + ": the sequences of a training set share one mesh");
        if (part.faces.rows() != set.faces.rows() || part.faces != set.faces)
            throw InputError(origins[i], 0, "has other faces than " + origins[0] + " (" + std::to_string(part.triangleCount()) +
                                                " and " + std::to_string(set.triangleCount()) +
                                                " triangles): the sequences of a training set share one connectivity");
        const int first = set.frameCount();
        if (part.sequences.empty()) {
            SequenceRange range;
            range.name = sequenceName(origins[i]);
            range.origin = origins[i];
            range.firstFrame = first;
            range.frameCount = part.frameCount();
            set.sequences.push_back(range);
        } else {
            for (SequenceRange range : part.sequences) {
                range.firstFrame += first;
                set.sequences.push_back(range);
            }
        }
        for (Positions& frame : part.frames) set.frames.push_back(std::move(frame));
        for (std::string& name : part.frameNames) set.frameNames.push_back(std::move(name));
    }
    return set;
}

MeshSequence loadTrainingSet(const std::vector<std::string>& paths, const ProgressCallback& progress,
                             const ImportOptions& options) {
    std::vector<MeshSequence> parts;
    for (const std::string& path : paths) parts.push_back(loadSequence(path, progress, options));
    return concatenateSequences(std::move(parts), paths);
}

}  // namespace sdg
