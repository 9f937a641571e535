#include "sparsedg/io/obj_surface.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"
#include "sparsedg/io/mesh_io.h"
#include "text_tokens.h"

namespace sdg {

namespace {

using namespace text;
namespace fs = std::filesystem;

constexpr size_t kMaxMaterialLibraryBytes = 1u << 20;

// The rest of `line` after its first token, without surrounding blanks: names may hold spaces.
std::string_view restOfLine(std::string_view content) {
    size_t p = 0;
    while (p < content.size() && isSpace(content[p])) ++p;
    while (p < content.size() && !isSpace(content[p])) ++p;
    while (p < content.size() && isSpace(content[p])) ++p;
    size_t end = content.size();
    while (end > p && isSpace(content[end - 1])) --end;
    return content.substr(p, end - p);
}

struct PendingCorner {
    long texcoord = 0;  // 1-based as resolved, 0: none
    long normal = 0;
};

struct PendingFace {
    size_t begin, end;  // corners
    int material;
    long line;
};

// "v", "v/vt", "v/vt/vn", "v//vn": the vt and vn parts (0: absent). False when malformed (the
// geometry parser reports those; here they cannot occur after it accepted the file).
bool cornerIndices(std::string_view corner, long& vt, long& vn) {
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
long resolved(long index, long count) { return index < 0 ? (index < -count ? 0 : count + index + 1) : index; }

void appendShortest(std::string& out, double value) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, res.ptr);
}

void appendFull(std::string& out, double value) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
    out.append(buf, res.ptr);
}

}  // namespace

