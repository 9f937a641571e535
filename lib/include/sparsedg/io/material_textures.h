#pragma once
// The texture images an OBJ material library (.mtl) names: where they are for the studio's view,
// and copying them beside an exported OBJ (io/obj_surface.h: writeMaterialLibraries) so that the
// written .mtl points at files that exist.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// One texture statement of an .mtl: map_Kd, map_Ka, map_Ks, map_Ke, map_Ns, map_d, map_Bump (any
// map_ key), bump, disp, decal, refl or norm, its options (-s 1 1 1, -clamp on, ...) skipped; the
// rest of the line is the file name (names may hold spaces).
struct TextureReference {
    std::string material;  // the newmtl it belongs to ("" before the first)
    std::string key;       // as written: "map_Kd"
    std::string file;      // as written: "textures/skin.png"
    size_t begin = 0;      // where `file` is in the text
};

std::vector<TextureReference> textureReferences(const std::string& mtlText);

// The image of material `material`'s map_Kd (the last library defining the material wins), as a
// path resolved against the folder its library was read from; "" when no map_Kd names one or
// the library's folder is not known (a result file written before the folders were kept).
std::string diffuseTexturePath(const Surface& surface, const std::string& material);

// Copies the textures `library` names into `folder` (under their own relative name when it stays
// inside `folder`, else under their file name) and returns the library's text pointing at the
// copies. Never overwrites: a file already there with the same bytes is used as it is; one with
// other bytes keeps its place and the copy takes a free name ("skin-2.png", "skin-3.png", ...),
// which the text then names. Absolute names, and textures that cannot be read from the library's
// folder, are left as written. The paths written are appended to `written`.
std::string copyTextures(const MaterialLibrary& library, const std::string& folder, std::vector<std::string>* written);

// Puts `bytes` into `folder` as `name` (a relative path inside it) or, when a file with other
// bytes is there, as the first free or identical "stem-N.ext" (N = 2, 3, ...). Returns the name
// used; `*wrote` tells whether a file was written (false: an identical one was there).
std::string placeFile(const std::string& folder, const std::string& name, const std::string& bytes, bool* wrote);

}  // namespace sdg
