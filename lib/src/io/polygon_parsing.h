#pragma once
// Internal to the io layer: what the strict frame parsers (io/obj_file.h, io/off_file.h,
// io/ply_file.h) share beyond the text helpers of text_tokens.h: coordinates, the polygon check
// and the position table.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/mesh.h"
#include "text_tokens.h"

namespace sdg::text {

inline double coordinate(std::string_view token, const std::string& name, long line) {
    double value = 0.0;
    if (!parseDouble(token, value))
        throw InputError(name, line, "invalid or non-finite coordinate " + quoted(token));
    return value;
}

// `base` is the file format's first index (1 for OBJ) so messages quote indices as written.
inline void checkPolygon(const std::vector<int>& polygon, const std::string& name, long line, const std::string& what, int base = 0) {
    if (polygon.size() < 3)
        throw InputError(name, line, what + " has " + std::to_string(polygon.size()) + " vertices (at least 3 needed)");
    if (polygon.size() <= 16) {
        // Small polygons (all of them in practice): pairwise, without allocating. The message names
        // the smallest repeated index, as the sorted scan below does.
        bool repeated = false;
        int smallest = 0;
        for (size_t a = 0; a < polygon.size(); ++a)
            for (size_t b = a + 1; b < polygon.size(); ++b)
                if (polygon[a] == polygon[b] && (!repeated || polygon[a] < smallest)) repeated = true, smallest = polygon[a];
        if (repeated) throw InputError(name, line, what + " uses vertex " + std::to_string(smallest + base) + " twice");
        return;
    }
    std::vector<int> sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    if (dup != sorted.end()) throw InputError(name, line, what + " uses vertex " + std::to_string(*dup + base) + " twice");
}

inline Positions toPositions(const std::vector<double>& xyz) {
    Positions p(static_cast<Eigen::Index>(xyz.size() / 3), 3);
    std::copy(xyz.begin(), xyz.end(), p.data());
    return p;
}

}  // namespace sdg::text
