#include "sparsedg/io/ply_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <type_traits>
#include <vector>

#include "polygon_parsing.h"
#include "sparsedg/core/errors.h"

namespace sdg {

namespace {

using namespace text;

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

}  // namespace sdg
