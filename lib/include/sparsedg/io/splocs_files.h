#pragma once
// The reference SPLOCS tool's HDF5 files (Neumann et al. 2013's scripts): its animation file,
// read and written, and its components file, written; and the importer of the animation file. A
// SparseDG result is HDF5 too, often with the same extension: it is told apart by content
// (io/result_file.h: isResultFile), never by name.
#include <string>

#include "sparsedg/core/mesh.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/io/importer.h"

namespace sdg {

// The animation file: `verts` F x N x 3, `tris` M x 3 (0-based). Throws InputError naming the
// file and the missing or malformed dataset; the frames get the checks of any input
// (io/make_sequence.h).
MeshSequence loadSplocsAnimation(const std::string& path);
// Writes that layout: `verts` float64 (bit for bit, shuffle + deflate), `tris` int64; atomic.
void saveSplocsAnimation(const std::string& path, const MeshSequence& sequence);

// The components file (`default`, `tris`, `comp000`...), vertex-mode results only; atomic.
void saveSplocsComponents(const std::string& path, const Decomposition& decomposition);

// For the registry (io/importer.h): ".h5" and ".hdf5" files that are HDF5 but not SparseDG
// results (a file without `verts` or `tris` then fails with the missing dataset named).
Importer splocsAnimationImporter();

}  // namespace sdg
