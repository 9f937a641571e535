#pragma once
// Writing every pose of a pose library as an OBJ file, by the edited pose's rule (PoseModel::pose:
// input units, reference placement; a pose's local edits on top, LocalEditor::pose), the same as
// the studio's Edited pose view and `sparsedg reconstruct --weights`.
#include <string>
#include <vector>

#include "sparsedg/core/pose_library.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

// One file name per pose, in library order: the name with characters that are unsafe in file
// names (path separators, control and shell-special characters) replaced by '_', "pose" for a
// name left without letters or digits, made unique case-insensitively with "-2", "-3", ...; ".obj".
std::vector<std::string> poseFileNames(const PoseLibrary& library);

// Writes folder/<poseFileNames[i]> for every pose (the folder is created), each atomically
// (io/atomic_file.h) with the decomposition's surface (io/obj_surface.h); returns the OBJ paths
// written. Throws Error naming the file, ParameterError
// when the library's K is not the model's.
std::vector<std::string> exportPoseLibrary(const std::string& folder, const PoseModel& model, const PoseLibrary& library);

}  // namespace sdg