Surface parseObjSurface(std::string_view text, const std::string& name) {
    std::vector<double> uv;
    long normals = 0;
    std::vector<PendingCorner> corners;
    std::vector<PendingFace> faces;
    std::vector<std::string> materials;
    std::map<std::string, int, std::less<>> materialIndex;
    std::vector<MaterialLibrary> libraries;
    int material = -1;
    bool anyTexcoord = false, anyNormal = false, anyPolygon = false;
    std::vector<std::string_view> tok;
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const long ln = lines.number();
        const std::string_view content = withoutComment(line);
        splitTokens(content, tok);
        if (tok.empty()) continue;
        const std::string_view key = tok[0];
        if (key == "vt") {
            if (tok.size() < 2 || tok.size() > 4)
                throw InputError(name, ln, "texture coordinate line needs 1 to 3 values, found " + std::to_string(tok.size() - 1));
            double u = 0, v = 0, w = 0;
            if (!parseDouble(tok[1], u) || (tok.size() > 2 && !parseDouble(tok[2], v)) || (tok.size() > 3 && !parseDouble(tok[3], w)))
                throw InputError(name, ln, "invalid or non-finite texture coordinate");
            uv.push_back(u);
            uv.push_back(v);
        } else if (key == "vn") {
            double n = 0;
            if (tok.size() != 4 || !parseDouble(tok[1], n) || !parseDouble(tok[2], n) || !parseDouble(tok[3], n))
                throw InputError(name, ln, "normal line needs 3 finite numbers");
            ++normals;
        } else if (key == "f") {
            PendingFace face{corners.size(), corners.size(), material, ln};
            const long texcoordCount = static_cast<long>(uv.size() / 2);
            for (size_t i = 1; i < tok.size(); ++i) {
                long vt = 0, vn = 0;
                if (!cornerIndices(tok[i], vt, vn)) throw InputError(name, ln, "invalid face corner " + quoted(tok[i]));
                PendingCorner c{resolved(vt, texcoordCount), resolved(vn, normals)};
                if (vt != 0 && c.texcoord == 0)
                    throw InputError(name, ln, "relative texture coordinate index " + std::to_string(vt) + " refers before the first");
                if (vn != 0 && c.normal == 0)
                    throw InputError(name, ln, "relative normal index " + std::to_string(vn) + " refers before the first");
                anyTexcoord = anyTexcoord || c.texcoord != 0;
                anyNormal = anyNormal || c.normal != 0;
                corners.push_back(c);
            }
            face.end = corners.size();
            if (face.end - face.begin < 3)
                throw InputError(name, ln, "face has " + std::to_string(face.end - face.begin) + " vertices (at least 3 needed)");
            anyPolygon = anyPolygon || face.end - face.begin > 3;
            faces.push_back(face);
        } else if (key == "usemtl") {
            const std::string_view material_name = restOfLine(content);
            if (material_name.empty()) throw InputError(name, ln, "usemtl without a material name");
            auto it = materialIndex.find(material_name);
            if (it == materialIndex.end()) {
                it = materialIndex.emplace(std::string(material_name), static_cast<int>(materials.size())).first;
                materials.emplace_back(material_name);
            }
            material = it->second;
        } else if (key == "mtllib") {
            const std::string_view library = restOfLine(content);
            if (library.empty()) throw InputError(name, ln, "mtllib without a file name");
            libraries.push_back({std::string(library), {}});
        }
    }
    const long texcoordCount = static_cast<long>(uv.size() / 2);
    Surface surface;
    size_t triangles = 0;
    for (const PendingFace& f : faces) {
        triangles += f.end - f.begin - 2;
        for (size_t c = f.begin; c < f.end; ++c) {
            if (corners[c].texcoord > texcoordCount)
                throw InputError(name, f.line, "texture coordinate index " + std::to_string(corners[c].texcoord) + " out of range (" +
                                                   std::to_string(texcoordCount) + " vt lines)");
            if (corners[c].normal > normals)
                throw InputError(name, f.line, "normal index " + std::to_string(corners[c].normal) + " out of range (" +
                                                   std::to_string(normals) + " vn lines)");
        }
    }
    const Eigen::Index M = static_cast<Eigen::Index>(triangles);
    if (anyTexcoord) {
        surface.texcoords.resize(texcoordCount, 2);
        std::copy(uv.begin(), uv.end(), surface.texcoords.data());
        surface.cornerTexcoords.resize(M, 3);
    }
    if (anyNormal) {
        surface.normalCount = static_cast<int>(std::min<long>(normals, std::numeric_limits<int>::max()));
        surface.cornerNormals.resize(M, 3);
    }
    const bool anyMaterial = std::any_of(faces.begin(), faces.end(), [](const PendingFace& f) { return f.material >= 0; });
    if (anyMaterial) {
        surface.materials = materials;
        surface.triangleMaterials.reserve(triangles);
    }
    Eigen::Index t = 0;
    for (const PendingFace& f : faces) {
        // Fan triangles (c0, ci, ci+1), as triangulate() makes them.
        for (size_t c = f.begin + 1; c + 1 < f.end; ++c, ++t) {
            const size_t corner[3] = {f.begin, c, c + 1};
            for (int k = 0; k < 3; ++k) {
                if (anyTexcoord) surface.cornerTexcoords(t, k) = static_cast<int>(corners[corner[k]].texcoord) - 1;
                if (anyNormal) surface.cornerNormals(t, k) = static_cast<int>(corners[corner[k]].normal) - 1;
            }
            if (anyMaterial) surface.triangleMaterials.push_back(f.material);
        }
    }
    surface.materialLibraries = libraries;
    if (anyPolygon && (anyTexcoord || anyNormal || anyMaterial || !libraries.empty()))
        for (const PendingFace& f : faces) surface.polygonSizes.push_back(static_cast<int>(f.end - f.begin));
    return surface;
}

void readMaterialLibraries(Surface& surface, const std::string& objPath) {
    const fs::path folder = fs::u8path(objPath).parent_path();
    for (MaterialLibrary& library : surface.materialLibraries) {
        library.text.clear();
        const fs::path name = fs::u8path(library.name);
        if (name.has_parent_path() || name.is_absolute() || library.name == "." || library.name == "..") continue;  // not beside the input
        const fs::path path = folder / name;
        std::error_code ec;
        if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > kMaxMaterialLibraryBytes || ec) continue;
        std::ifstream in(path, std::ios::binary);
        if (!in) continue;
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find('\0') != std::string::npos) continue;  // not a text file
        library.text = std::move(text);
    }
}

