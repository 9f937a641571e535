#include "sparsedg/io/obj_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "polygon_parsing.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"

namespace sdg {

namespace {

// The text helpers (lines, tokens, numbers) are shared with the other frame parsers: text_tokens.h.
using namespace text;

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

// What the OBJ text says beyond positions and faces (io/obj_surface.h: parseObjSurface), read
// line by line beside the geometry. Its first error is held back until the geometry has been read
// to the end: the geometry's errors come first wherever they are in the file, as if the surface
// were read in a second pass over a file whose geometry is sound.
class SurfaceReader {
public:
    explicit SurfaceReader(const std::string& name) : name_(name) {}

    // A vt, vn, vp, g, o, s, usemtl or mtllib line (`content`: without its comment).
    void line(std::string_view key, const std::vector<std::string_view>& tok, std::string_view content, long ln) {
        if (failed_) return;
        if (key == "vt") {
            if (tok.size() < 2 || tok.size() > 4)
                return fail(ln, "texture coordinate line needs 1 to 3 values, found " + std::to_string(tok.size() - 1));
            double u = 0, v = 0, w = 0;
            if (!parseDouble(tok[1], u) || (tok.size() > 2 && !parseDouble(tok[2], v)) || (tok.size() > 3 && !parseDouble(tok[3], w)))
                return fail(ln, "invalid or non-finite texture coordinate");
            uv_.push_back(u);
            uv_.push_back(v);
        } else if (key == "vn") {
            double n = 0;
            if (tok.size() != 4 || !parseDouble(tok[1], n) || !parseDouble(tok[2], n) || !parseDouble(tok[3], n))
                return fail(ln, "normal line needs 3 finite numbers");
            ++normals_;
        } else if (key == "usemtl") {
            const std::string_view material_name = restOfLine(content);
            if (material_name.empty()) return fail(ln, "usemtl without a material name");
            if (holdsLineBreak(material_name)) return fail(ln, "usemtl: the material name holds a carriage return, form feed or vertical tab");
            auto it = materialIndex_.find(material_name);
            if (it == materialIndex_.end()) {
                it = materialIndex_.emplace(std::string(material_name), static_cast<int>(materials_.size())).first;
                materials_.emplace_back(material_name);
            }
            material_ = it->second;
        } else if (key == "o" || key == "g" || key == "s") {
            // Kept as written, but the whitespace the tokens are split at is written as spaces:
            // a carriage return kept inside the line would split it in two on export (fuzzing:
            // "o\r..."), which is what the surface's consistency check refuses.
            std::string kept(trimmed(content));
            for (char& c : kept)
                if (c == '\r' || c == '\f' || c == '\v') c = ' ';
            groupLines_.push_back({static_cast<int>(faces_.size()), std::move(kept)});
        } else if (key == "mtllib") {
            const std::string_view library = restOfLine(content);
            if (library.empty()) return fail(ln, "mtllib without a file name");
            if (holdsLineBreak(library)) return fail(ln, "mtllib: the file name holds a carriage return, form feed or vertical tab");
            libraries_.push_back({std::string(library), {}, {}});
        }
    }

    // An f line the geometry accepted (tok[0] is "f").
    void face(const std::vector<std::string_view>& tok, long ln) {
        if (failed_) return;
        PendingFace face{corners_.size(), corners_.size(), material_, ln};
        const long texcoordCount = static_cast<long>(uv_.size() / 2);
        for (size_t i = 1; i < tok.size(); ++i) {
            long vt = 0, vn = 0;
            if (!cornerIndices(tok[i], vt, vn)) return fail(ln, "invalid face corner " + quoted(tok[i]));
            PendingCorner c{resolved(vt, texcoordCount), resolved(vn, normals_)};
            if (vt != 0 && c.texcoord == 0)
                return fail(ln, "relative texture coordinate index " + std::to_string(vt) + " refers before the first");
            if (vn != 0 && c.normal == 0) return fail(ln, "relative normal index " + std::to_string(vn) + " refers before the first");
            anyTexcoord_ = anyTexcoord_ || c.texcoord != 0;
            anyNormal_ = anyNormal_ || c.normal != 0;
            corners_.push_back(c);
        }
        add(face);
    }

