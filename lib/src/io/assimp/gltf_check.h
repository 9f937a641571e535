#pragma once
// Internal to the Assimp importer (io/assimp_importer.h): what a glTF file must not hold before
// Assimp 5.2 reads it, because Assimp would crash on it instead of refusing it.
#include <string>
#include <string_view>

namespace sdg::assimp {

// A skin without "inverseBindMatrices" (optional in glTF 2.0, meaning identity matrices): Assimp
// 5.2.5's glTF 2 importer reads the missing accessor through a null pointer and crashes (fuzzing
// found it: one changed letter of the key in a Blender export). Refused with an InputError
// naming `path` and the skin. `bytes`: a .gltf file's text, or a .glb file (its JSON chunk is
// read). JSON this check cannot parse is left to Assimp, which refuses it.
void checkGltf(std::string_view bytes, const std::string& path);

}  // namespace sdg::assimp