std::vector<std::string> writeMaterialLibraries(const std::string& folder, const Surface& surface) {
    std::vector<std::string> written;
    for (const MaterialLibrary& library : surface.materialLibraries) {
        if (library.text.empty()) continue;
        const fs::path name = fs::u8path(library.name);
        if (name.has_parent_path() || name.is_absolute()) continue;
        const fs::path target = fs::u8path(folder) / name;
        std::error_code ec;
        if (fs::exists(target, ec) || ec) continue;  // never overwrite: beside the input it is the input's own
        writeFileAtomically(target.u8string(), library.text);
        written.push_back(target.u8string());
    }
    return written;
}

void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces, const Surface& surface,
              const std::string& comment) {
    if (surface.empty()) {
        writeObj(path, vertices, faces, comment);
        return;
    }
    const std::string problem = surfaceInconsistency(surface, vertices.rows(), faces);
    if (!problem.empty()) throw Error("cannot write " + path + ": the surface does not fit the mesh: " + problem);
    std::string out;
    out.reserve(static_cast<size_t>(vertices.rows()) * 64 + static_cast<size_t>(faces.rows()) * 40 +
                static_cast<size_t>(surface.texcoords.rows()) * 40);
    if (!comment.empty()) {
        std::istringstream lines(comment);
        std::string line;
        while (std::getline(lines, line)) out += "# " + line + "\n";
    }
    for (const MaterialLibrary& library : surface.materialLibraries) out += "mtllib " + library.name + "\n";
    for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
        out += 'v';
        for (int k = 0; k < 3; ++k) {
            const double value = vertices(i, k);
            if (!std::isfinite(value)) throw Error("cannot write " + path + ": vertex " + std::to_string(i) + " is not finite");
            out += ' ';
            appendFull(out, value);
        }
        out += '\n';
    }
    if (surface.hasTexcoords())
        for (Eigen::Index i = 0; i < surface.texcoords.rows(); ++i) {
            out += "vt ";
            appendShortest(out, surface.texcoords(i, 0));
            out += ' ';
            appendShortest(out, surface.texcoords(i, 1));
            out += '\n';
        }
    if (surface.hasNormals()) {
        const Positions normals = slotNormals(vertices, faces, surface.cornerNormals, surface.normalCount);
        for (Eigen::Index i = 0; i < normals.rows(); ++i) {
            out += "vn";
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                appendShortest(out, normals(i, k));
            }
            out += '\n';
        }
    }
    const std::vector<int> first = polygonFirstTriangles(surface, faces.rows());
    int material = -1;
    for (size_t p = 0; p < first.size(); ++p) {
        const int t0 = first[p];
        const int size = surface.polygonSizes.empty() ? 3 : surface.polygonSizes[p];
        if (surface.hasMaterials()) {
            const int m = surface.triangleMaterials[static_cast<size_t>(t0)];
            // OBJ cannot go back to "no material": a triangle without one keeps the one before.
            if (m >= 0 && m != material) out += "usemtl " + surface.materials[static_cast<size_t>(m)] + "\n";
            if (m >= 0) material = m;
        }
        out += 'f';
        for (int k = 0; k < size; ++k) {
            // Corner k of the polygon: corners 0, 1, 2 of its first triangle, then corner 2 of the next ones.
            const Eigen::Index t = k < 3 ? t0 : t0 + k - 2;
            const int c = k < 3 ? k : 2;
            const int v = faces(t, c);
            if (v < 0 || v >= vertices.rows())
                throw Error("cannot write " + path + ": face " + std::to_string(t) + " has an out-of-range index");
            out += ' ';
            out += std::to_string(v + 1);
            const int vt = surface.hasTexcoords() ? surface.cornerTexcoords(t, c) : -1;
            const int vn = surface.hasNormals() ? surface.cornerNormals(t, c) : -1;
            if (vt >= 0 || vn >= 0) {
                out += '/';
                if (vt >= 0) out += std::to_string(vt + 1);
                if (vn >= 0) out += '/' + std::to_string(vn + 1);
            }
        }
        out += '\n';
    }
    writeFileAtomically(path, out);
    const fs::path folder = fs::u8path(path).parent_path();
    writeMaterialLibraries(folder.empty() ? std::string(".") : folder.u8string(), surface);
}

}  // namespace sdg
