#pragma once
// The handles file of `sparsedg fit --handles`: lines "vertex x y z" (a 0-based vertex and its
// target in input units, reference placement), '#' starting a comment, blank lines ignored.
// Strict and locale-independent like the frame parsers: any problem is an InputError naming the
// file and line.
#include <string>
#include <string_view>

#include "sparsedg/fit/weight_fit.h"

namespace sdg {

// The handles of `text`, for a mesh of `vertexCount` vertices: each vertex an integer in
// 0 .. vertexCount - 1 (written as an integer or as an integral number, "12" or "12.0"), at most
// one handle per vertex, finite coordinates, at least one handle. `name` names the file.
VertexTargets parseHandles(std::string_view text, const std::string& name, int vertexCount);

// Reads and parses the file at `path`.
VertexTargets readHandlesFile(const std::string& path, int vertexCount);

}  // namespace sdg
