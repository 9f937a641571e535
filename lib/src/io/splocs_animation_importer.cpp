#include "sparsedg/io/splocs_animation_importer.h"

#include "sparsedg/io/result_file.h"

namespace sdg {

Importer splocsAnimationImporter() {
    Importer importer;
    importer.name = "Reference SPLOCS animation";
    importer.extensions = {".h5", ".hdf5"};
    importer.canRead = [](const std::string& path) { return isHdf5File(path) && !isResultFile(path); };
    importer.read = [](const std::string& path, const ImportOptions&, const ProgressCallback& progress) {
        reportProgress(progress, {"loading", 1, 1, 0.0, path});
        return loadSplocsAnimation(path);
    };
    return importer;
}

}  // namespace sdg
