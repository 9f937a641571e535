#pragma once
// Internal to the io layer: what a Decomposition must satisfy to be stored, the one contract that
// saving and loading a result file (io/result_file.h) and saving the reference tool's components
// (io/splocs_files.h) enforce. Problems name the result file's dataset that holds the value.
#include <string>

#include <Eigen/Core>

#include "sparsedg/core/pose_library.h"
#include "sparsedg/decompose/decomposition.h"

namespace sdg {

// Empty if `d` is consistent, else what is wrong, naming the dataset: the faces' vertices, K
// against the weights, the components' and penalties' shapes, the centres, the frame names and
// motions against F, the sequences (core/sequence_ranges.h) and the surface (core/surface.h).
std::string resultInconsistency(const Decomposition& d);

// Empty if `poses` can be stored with a decomposition of K components and V vertices.
std::string resultPoseLibraryInconsistency(const PoseLibrary& poses, Eigen::Index K, Eigen::Index V);

}  // namespace sdg
