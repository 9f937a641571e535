#pragma once
// Writing a BlendShapeAnimation (io/blend_shape_animation.h) as glTF 2.0 through tinygltf: its
// own library (sparsedg_gltf), so that the core does not depend on tinygltf; the CLI and the
// studio link it.
//
// One mesh, one morph target per blend shape, their names in mesh.extras.targetNames (Blender
// names shape keys from it), one node. The mesh carries the animation's surface (core/surface.h):
// NORMAL recomputed from the rest and from each target's pose (a target's NORMAL is the
// difference), the input's texture coordinates as TEXCOORD_0 (v flipped to glTF's top-down
// convention), and one primitive per material group with a material of the group's name (not
// metallic; an OBJ material's Kd as the base colour). A vertex whose corners have different
// texture coordinates or normal slots is split into several glTF vertices (morph targets move each
// copy as its vertex); the mesh's vertices come first, in order, so that a mesh without seams
// keeps its vertex numbers. Skeletons, skin weights, cameras and texture images are not written. The frames' weights are the animation of the node's "weights" (LINEAR, or STEP
// for stepped weights) at frame f / framesPerSecond seconds; the per-frame motions, when there are
// any, are the animation of its "translation" and "rotation". asset.extras.sparsedg holds the
// description, whether the frames are exact and the linearisation's E_rms.
// Coordinates are written as they are (input units, glTF's +Y up is not imposed).
#include <string>

#include "sparsedg/io/blend_shape_animation.h"

namespace sdg {

// The container follows the extension of `path`: ".glb" one binary file; ".gltf" JSON and the
// buffer in "<stem>.bin" beside it (written first). Each file is written atomically
// (io/atomic_file.h). Throws ParameterError for another extension, Error naming the file when
// writing fails.
void writeGltf(const std::string& path, const BlendShapeAnimation& animation);

// Whether writeGltf takes `path` (".glb" or ".gltf", any case).
bool isGltfPath(const std::string& path);

}  // namespace sdg
