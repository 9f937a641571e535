#pragma once
// The importer of animated scenes through Assimp: FBX (.fbx), glTF 2.0 (.gltf, .glb) and Collada
// (.dae). Its sources (src/io/assimp/) are a CMake target of their own whose objects join the
// library: nothing else in the core includes Assimp.
//
// What it reads: ONE animated mesh of the scene under ONE animation (ImportOptions::mesh and
// ::animation choose among several; without a choice, ImportChoiceError lists them). A mesh is a
// node of the scene with its mesh pieces (Assimp splits a mesh per material or glTF primitive):
// the pieces are merged, then the vertices the format split at UV or normal seams are welded where
// they coincide in every frame (geometry/vertex_welding.h), so the sequence has one connectivity.
// Frames are sampled at a uniform rate over the animation's keys: ImportOptions::framesPerSecond,
// else the file's frame rate (FBX), else the rate of the key times (glTF and Collada store times
// in seconds; an error asks for the rate when the keys lie on no uniform grid). Each frame:
//   morph targets    base + sum_i w_i (target_i - base), the weights interpolated linearly
//   skinning         linear blend skinning, sum_b w_b G_b(t) offset_b p, the bone weights of a
//                    vertex normalised to sum 1 (as Blender and glTF do), G_b the bone node's
//                    transform through the animated node hierarchy; the skinned node's own
//                    transform does not apply (the glTF rule; Assimp's bind matrices of FBX and
//                    Collada bake it in)
//   otherwise        the mesh node's transform through the animated hierarchy
// Keys are interpolated linearly (rotations: slerp), as Assimp delivers them.
//
// Units and axes (the sequence's "input units"): the scene's units after the format's own unit
// scale (FBX's UnitScaleFactor, applied by aiProcess_GlobalScale: FBX files come out in metres),
// in Assimp's right-handed Y-up frame (Collada's Z_UP scenes are turned to Y up). A scene Blender
// exports with its defaults therefore reads as (x, z, -y) of Blender's coordinates, in metres.
#include "sparsedg/io/importer.h"

namespace sdg {

// For the registry (io/importer.h): ".fbx", ".gltf", ".glb", ".dae".
Importer assimpImporter();

// Reads one animated mesh of a scene file as described above.
MeshSequence loadAssimpAnimation(const std::string& path, const ImportOptions& options = {}, const ProgressCallback& progress = {});

// The same from the `size` bytes at `data` (Assimp's memory import, as the scene fuzzer of
// tests/fuzz reads): `name` names them in messages and its extension says the format (".fbx",
// ".glb", ".gltf" with its buffers embedded as data URIs, ".dae").
MeshSequence loadAssimpAnimationFromMemory(const void* data, size_t size, const std::string& name, const ImportOptions& options = {},
                                           const ProgressCallback& progress = {});

}  // namespace sdg
