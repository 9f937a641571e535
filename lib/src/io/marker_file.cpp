#include "sparsedg/io/marker_file.h"

#include "sparsedg/core/errors.h"
#include "vertex_lines.h"

namespace sdg {

using namespace text;

std::vector<int> parseMarkers(std::string_view text, const std::string& name, int vertexCount) {
    std::vector<int> markers;
    VertexLines vertices(name, vertexCount);
    forEachTokenLine(text, [&](const std::vector<std::string_view>& tokens, long ln) {
        if (tokens.size() != 1 && tokens.size() != 4)
            throw InputError(name, ln, "expected 'vertex' or 'vertex x y z', got " + std::to_string(tokens.size()) + " fields");
        for (size_t i = 1; i < tokens.size(); ++i) {
            double c = 0;
            if (!parseDouble(tokens[i], c)) throw InputError(name, ln, "expected a number, got " + quoted(tokens[i]));
        }
        markers.push_back(vertices.take(tokens[0], ln, "is a marker already"));
    });
    if (markers.empty()) throw InputError(name, 0, "no markers (the file is empty)");
    return markers;
}

std::vector<int> readMarkerFile(const std::string& path, int vertexCount) {
    const std::string text = readWholeFile(path, "marker file");
    return parseMarkers(text, path, vertexCount);
}

}  // namespace sdg