    // An f line of `count` (>= 3) plain vertex indices: no vt, no vn.
    void plainFace(size_t count, long ln) {
        if (failed_) return;
        PendingFace face{corners_.size(), corners_.size(), material_, ln};
        corners_.resize(corners_.size() + count);
        add(face);
    }

    // After the geometry: the held-back error, then the index ranges; then the surface is built.
    void finish() {
        if (failed_) throw InputError(name_, failedLine_, failure_);
        const long texcoordCount = static_cast<long>(uv_.size() / 2);
        size_t triangles = 0;
        for (const PendingFace& f : faces_) {
            triangles += f.end - f.begin - 2;
            for (size_t c = f.begin; c < f.end; ++c) {
                if (corners_[c].texcoord > texcoordCount)
                    throw InputError(name_, f.line, "texture coordinate index " + std::to_string(corners_[c].texcoord) +
                                                        " out of range (" + std::to_string(texcoordCount) + " vt lines)");
                if (corners_[c].normal > normals_)
                    throw InputError(name_, f.line, "normal index " + std::to_string(corners_[c].normal) + " out of range (" +
                                                        std::to_string(normals_) + " vn lines)");
            }
        }
        const Eigen::Index M = static_cast<Eigen::Index>(triangles);
        Surface& surface = surface_;
        if (anyTexcoord_) {
            surface.texcoords.resize(texcoordCount, 2);
            std::copy(uv_.begin(), uv_.end(), surface.texcoords.data());
            surface.cornerTexcoords.resize(M, 3);
        }
        if (anyNormal_) {
            surface.normalCount = static_cast<int>(std::min<long>(normals_, std::numeric_limits<int>::max()));
            surface.cornerNormals.resize(M, 3);
        }
        const bool anyMaterial = std::any_of(faces_.begin(), faces_.end(), [](const PendingFace& f) { return f.material >= 0; });
        if (anyMaterial) {
            surface.materials = materials_;
            surface.triangleMaterials.reserve(triangles);
        }
        Eigen::Index t = 0;
        for (const PendingFace& f : faces_) {
            // Fan triangles (c0, ci, ci+1), as triangulate() makes them.
            for (size_t c = f.begin + 1; c + 1 < f.end; ++c, ++t) {
                const size_t corner[3] = {f.begin, c, c + 1};
                for (int k = 0; k < 3; ++k) {
                    if (anyTexcoord_) surface.cornerTexcoords(t, k) = static_cast<int>(corners_[corner[k]].texcoord) - 1;
                    if (anyNormal_) surface.cornerNormals(t, k) = static_cast<int>(corners_[corner[k]].normal) - 1;
                }
                if (anyMaterial) surface.triangleMaterials.push_back(f.material);
            }
        }
        surface.materialLibraries = libraries_;
        surface.groupLines = groupLines_;
        if (anyPolygon_ && (anyTexcoord_ || anyNormal_ || anyMaterial || !libraries_.empty() || !groupLines_.empty()))
            for (const PendingFace& f : faces_) surface.polygonSizes.push_back(static_cast<int>(f.end - f.begin));
    }

    Surface& surface() { return surface_; }

private:
    struct PendingCorner {
        long texcoord = 0;  // 1-based as resolved, 0: none
        long normal = 0;
    };
    struct PendingFace {
        size_t begin, end;  // corners
        int material;
        long line;
    };

