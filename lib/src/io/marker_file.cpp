#include "sparsedg/io/marker_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "sparsedg/core/errors.h"
#include "text_tokens.h"

namespace sdg {

using namespace text;

std::vector<int> parseMarkers(std::string_view text, const std::string& name, int vertexCount) {
    std::vector<int> markers;
    std::vector<long> lineOf(static_cast<size_t>(std::max(vertexCount, 0)), 0);
    std::vector<std::string_view> tokens;
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const long ln = lines.number();
        splitTokens(withoutComment(line), tokens);
        if (tokens.empty()) continue;
        if (tokens.size() != 1 && tokens.size() != 4)
            throw InputError(name, ln, "expected 'vertex' or 'vertex x y z', got " + std::to_string(tokens.size()) + " fields");
        for (size_t i = 1; i < tokens.size(); ++i) {
            double c = 0;
            if (!parseDouble(tokens[i], c)) throw InputError(name, ln, "expected a number, got " + quoted(tokens[i]));
        }
        // Checked as a number first: the cast of a huge or fractional value would be wrong.
        double index = 0;
        if (!parseDouble(tokens[0], index)) throw InputError(name, ln, "expected a vertex index, got " + quoted(tokens[0]));
        if (index != std::floor(index) || index < 0 || index >= vertexCount)
            throw InputError(name, ln, "vertex " + quoted(tokens[0]) + " does not exist (0.." + std::to_string(vertexCount - 1) + ")");
        const int v = static_cast<int>(index);
        if (lineOf[static_cast<size_t>(v)])
            throw InputError(name, ln, "vertex " + std::to_string(v) + " is a marker already (line " + std::to_string(lineOf[static_cast<size_t>(v)]) + ")");
        lineOf[static_cast<size_t>(v)] = ln;
        markers.push_back(v);
    }
    if (markers.empty()) throw InputError(name, 0, "no markers (the file is empty)");
    return markers;
}

std::vector<int> readMarkerFile(const std::string& path, int vertexCount) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the marker file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path, 0, "read error");
    return parseMarkers(text, path, vertexCount);
}

}  // namespace sdg
