#pragma once
// The importer of the reference SPLOCS tool's animation file: HDF5 with `verts` (F x N x 3) and
// `tris` (M x 3, 0-based). A SparseDG result is HDF5 too, often with the same extension: it is
// told apart by content (io/result_file.h: isResultFile), never by name.
#include "sparsedg/io/importer.h"

namespace sdg {

// For the registry (io/importer.h): ".h5" and ".hdf5" files that are HDF5 but not SparseDG
// results (a file without `verts` or `tris` then fails with the missing dataset named).
Importer splocsAnimationImporter();

}  // namespace sdg
