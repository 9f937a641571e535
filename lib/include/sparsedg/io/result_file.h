#pragma once
// Saving and loading a decomposition as one HDF5 file (layout documented in the README), and the
// reference SPLOCS tool's HDF5 layouts.
#include <string>

#include "sparsedg/model/decomposition.h"
#include "sparsedg/core/mesh.h"

namespace sdg {

// Atomic: written to a temporary sibling, then renamed over `path`.
void saveDecomposition(const std::string& path, const Decomposition& decomposition);
// Throws InputError naming the file and the missing or malformed dataset.
Decomposition loadDecomposition(const std::string& path);

// Reference SPLOCS tool: animation file (`verts` F x N x 3, `tris` M x 3).
MeshSequence loadSplocsAnimation(const std::string& path);
// Writes that layout: `verts` float64 (bit for bit, shuffle + deflate), `tris` int64; atomic.
void saveSplocsAnimation(const std::string& path, const MeshSequence& sequence);
// Reference SPLOCS tool: components file (`default`, `tris`, `comp000`...), vertex-mode results only.
void saveSplocsComponents(const std::string& path, const Decomposition& decomposition);

}  // namespace sdg
