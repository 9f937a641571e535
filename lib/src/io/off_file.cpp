#include "sparsedg/io/off_file.h"

#include <algorithm>
#include <vector>

#include "polygon_parsing.h"
#include "sparsedg/core/errors.h"

namespace sdg {

using namespace text;

PolygonMesh parseOff(std::string_view text, const std::string& name) {
    LineReader lines(text);
    std::string_view raw;
    long ln = 0;
    // Next line with content, comments (# to end of line) removed.
    auto nextTokens = [&](std::vector<std::string_view>& tokens) {
        while (lines.next(raw)) {
            ln = lines.number();
            splitTokens(withoutComment(raw), tokens);
            if (!tokens.empty()) return true;
        }
        return false;
    };
    std::vector<std::string_view> tok;
    if (!nextTokens(tok)) throw InputError(name, 0, "empty file (no OFF header)");
    if (tok[0] != "OFF") throw InputError(name, ln, "expected the header 'OFF', found " + quoted(tok[0]));
    // Counts may follow the header on the same line.
    std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
    if (counts.empty() && !nextTokens(counts)) throw InputError(name, ln, "truncated: missing vertex and face counts");
    if (counts.size() < 2 || counts.size() > 3)
        throw InputError(name, ln, "expected 'vertices faces [edges]' counts, found " + std::to_string(counts.size()) + " values");
    long long nv = 0, nf = 0, ne = 0;
    if (!parseInt(counts[0], nv) || nv < 0) throw InputError(name, ln, "invalid vertex count " + quoted(counts[0]));
    if (!parseInt(counts[1], nf) || nf < 0) throw InputError(name, ln, "invalid face count " + quoted(counts[1]));
    if (counts.size() == 3 && (!parseInt(counts[2], ne) || ne < 0)) throw InputError(name, ln, "invalid edge count " + quoted(counts[2]));
    if (nv == 0) throw InputError(name, ln, "vertex count is 0");
    if (nf == 0) throw InputError(name, ln, "face count is 0");
    if (nv > INT32_MAX) throw InputError(name, ln, "vertex count " + std::to_string(nv) + " is too large");
    // Counts come from the file: never reserve more than its size can hold (a vertex line has
    // at least 6 bytes), so a bad header gives a "truncated" error instead of a huge allocation.
    const size_t fit = text.size() / 6 + 1;
    std::vector<double> xyz;
    xyz.reserve(std::min(static_cast<size_t>(nv), fit) * 3);
    for (long long i = 0; i < nv; ++i) {
        if (!nextTokens(tok))
            throw InputError(name, ln, "truncated: found " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
        if (tok.size() != 3) throw InputError(name, ln, "vertex " + std::to_string(i) + " needs 3 coordinates, found " + std::to_string(tok.size()));
        for (std::string_view t : tok) xyz.push_back(coordinate(t, name, ln));
    }
    PolygonMesh mesh;
    mesh.vertices = toPositions(xyz);
    mesh.polygons.reserve(std::min(static_cast<size_t>(nf), fit));
    for (long long f = 0; f < nf; ++f) {
        const std::string what = "face " + std::to_string(f);
        if (!nextTokens(tok))
            throw InputError(name, ln, "truncated: found " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
        long long n = 0;
        if (!parseInt(tok[0], n) || n < 0) throw InputError(name, ln, what + ": invalid vertex count " + quoted(tok[0]));
        // After the indices an optional colour (3 or 4 numbers) is allowed by the OFF format.
        const long long extra = static_cast<long long>(tok.size()) - 1 - n;
        if (extra != 0 && extra != 3 && extra != 4)
            throw InputError(name, ln, what + ": declares " + std::to_string(n) + " vertices but the line has " +
                                           std::to_string(tok.size() - 1) + " values");
        std::vector<int> polygon;
        for (long long k = 0; k < n; ++k) {
            long long v = 0;
            if (!parseInt(tok[1 + k], v)) throw InputError(name, ln, what + ": invalid vertex index " + quoted(tok[1 + k]));
            if (v < 0 || v >= nv)
                throw InputError(name, ln, what + ": vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) + " vertices)");
            polygon.push_back(static_cast<int>(v));
        }
        for (long long k = 1 + n; k < static_cast<long long>(tok.size()); ++k) {
            double c = 0.0;
            if (!parseDouble(tok[k], c)) throw InputError(name, ln, what + ": invalid colour value " + quoted(tok[k]));
        }
        checkPolygon(polygon, name, ln, what);
        mesh.polygons.push_back(std::move(polygon));
    }
    if (nextTokens(tok)) throw InputError(name, ln, "unexpected content after the last face: " + quoted(tok[0]));
    return mesh;
}

}  // namespace sdg
