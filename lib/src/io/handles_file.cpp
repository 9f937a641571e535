#include "sparsedg/io/handles_file.h"

#include <vector>

#include "sparsedg/core/errors.h"
#include "vertex_lines.h"

namespace sdg {

namespace {

using namespace text;

double field(std::string_view token, const std::string& name, long line, const char* what) {
    double v = 0;
    if (!parseDouble(token, v)) throw InputError(name, line, std::string("expected ") + what + ", got " + quoted(token));
    return v;
}

}  // namespace

VertexTargets parseHandles(std::string_view text, const std::string& name, int vertexCount) {
    std::vector<int> vertices;
    std::vector<Eigen::RowVector3d> positions;
    VertexLines named(name, vertexCount);
    forEachTokenLine(text, [&](const std::vector<std::string_view>& tokens, long ln) {
        if (tokens.size() != 4) throw InputError(name, ln, "expected 'vertex x y z', got " + std::to_string(tokens.size()) + " fields");
        const int v = named.take(tokens[0], ln, "already has a handle");
        vertices.push_back(v);
        positions.emplace_back(field(tokens[1], name, ln, "a number (x)"), field(tokens[2], name, ln, "a number (y)"),
                               field(tokens[3], name, ln, "a number (z)"));
    });
    if (vertices.empty()) throw InputError(name, 0, "no handles (the file is empty)");
    VertexTargets t;
    t.vertices = vertices;
    t.positions.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) t.positions.row(static_cast<Eigen::Index>(i)) = positions[i];
    return t;
}

VertexTargets readHandlesFile(const std::string& path, int vertexCount) {
    const std::string text = readWholeFile(path, "handles file");
    return parseHandles(text, path, vertexCount);
}

}  // namespace sdg
