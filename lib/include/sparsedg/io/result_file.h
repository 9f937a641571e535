#pragma once
// Saving and loading a decomposition as one HDF5 file (the layout: lib/src/io/result_file.cpp), and
// telling HDF5 files and result files apart by content. The reference SPLOCS tool's HDF5 files:
// io/splocs_files.h.
#include <string>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/core/mesh.h"

namespace sdg {

// The extension the studio and the CLI give a result file they name themselves. Only a default:
// results are told apart from other files by content (isResultFile), never by name.
inline constexpr const char* kResultFileExtension = ".h5";

// Atomic (io/atomic_file.h). The pose library saved is decomposition.poses, or `poses` (the
// studio's edited library, without copying the decomposition); K weights per pose.
void saveDecomposition(const std::string& path, const Decomposition& decomposition);
void saveDecomposition(const std::string& path, const Decomposition& decomposition, const PoseLibrary& poses);
// Throws InputError naming the file and the missing or malformed dataset.
Decomposition loadDecomposition(const std::string& path);
// The same from the `size` bytes of an HDF5 file at `data`, held in memory (HDF5's core driver
// with a file image: the result-file fuzzer of tests/fuzz reads this way); `name` names it.
Decomposition loadDecompositionFromMemory(const void* data, size_t size, const std::string& name);

// By content: an HDF5 file (its signature), whatever its name. False for missing files.
bool isHdf5File(const std::string& path);
// By content: an HDF5 file whose root attribute `format` is "sparsedg-result" (a reference-tool
// animation .h5 is not). False for other or unreadable files; never throws InputError.
bool isResultFile(const std::string& path);

}  // namespace sdg
