#include "sparsedg/io/handles_file.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#include "sparsedg/core/errors.h"
#include "text_tokens.h"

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
    std::vector<long> lineOf(static_cast<size_t>(std::max(vertexCount, 0)), 0);
    std::vector<std::string_view> tokens;
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const long ln = lines.number();
        splitTokens(withoutComment(line), tokens);
        if (tokens.empty()) continue;
        if (tokens.size() != 4) throw InputError(name, ln, "expected 'vertex x y z', got " + std::to_string(tokens.size()) + " fields");
        // The index is checked as a number before it becomes an integer: the cast of a huge or
        // fractional value would be undefined or wrong.
        const double index = field(tokens[0], name, ln, "a vertex index");
        if (index != std::floor(index) || index < 0 || index >= vertexCount)
            throw InputError(name, ln, "vertex " + quoted(tokens[0]) + " does not exist (0.." + std::to_string(vertexCount - 1) + ")");
        const int v = static_cast<int>(index);
        if (lineOf[static_cast<size_t>(v)])
            throw InputError(name, ln, "vertex " + std::to_string(v) + " already has a handle (line " + std::to_string(lineOf[static_cast<size_t>(v)]) + ")");
        lineOf[static_cast<size_t>(v)] = ln;
        vertices.push_back(v);
        positions.emplace_back(field(tokens[1], name, ln, "a number (x)"), field(tokens[2], name, ln, "a number (y)"),
                               field(tokens[3], name, ln, "a number (z)"));
    }
    if (vertices.empty()) throw InputError(name, 0, "no handles (the file is empty)");
    VertexTargets t;
    t.vertices = vertices;
    t.positions.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) t.positions.row(static_cast<Eigen::Index>(i)) = positions[i];
    return t;
}

VertexTargets readHandlesFile(const std::string& path, int vertexCount) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the handles file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path, 0, "read error");
    return parseHandles(text, path, vertexCount);
}

}  // namespace sdg
