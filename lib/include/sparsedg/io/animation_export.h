#pragma once
// Writing the reconstructed animation of a decomposition as numbered OBJ files, the same for
// `sparsedg export --animation` and the studio's Export Animation.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

// Frames (input units) to folder/frame_0000.obj, ... (numberedObjName), each written atomically
// with the input's surface (io/obj_surface.h: vt, per-frame vn, usemtl, mtllib and the .mtl
// beside them; an empty surface writes plain OBJ); the folder is created. Progress stage
// "export", one step per frame. Throws Error naming the file.
void exportAnimation(const std::string& folder, const Triangles& faces, const Surface& surface, const std::vector<Positions>& frames,
                     const ProgressCallback& progress = {});

// Every frame of the model's decomposition reproduced by the frame rule without the sequence
// (pose/frame_reproduction.h), exported as above with the decomposition's surface.
void exportAnimation(const std::string& folder, const PoseModel& model, const ProgressCallback& progress = {});

}  // namespace sdg
