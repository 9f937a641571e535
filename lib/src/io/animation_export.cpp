#include "sparsedg/io/animation_export.h"

#include <filesystem>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/pose/frame_reproduction.h"

namespace sdg {

void exportAnimation(const std::string& folder, const Triangles& faces, const Surface& surface, const std::vector<Positions>& frames,
                     const ProgressCallback& progress) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::u8path(folder);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw Error("cannot create the folder " + folder + (ec ? ": " + ec.message() : std::string()));
    const int count = static_cast<int>(frames.size());
    for (int f = 0; f < count; ++f) {
        writeObj((dir / numberedObjName("frame", f, count)).u8string(), frames[static_cast<size_t>(f)], faces, surface,
                 "SparseDG reconstruction of frame " + std::to_string(f) + " (input units)");
        reportProgress(progress, {"export", f + 1, count, 0.0, {}});
    }
}

void exportAnimation(const std::string& folder, const PoseModel& model, const ProgressCallback& progress) {
    exportAnimation(folder, model.decomposition().faces, model.decomposition().surface, reproduceFrames(model), progress);
}

}  // namespace sdg
