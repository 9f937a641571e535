#include "sparsedg/io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <type_traits>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"
#include "text_tokens.h"

namespace sdg {

namespace {

// The text helpers (lines, tokens, numbers) are shared with the OBJ surface reader: text_tokens.h.
using namespace text;

double coordinate(std::string_view token, const std::string& name, long line) {
    double value = 0.0;
    if (!parseDouble(token, value))
        throw InputError(name, line, "invalid or non-finite coordinate " + quoted(token));
    return value;
}

// `base` is the file format's first index (1 for OBJ) so messages quote indices as written.
void checkPolygon(const std::vector<int>& polygon, const std::string& name, long line, const std::string& what, int base = 0) {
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

Positions toPositions(const std::vector<double>& xyz) {
    Positions p(static_cast<Eigen::Index>(xyz.size() / 3), 3);
    std::copy(xyz.begin(), xyz.end(), p.data());
    return p;
}

// ---------------------------------------------------------------------------------------------
// OBJ

// Index of one face corner "v", "v/vt", "v/vt/vn" or "v//vn"; only v is used.
bool objCornerIndex(std::string_view corner, long& v) {
    size_t slash = corner.find('/');
    std::string_view vPart = corner.substr(0, slash);
    if (!parseInt(vPart, v)) return false;
    if (slash == std::string_view::npos) return true;
    std::string_view rest = corner.substr(slash + 1);
    size_t slash2 = rest.find('/');
    std::string_view vt = rest.substr(0, slash2);
    long dummy = 0;
    if (slash2 == std::string_view::npos) return parseInt(vt, dummy);  // v/vt
    std::string_view vn = rest.substr(slash2 + 1);
    if (!vt.empty() && !parseInt(vt, dummy)) return false;  // v//vn has an empty vt
    return parseInt(vn, dummy);
}

// Fast paths for the two lines that make up almost every OBJ file, "v x y z" and "f a b c" with
// plain positive indices: the numbers are parsed straight from the line. They return false, having
// changed nothing, whenever anything is unusual (other token counts, '+' or '/' forms, relative or
// zero indices, NaN, junk); the general path then parses the line and reports any error, so the
// accepted language and the messages are exactly the general path's.
bool fastObjVertex(std::string_view line, std::vector<double>& xyz) {
    const char* p = line.data() + 1;  // after the 'v'
    const char* const end = line.data() + line.size();
    double values[6];
    int n = 0;
    for (;;) {
        while (p < end && isSpace(*p)) ++p;
        if (p == end) break;
        if (n == 6 || *p == '+') return false;
        auto [q, ec] = std::from_chars(p, end, values[n]);
        if (ec != std::errc() || (q < end && !isSpace(*q)) || !std::isfinite(values[n])) return false;
        ++n;
        p = q;
    }
    if (n != 3 && n != 4 && n != 6) return false;
    xyz.insert(xyz.end(), values, values + 3);
    return true;
}

bool fastObjFace(std::string_view line, std::vector<long>& corners) {
    const char* p = line.data() + 1;  // after the 'f'
    const char* const end = line.data() + line.size();
    long values[16];
    int n = 0;
    for (;;) {
        while (p < end && isSpace(*p)) ++p;
        if (p == end) break;
        if (n == 16 || *p < '0' || *p > '9') return false;
        auto [q, ec] = std::from_chars(p, end, values[n]);
        if (ec != std::errc() || (q < end && !isSpace(*q)) || values[n] <= 0) return false;
        ++n;
        p = q;
    }
    if (n < 3) return false;
    corners.insert(corners.end(), values, values + n);
    return true;
}

// ---------------------------------------------------------------------------------------------
// PLY

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool plyTypeFromName(std::string_view s, PlyType& t) {
    if (s == "char" || s == "int8") t = PlyType::Int8;
    else if (s == "uchar" || s == "uint8") t = PlyType::UInt8;
    else if (s == "short" || s == "int16") t = PlyType::Int16;
    else if (s == "ushort" || s == "uint16") t = PlyType::UInt16;
    else if (s == "int" || s == "int32") t = PlyType::Int32;
    else if (s == "uint" || s == "uint32") t = PlyType::UInt32;
    else if (s == "float" || s == "float32") t = PlyType::Float32;
    else if (s == "double" || s == "float64") t = PlyType::Float64;
    else return false;
    return true;
}

size_t plySize(PlyType t) {
    switch (t) {
        case PlyType::Int8: case PlyType::UInt8: return 1;
        case PlyType::Int16: case PlyType::UInt16: return 2;
        case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 0;
}

bool plyIsInteger(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// Whether an ASCII integer fits the declared type (so "int" means int32, as in binary files).
bool plyFits(PlyType t, long long v) {
    switch (t) {
        case PlyType::Int8: return v >= INT8_MIN && v <= INT8_MAX;
        case PlyType::UInt8: return v >= 0 && v <= UINT8_MAX;
        case PlyType::Int16: return v >= INT16_MIN && v <= INT16_MAX;
        case PlyType::UInt16: return v >= 0 && v <= UINT16_MAX;
        case PlyType::Int32: return v >= INT32_MIN && v <= INT32_MAX;
        case PlyType::UInt32: return v >= 0 && v <= static_cast<long long>(UINT32_MAX);
        default: return true;
    }
}

struct PlyProperty {
    std::string name;
    bool isList = false;
    PlyType countType = PlyType::UInt8;  // lists only
    PlyType valueType = PlyType::Float32;
};

struct PlyElement {
    std::string name;
    long long count = 0;
    long headerLine = 0;
    std::vector<PlyProperty> properties;
};

template <typename T>
T readLittleEndian(const unsigned char* p) {
    // Assemble bytes explicitly so the reader does not depend on the host byte order.
    using U = std::conditional_t<sizeof(T) == 1, uint8_t,
              std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
    U u = 0;
    for (size_t i = 0; i < sizeof(T); ++i) u |= static_cast<U>(static_cast<U>(p[i]) << (8 * i));
    T value;
    std::memcpy(&value, &u, sizeof(T));
    return value;
}

double plyBinaryValue(PlyType t, const unsigned char* p) {
    switch (t) {
        case PlyType::Int8: return readLittleEndian<int8_t>(p);
        case PlyType::UInt8: return readLittleEndian<uint8_t>(p);
        case PlyType::Int16: return readLittleEndian<int16_t>(p);
        case PlyType::UInt16: return readLittleEndian<uint16_t>(p);
        case PlyType::Int32: return readLittleEndian<int32_t>(p);
        case PlyType::UInt32: return readLittleEndian<uint32_t>(p);
        case PlyType::Float32: return readLittleEndian<float>(p);
        case PlyType::Float64: return readLittleEndian<double>(p);
    }
    return 0.0;
}

// Reads the scalar values of one element instance, from ASCII tokens or binary bytes, into a
// flat list per property (lists expanded). Indices come back as doubles (exact up to 2^53).
class PlyBody {
public:
    PlyBody(std::string_view text, size_t start, bool binary, long firstLine, const std::string& name)
        : text_(text), pos_(start), binary_(binary), line_(firstLine - 1), name_(name) {}

    // Returns one vector per property of `element` for instance `index`.
    void readInstance(const PlyElement& element, long long index, std::vector<std::vector<double>>& values) {
        values.resize(element.properties.size());
        std::string where = element.name + " " + std::to_string(index);
        if (binary_) {
            for (size_t p = 0; p < element.properties.size(); ++p) {
                const PlyProperty& prop = element.properties[p];
                values[p].clear();
                if (prop.isList) {
                    double n = binaryScalar(prop.countType, where);
                    if (n < 0) throw InputError(name_, 0, where + ": negative list length for property '" + prop.name + "'");
                    if (n > static_cast<double>(text_.size() - pos_) / plySize(prop.valueType))
                        throw InputError(name_, 0, "truncated binary data in " + where + " (list of " + number(n) + " values)");
                    for (long long k = 0; k < static_cast<long long>(n); ++k) values[p].push_back(binaryScalar(prop.valueType, where));
                } else {
                    values[p].push_back(binaryScalar(prop.valueType, where));
                }
            }
            return;
        }
        std::string_view line;
        std::vector<std::string_view>& tokens = tokens_;
        do {
            if (!lines_.next(line))
                throw InputError(name_, line_, "truncated: " + where + " of " + std::to_string(element.count) +
                                                   " declared in the header is missing");
            ++line_;
            splitTokens(line, tokens);
        } while (tokens.empty());  // tolerate blank lines
        size_t t = 0;
        auto take = [&](PlyType type, const std::string& prop) {
            if (t >= tokens.size())
                throw InputError(name_, line_, where + ": too few values (property '" + prop + "')");
            std::string_view tok = tokens[t++];
            double value = 0.0;
            if (plyIsInteger(type)) {
                long long i = 0;
                if (!parseInt(tok, i) || !plyFits(type, i))
                    throw InputError(name_, line_, where + ": invalid integer " + quoted(tok) + " for property '" + prop + "'");
                value = static_cast<double>(i);
            } else if (!parseDouble(tok, value)) {
                throw InputError(name_, line_, where + ": invalid or non-finite value " + quoted(tok) + " for property '" + prop + "'");
            }
            return value;
        };
        for (size_t p = 0; p < element.properties.size(); ++p) {
            const PlyProperty& prop = element.properties[p];
            values[p].clear();
            if (prop.isList) {
                double n = take(prop.countType, prop.name);
                if (n < 0 || n > static_cast<double>(tokens.size() - t))
                    throw InputError(name_, line_, where + ": list length " + number(n) + " for property '" + prop.name +
                                                       "' does not match the values on the line");
                for (long long k = 0; k < static_cast<long long>(n); ++k) values[p].push_back(take(prop.valueType, prop.name));
            } else {
                values[p].push_back(take(prop.valueType, prop.name));
            }
        }
        if (t != tokens.size()) throw InputError(name_, line_, where + ": " + std::to_string(tokens.size() - t) + " extra values");
    }

    void checkEnd() {
        if (binary_) {
            if (pos_ != text_.size())
                throw InputError(name_, 0, std::to_string(text_.size() - pos_) + " bytes of extra data after the last element");
            return;
        }
        std::string_view line;
        while (lines_.next(line)) {
            ++line_;
            splitTokens(line, tokens_);
            if (!tokens_.empty()) throw InputError(name_, line_, "extra data after the last element");
        }
    }

    // Bytes (binary) or lines (ASCII) left: a cheap upper bound on how many instances can follow.
    size_t remaining() const { return text_.size() - (binary_ ? pos_ : std::min(lines_.position(), text_.size())); }

    void startLines() {
        text_ = text_.substr(pos_);
        pos_ = 0;
        lines_ = LineReader(text_, false);
    }

private:
    static std::string number(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
    double binaryScalar(PlyType t, const std::string& where) {
        size_t n = plySize(t);
        if (text_.size() - pos_ < n) throw InputError(name_, 0, "truncated binary data in " + where);
        double v = plyBinaryValue(t, reinterpret_cast<const unsigned char*>(text_.data() + pos_));
        pos_ += n;
        return v;
    }

    std::string_view text_;
    size_t pos_;
    bool binary_;
    long line_;
    const std::string& name_;
    LineReader lines_{std::string_view()};
    std::vector<std::string_view> tokens_;  // reused for every ASCII line
};

}  // namespace

// -------------------------------------------------------------------------------------------------

PolygonMesh parseObj(std::string_view text, const std::string& name) {
    std::vector<double> xyz;
    // Faces are kept flat (no allocation per face): corners[begin, end) of `corners`.
    struct PendingFace {
        size_t begin, end;
        long line;
    };
    std::vector<long> corners;  // as written (positive) or already resolved (negative)
    std::vector<PendingFace> faces;
    {
        // A rough guess from the size (a vertex line has at least 6 bytes; typical frames about 30
        // bytes per vertex line and 20 per face line); only a capacity, the file decides the sizes.
        const size_t guess = text.size() / 48;
        xyz.reserve(guess * 3);
        faces.reserve(guess);
        corners.reserve(guess * 3);
    }
    std::vector<std::string_view> tok;
    tok.reserve(16);
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const long ln = lines.number();
        const std::string_view content = withoutComment(line);
        if (content.size() > 1 && isSpace(content[1])) {
            if (content[0] == 'v' && fastObjVertex(content, xyz)) continue;
            if (content[0] == 'f') {
                const size_t begin = corners.size();
                if (fastObjFace(content, corners)) {
                    faces.push_back({begin, corners.size(), ln});
                    continue;
                }
            }
        }
        splitTokens(content, tok);
        if (tok.empty()) continue;
        const std::string_view key = tok[0];
        if (key == "v") {
            // x y z, optionally w or r g b (MeshLab writes vertex colours); only x y z are used.
            if (tok.size() != 4 && tok.size() != 5 && tok.size() != 7)
                throw InputError(name, ln, "vertex line needs 3 coordinates, found " + std::to_string(tok.size() - 1) + " values");
            for (size_t i = 1; i < tok.size(); ++i) {
                double value = coordinate(tok[i], name, ln);
                if (i <= 3) xyz.push_back(value);
            }
        } else if (key == "f") {
            PendingFace face{corners.size(), corners.size(), ln};
            const long count = static_cast<long>(xyz.size() / 3);
            for (size_t i = 1; i < tok.size(); ++i) {
                long v = 0;
                if (!objCornerIndex(tok[i], v)) throw InputError(name, ln, "invalid face corner " + quoted(tok[i]));
                if (v == 0) throw InputError(name, ln, "vertex index 0 (OBJ indices start at 1)");
                if (v < 0) {
                    // Relative to the vertices defined so far: -1 is the last one.
                    if (v < -count)
                        throw InputError(name, ln, "relative vertex index " + std::to_string(v) + " refers before the first vertex (" +
                                                       std::to_string(count) + " defined so far)");
                    v = count + v + 1;
                }
                corners.push_back(v);
            }
            face.end = corners.size();
            if (face.end - face.begin < 3)
                throw InputError(name, ln, "face has " + std::to_string(face.end - face.begin) + " vertices (at least 3 needed)");
            faces.push_back(face);
        } else if (key == "vt" || key == "vn" || key == "vp" || key == "g" || key == "o" || key == "s" ||
                   key == "usemtl" || key == "mtllib") {
            continue;  // texture, normals, grouping and materials do not affect geometry
        } else {
            throw InputError(name, ln, "unexpected line starting with " + quoted(key));
        }
    }
    const long count = static_cast<long>(xyz.size() / 3);
    if (count == 0) throw InputError(name, 0, "no vertices");
    if (faces.empty()) throw InputError(name, 0, "no faces");
    PolygonMesh mesh;
    mesh.vertices = toPositions(xyz);
    mesh.polygons.reserve(faces.size());
    for (const PendingFace& face : faces) {
        std::vector<int> polygon;
        polygon.reserve(face.end - face.begin);
        for (size_t c = face.begin; c < face.end; ++c) {
            const long v = corners[c];
            // Positive indices may refer to vertices defined later in the file, so check at the end.
            if (v > count)
                throw InputError(name, face.line, "vertex index " + std::to_string(v) + " out of range (" +
                                                      std::to_string(count) + " vertices)");
            polygon.push_back(static_cast<int>(v - 1));
        }
        checkPolygon(polygon, name, face.line, "face", 1);
        mesh.polygons.push_back(std::move(polygon));
    }
    return mesh;
}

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

PolygonMesh parsePly(std::string_view text, const std::string& name) {
    LineReader lines(text);
    std::string_view line;
    if (!lines.next(line) || splitTokens(line).size() != 1 || splitTokens(line)[0] != "ply")
        throw InputError(name, 1, "not a PLY file (first line must be 'ply')");
    bool binary = false, haveFormat = false, ended = false;
    std::vector<PlyElement> elements;
    while (lines.next(line)) {
        const long ln = lines.number();
        std::vector<std::string_view> tok = splitTokens(line);
        if (tok.empty()) continue;
        if (tok[0] == "comment" || tok[0] == "obj_info") continue;
        if (tok[0] == "end_header") {
            if (tok.size() != 1) throw InputError(name, ln, "malformed end_header line");
            ended = true;
            break;
        }
        if (tok[0] == "format") {
            if (tok.size() != 3 || tok[2] != "1.0") throw InputError(name, ln, "malformed format line");
            if (tok[1] == "ascii") binary = false;
            else if (tok[1] == "binary_little_endian") binary = true;
            else throw InputError(name, ln, "unsupported PLY format " + quoted(tok[1]) + " (ascii and binary_little_endian are supported)");
            haveFormat = true;
        } else if (tok[0] == "element") {
            long long count = 0;
            if (tok.size() != 3 || !parseInt(tok[2], count) || count < 0) throw InputError(name, ln, "malformed element line");
            for (const PlyElement& e : elements)
                if (e.name == tok[1]) throw InputError(name, ln, "element '" + e.name + "' declared twice");
            elements.push_back({std::string(tok[1]), count, ln, {}});
        } else if (tok[0] == "property") {
            if (elements.empty()) throw InputError(name, ln, "property before any element");
            PlyProperty prop;
            if (tok.size() == 5 && tok[1] == "list") {
                prop.isList = true;
                if (!plyTypeFromName(tok[2], prop.countType) || !plyIsInteger(prop.countType) ||
                    !plyTypeFromName(tok[3], prop.valueType))
                    throw InputError(name, ln, "invalid list property types");
                prop.name = std::string(tok[4]);
            } else if (tok.size() == 3) {
                if (!plyTypeFromName(tok[1], prop.valueType)) throw InputError(name, ln, "unknown property type " + quoted(tok[1]));
                prop.name = std::string(tok[2]);
            } else {
                throw InputError(name, ln, "malformed property line");
            }
            for (const PlyProperty& p : elements.back().properties)
                if (p.name == prop.name) throw InputError(name, ln, "property '" + prop.name + "' declared twice");
            elements.back().properties.push_back(prop);
        } else {
            throw InputError(name, ln, "unexpected header line starting with " + quoted(tok[0]));
        }
    }
    if (!ended) throw InputError(name, lines.number(), "truncated header (no end_header)");
    for (const PlyElement& e : elements)
        if (e.properties.empty()) throw InputError(name, e.headerLine, "element '" + e.name + "' has no properties");
    if (!haveFormat) throw InputError(name, 0, "header has no format line");

    // Locate the vertex positions and face indices in the declared layout.
    int vx = -1, vy = -1, vz = -1, fi = -1;
    const PlyElement* vertexElement = nullptr;
    const PlyElement* faceElement = nullptr;
    for (const PlyElement& e : elements) {
        if (e.name == "vertex") {
            vertexElement = &e;
            for (size_t p = 0; p < e.properties.size(); ++p) {
                const PlyProperty& prop = e.properties[p];
                int* slot = prop.name == "x" ? &vx : prop.name == "y" ? &vy : prop.name == "z" ? &vz : nullptr;
                if (!slot) continue;
                if (prop.isList || plyIsInteger(prop.valueType))
                    throw InputError(name, e.headerLine, "vertex property '" + prop.name + "' must be float or double");
                *slot = static_cast<int>(p);
            }
        } else if (e.name == "face") {
            faceElement = &e;
            for (size_t p = 0; p < e.properties.size(); ++p) {
                const PlyProperty& prop = e.properties[p];
                if (prop.name != "vertex_indices" && prop.name != "vertex_index") continue;
                if (!prop.isList || !plyIsInteger(prop.valueType))
                    throw InputError(name, e.headerLine, "face property '" + prop.name + "' must be an integer list");
                fi = static_cast<int>(p);
            }
        }
    }
    if (!vertexElement) throw InputError(name, 0, "no vertex element in the header");
    if (vx < 0 || vy < 0 || vz < 0) throw InputError(name, vertexElement->headerLine, "vertex element lacks x, y or z");
    if (!faceElement) throw InputError(name, 0, "no face element in the header");
    if (fi < 0) throw InputError(name, faceElement->headerLine, "face element lacks vertex_indices");
    if (vertexElement->count == 0) throw InputError(name, vertexElement->headerLine, "vertex count is 0");
    if (faceElement->count == 0) throw InputError(name, faceElement->headerLine, "face count is 0");
    if (vertexElement->count > INT32_MAX) throw InputError(name, vertexElement->headerLine, "too many vertices");

    PlyBody body(text, lines.position(), binary, lines.number() + 1, name);
    if (!binary) body.startLines();
    std::vector<double> xyz;
    struct PendingFace {
        std::vector<long long> corners;
        long long index;
    };
    std::vector<PendingFace> faces;
    std::vector<std::vector<double>> values;
    for (const PlyElement& e : elements) {
        // Every instance takes at least one byte: a count beyond the data left is a truncated file.
        if (e.count > static_cast<long long>(body.remaining()))
            throw InputError(name, e.headerLine, "truncated: the header declares " + std::to_string(e.count) + " " + e.name +
                                                     " elements but only " + std::to_string(body.remaining()) + " bytes follow");
        for (long long i = 0; i < e.count; ++i) {
            body.readInstance(e, i, values);
            if (&e == vertexElement) {
                for (int p : {vx, vy, vz}) {
                    if (!std::isfinite(values[p][0]))
                        throw InputError(name, 0, "vertex " + std::to_string(i) + ": non-finite coordinate");
                    xyz.push_back(values[p][0]);
                }
            } else if (&e == faceElement) {
                PendingFace face{{}, i};
                for (double v : values[fi]) face.corners.push_back(static_cast<long long>(v));
                faces.push_back(std::move(face));
            }
        }
    }
    body.checkEnd();

    PolygonMesh mesh;
    mesh.vertices = toPositions(xyz);
    const long long nv = vertexElement->count;
    for (const PendingFace& face : faces) {
        const std::string what = "face " + std::to_string(face.index);
        std::vector<int> polygon;
        for (long long v : face.corners) {
            if (v < 0 || v >= nv)
                throw InputError(name, 0, what + ": vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) + " vertices)");
            polygon.push_back(static_cast<int>(v));
        }
        checkPolygon(polygon, name, 0, what);
        mesh.polygons.push_back(std::move(polygon));
    }
    return mesh;
}

Triangles triangulate(const std::vector<std::vector<int>>& polygons) {
    size_t count = 0;
    for (const auto& p : polygons) {
        if (p.size() < 3) throw Error("triangulate: polygon with " + std::to_string(p.size()) + " vertices");
        count += p.size() - 2;
    }
    Triangles t(static_cast<Eigen::Index>(count), 3);
    Eigen::Index row = 0;
    for (const auto& p : polygons)
        for (size_t i = 1; i + 1 < p.size(); ++i) t.row(row++) << p[0], p[i], p[i + 1];
    return t;
}

std::string numberedObjName(const std::string& stem, int index, int count) {
    const size_t digits = std::max<size_t>(4, std::to_string(std::max(0, count - 1)).size());
    std::string number = std::to_string(index);
    number.insert(0, digits - std::min(digits, number.size()), '0');
    return stem + "_" + number + kObjExtension;
}

void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces, const std::string& comment) {
    std::string out;
    out.reserve(static_cast<size_t>(vertices.rows()) * 64 + static_cast<size_t>(faces.rows()) * 24);
    if (!comment.empty()) {
        std::istringstream lines(comment);
        std::string line;
        while (std::getline(lines, line)) out += "# " + line + "\n";
    }
    char buf[32];
    for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
        out += 'v';
        for (int k = 0; k < 3; ++k) {
            const double value = vertices(i, k);
            if (!std::isfinite(value)) throw Error("cannot write " + path + ": vertex " + std::to_string(i) + " is not finite");
            // Same digits as "%.17g" (exact round trip) but independent of the C locale.
            auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
            out += ' ';
            out.append(buf, res.ptr);
        }
        out += '\n';
    }
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
        out += 'f';
        for (int k = 0; k < 3; ++k) {
            const int v = faces(f, k);
            if (v < 0 || v >= vertices.rows())
                throw Error("cannot write " + path + ": face " + std::to_string(f) + " has an out-of-range index");
            out += ' ';
            out += std::to_string(v + 1);
        }
        out += '\n';
    }
    writeFileAtomically(path, out);
}

}  // namespace sdg