    // "v", "v/vt", "v/vt/vn", "v//vn": the vt and vn parts (0: absent). False when malformed
    // (a vt or vn of 0; the geometry has refused every other malformed corner).
    static bool cornerIndices(std::string_view corner, long& vt, long& vn) {
        vt = vn = 0;
        const size_t slash = corner.find('/');
        if (slash == std::string_view::npos) return true;
        const std::string_view rest = corner.substr(slash + 1);
        const size_t slash2 = rest.find('/');
        const std::string_view vtPart = rest.substr(0, slash2);
        if (slash2 == std::string_view::npos) return parseInt(vtPart, vt) && vt != 0;
        if (!vtPart.empty() && (!parseInt(vtPart, vt) || vt == 0)) return false;
        return parseInt(rest.substr(slash2 + 1), vn) && vn != 0;
    }

    // Resolves a relative (negative) OBJ index against the `count` lines so far; 0 when it refers
    // before the first. Positive indices are returned as they are (checked at the end).
    static long resolved(long index, long count) { return index < 0 ? (index < -count ? 0 : count + index + 1) : index; }

    // The rest of `line` after its first token, without surrounding blanks: names may hold spaces.
    static std::string_view restOfLine(std::string_view content) {
        size_t p = 0;
        while (p < content.size() && isSpace(content[p])) ++p;
        while (p < content.size() && !isSpace(content[p])) ++p;
        while (p < content.size() && isSpace(content[p])) ++p;
        size_t end = content.size();
        while (end > p && isSpace(content[end - 1])) --end;
        return content.substr(p, end - p);
    }

    // A name kept as written must not hold what another reader splits lines at: written back,
    // "usemtl a\rb" would be two lines there (and a name that matches no newmtl). Group lines
    // are normalised instead; a material's name must match its .mtl's, so it is refused.
    static bool holdsLineBreak(std::string_view name) {
        return name.find_first_of("\r\f\v") != std::string_view::npos;
    }

    // `content` without surrounding blanks.
    static std::string_view trimmed(std::string_view content) {
        size_t p = 0, end = content.size();
        while (p < end && isSpace(content[p])) ++p;
        while (end > p && isSpace(content[end - 1])) --end;
        return content.substr(p, end - p);
    }

    void add(PendingFace face) {
        face.end = corners_.size();
        anyPolygon_ = anyPolygon_ || face.end - face.begin > 3;
        faces_.push_back(face);
    }

    void fail(long line, std::string message) {
        failed_ = true;
        failedLine_ = line;
        failure_ = std::move(message);
    }

    const std::string& name_;
    std::vector<double> uv_;
    long normals_ = 0;
    std::vector<PendingCorner> corners_;
    std::vector<PendingFace> faces_;
    std::vector<std::string> materials_;
    std::map<std::string, int, std::less<>> materialIndex_;
    std::vector<MaterialLibrary> libraries_;
    std::vector<GroupLine> groupLines_;
    int material_ = -1;
    bool anyTexcoord_ = false, anyNormal_ = false, anyPolygon_ = false;
    bool failed_ = false;
    long failedLine_ = 0;
    std::string failure_;
    Surface surface_;
};

PolygonMesh parse(std::string_view text, const std::string& name, SurfaceReader* surface) {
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
                    if (surface) surface->plainFace(corners.size() - begin, ln);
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
            if (surface) surface->face(tok, ln);
        } else if (key == "vt" || key == "vn" || key == "vp" || key == "g" || key == "o" || key == "s" ||
                   key == "usemtl" || key == "mtllib") {
            // Texture, normals, grouping and materials do not affect geometry; the surface reads them.
            if (surface) surface->line(key, tok, content, ln);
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
    // The surface's errors after every error of the geometry, as if it were read after it.
    if (surface) surface->finish();
    return mesh;
}

}  // namespace

PolygonMesh parseObj(std::string_view text, const std::string& name) { return parse(text, name, nullptr); }

PolygonMesh parseObjWithSurface(std::string_view text, const std::string& name, Surface* surface) {
    SurfaceReader reader(name);
    PolygonMesh mesh = parse(text, name, &reader);
    *surface = std::move(reader.surface());
    return mesh;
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
