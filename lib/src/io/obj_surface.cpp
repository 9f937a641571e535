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
#include "sparsedg/io/material_textures.h"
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
        library.folder.clear();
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
        // Absolute: the textures it names are found from there wherever the result goes.
        library.folder = fs::absolute(folder, ec).lexically_normal().u8string();
        if (ec) library.folder.clear();
    }
}

std::vector<std::string> writeMaterialLibraries(const std::string& folder, const Surface& surface,
                                                std::vector<std::string>* written) {
    std::vector<std::string> names;
    for (const MaterialLibrary& library : surface.materialLibraries) {
        names.push_back(library.name);
        if (library.text.empty()) continue;
        const fs::path name = fs::u8path(library.name);
        if (name.has_parent_path() || name.is_absolute()) continue;
        const fs::path target = fs::u8path(folder) / name;
        std::error_code ec;
        // Exported into the input's own folder, the .mtl there is the input's (perhaps edited
        // since): it stays, and so do the textures it names.
        if (!library.folder.empty() && fs::exists(target, ec) && fs::equivalent(target, fs::u8path(library.folder) / name, ec)) continue;
        const std::string text = copyTextures(library, folder, written);
        bool wrote = false;
        names.back() = placeFile(folder, library.name, text, &wrote);
        if (wrote && written) written->push_back((fs::u8path(folder) / fs::u8path(names.back())).u8string());
    }
    return names;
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
    // The libraries first (and the textures they name): a name taken means another mtllib name.
    const fs::path folder = fs::u8path(path).parent_path();
    for (const std::string& library : writeMaterialLibraries(folder.empty() ? std::string(".") : folder.u8string(), surface))
        out += "mtllib " + library + "\n";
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
    auto group = surface.groupLines.begin();
    for (size_t p = 0; p < first.size(); ++p) {
        const int t0 = first[p];
        const int size = surface.polygonSizes.empty() ? 3 : surface.polygonSizes[p];
        for (; group != surface.groupLines.end() && group->polygon <= static_cast<int>(p); ++group) {
            out += group->line + "\n";
            // A new object or group names its material again (readers may start it without one).
            if (group->line[0] != 's') material = -1;
        }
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
    for (; group != surface.groupLines.end(); ++group) out += group->line + "\n";  // after the last face
    writeFileAtomically(path, out);
}

}  // namespace sdg
