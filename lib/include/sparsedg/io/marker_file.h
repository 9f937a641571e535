#pragma once
// The marker file of `sparsedg evaluate --marker-file`: which vertices are markers. One 0-based
// vertex per line, optionally followed by x y z (so a handles file of `fit --handles` is a marker
// file too; the coordinates are not used: the markers' targets come from each frame); '#'
// starts a comment, blank lines are ignored. Strict like the handles file: any problem is an
// InputError naming the file and line.
#include <string>
#include <string_view>
#include <vector>

namespace sdg {

// The marker vertices of `text` in file order, for a mesh of `vertexCount` vertices: integers in
// 0 .. vertexCount - 1, each once, at least one. `name` names the file.
std::vector<int> parseMarkers(std::string_view text, const std::string& name, int vertexCount);

// Reads and parses the file at `path`.
std::vector<int> readMarkerFile(const std::string& path, int vertexCount);

}  // namespace sdg
