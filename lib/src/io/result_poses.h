#pragma once
// Internal to the io layer: the pose library's part of a result file (io/result_file.cpp, which
// documents the layout).
#include "hdf5/hdf5_file.h"
#include "sparsedg/core/pose_library.h"

namespace sdg {

// /poses (names, weights) and the poses' local edits (/poses/edit_*, absent: none), checked
// against K components and V vertices; Reader::fail names what is wrong.
PoseLibrary readPoseLibrary(const hdf5::Reader& in, hsize_t K, hsize_t V);
// The poses' local edits as /poses/edit_* (nothing when no pose has any).
void writePoseEdits(hdf5::Writer& out, const PoseLibrary& poses, hsize_t K);

}  // namespace sdg
