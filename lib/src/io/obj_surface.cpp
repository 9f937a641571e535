#include "sparsedg/io/obj_surface.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"
#include "sparsedg/io/obj_file.h"

namespace sdg {

namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxMaterialLibraryBytes = 1u << 20;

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
    Surface surface;
    parseObjWithSurface(text, name, &surface);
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
