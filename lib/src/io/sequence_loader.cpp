#include "sparsedg/io/sequence_loader.h"

#include <algorithm>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/mesh_validation.h"

namespace sdg {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool naturalLess(const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    int tieBreak = 0;  // first difference in leading zeros: "frame01" and "frame1" are still distinct
    while (i < a.size() && j < b.size()) {
        if (isDigit(a[i]) && isDigit(b[j])) {
            size_t ie = i, je = j;
            while (ie < a.size() && isDigit(a[ie])) ++ie;
            while (je < b.size() && isDigit(b[je])) ++je;
            size_t iz = i, jz = j;
            while (iz + 1 < ie && a[iz] == '0') ++iz;
            while (jz + 1 < je && b[jz] == '0') ++jz;
            // Compare by value without converting (runs can be longer than any integer type).
            const size_t la = ie - iz, lb = je - jz;
            if (la != lb) return la < lb;
            const int c = a.compare(iz, la, b, jz, lb);
            if (c != 0) return c < 0;
            if (tieBreak == 0 && (ie - i) != (je - j)) tieBreak = (ie - i) > (je - j) ? -1 : 1;
            i = ie;
            j = je;
        } else {
            if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
            ++i;
            ++j;
        }
    }
    if (i < a.size() || j < b.size()) return j < b.size();  // the shorter remainder (a prefix) first
    return tieBreak < 0;
}

MeshSequence makeSequence(Triangles faces, std::vector<Positions> frames, std::vector<std::string> names) {
    if (frames.empty()) throw InputError("no frames");
    if (names.empty())
        for (size_t f = 0; f < frames.size(); ++f) names.push_back("frame " + std::to_string(f));
    if (names.size() != frames.size())
        throw InputError(std::to_string(names.size()) + " frame names for " + std::to_string(frames.size()) + " frames");
    for (size_t f = 0; f < frames.size(); ++f) {
        if (frames[f].rows() != frames[0].rows())
            throw InputError(names[f], 0, "has " + std::to_string(frames[f].rows()) + " vertices but " + names[0] + " has " +
                                              std::to_string(frames[0].rows()));
        for (Eigen::Index i = 0; i < frames[f].rows(); ++i)
            if (!frames[f].row(i).allFinite())
                throw InputError(names[f], 0, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
    // Only the reference needs the geometric checks: later frames may legitimately degenerate.
    validateReferenceMesh({frames[0], faces}, names[0]);
    MeshSequence sequence;
    sequence.faces = std::move(faces);
    sequence.frames = std::move(frames);
    sequence.frameNames = std::move(names);
    return sequence;
}

}  // namespace sdg
