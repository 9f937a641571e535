// The importers the registry starts with (io/importer.h). Apart from importer.cpp so that the
// registry, which every importer's header includes, includes no importer: no include circle.
#include "sparsedg/io/assimp_importer.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/splocs_files.h"

namespace sdg {

// The built-in importers, in the order the registry asks them. A new format is one entry here
// (its importer in its own file).
ImporterRegistry::ImporterRegistry() : importers_{frameFolderImporter(), splocsAnimationImporter(), assimpImporter()} {}

}  // namespace sdg
