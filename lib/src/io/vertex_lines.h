#pragma once
// Internal to the io layer: what the files of one vertex per line share (the handles file,
// io/handles_file.cpp, and the marker file, io/marker_file.cpp): the whole file read at once, its
// lines of tokens, and a line's vertex index checked against the mesh and against the lines
// before it.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "sparsedg/core/errors.h"
#include "text_tokens.h"

namespace sdg::text {

// The file's bytes; InputError "cannot open the <what>" or "read error" naming the path.
inline std::string readWholeFile(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the " + what);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path, 0, "read error");
    return text;
}

// Calls `onLine(tokens, line)` for each line of `text` that holds a token once its comment is
// cut (blank and comment-only lines are skipped).
template <typename OnLine>
void forEachTokenLine(std::string_view text, OnLine onLine) {
    std::vector<std::string_view> tokens;
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        splitTokens(withoutComment(line), tokens);
        if (!tokens.empty()) onLine(tokens, lines.number());
    }
}

// The vertices named so far in file `name` of a mesh of `vertexCount` vertices.
class VertexLines {
public:
    VertexLines(const std::string& name, int vertexCount)
        : name_(name), vertexCount_(vertexCount), lineOf_(static_cast<size_t>(std::max(vertexCount, 0)), 0) {}

    // The vertex `token` names on line `line`: InputError when it is not an index of the mesh, or
    // when an earlier line named it ("vertex V <repeated> (line L)").
    int take(std::string_view token, long line, const std::string& repeated) {
        // Checked as a number first: the cast of a huge or fractional value would be undefined or wrong.
        double index = 0;
        if (!parseDouble(token, index)) throw InputError(name_, line, "expected a vertex index, got " + quoted(token));
        if (index != std::floor(index) || index < 0 || index >= vertexCount_)
            throw InputError(name_, line, "vertex " + quoted(token) + " does not exist (0.." + std::to_string(vertexCount_ - 1) + ")");
        const int v = static_cast<int>(index);
        long& first = lineOf_[static_cast<size_t>(v)];
        if (first) throw InputError(name_, line, "vertex " + std::to_string(v) + " " + repeated + " (line " + std::to_string(first) + ")");
        first = line;
        return v;
    }

private:
    std::string name_;
    int vertexCount_;
    std::vector<long> lineOf_;  // the line that named each vertex, 0: none yet
};

}  // namespace sdg::text
