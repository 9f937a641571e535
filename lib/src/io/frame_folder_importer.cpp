#include "sparsedg/io/frame_folder_importer.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/io/off_file.h"
#include "sparsedg/io/ply_file.h"
#include "sparsedg/io/make_sequence.h"

namespace sdg {

namespace fs = std::filesystem;

namespace {

struct FrameFormat {
    const char* extension;
    PolygonMesh (*parse)(std::string_view text, const std::string& name);
    bool binary;  // may hold NUL bytes
};

// The frame file formats: the only list of them.
constexpr FrameFormat kFrameFormats[] = {
    {".obj", parseObj, false},
    {".off", parseOff, false},
    {".ply", parsePly, true},  // ASCII or binary little-endian
};

const FrameFormat* formatOf(const std::string& extension) {
    for (const FrameFormat& f : kFrameFormats)
        if (extension == f.extension) return &f;
    return nullptr;
}

// ".obj, .off or .ply"
std::string extensionList() {
    const std::vector<std::string>& all = frameFileExtensions();
    std::string s;
    for (size_t i = 0; i < all.size(); ++i) s += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i];
    return s;
}

std::string polygonText(const std::vector<int>& polygon) {
    std::string s = "(";
    for (size_t i = 0; i < polygon.size(); ++i) s += (i ? " " : "") + std::to_string(polygon[i]);
    return s + ")";
}

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

bool isDigit(char c) { return c >= '0' && c <= '9'; }

bool isFolder(const std::string& path) {
    std::error_code ec;
    return fs::is_directory(fs::u8path(path), ec);
}

}  // namespace

const std::vector<std::string>& frameFileExtensions() {
    static const std::vector<std::string> extensions = [] {
        std::vector<std::string> e;
        for (const FrameFormat& f : kFrameFormats) e.emplace_back(f.extension);
        return e;
    }();
    return extensions;
}

Importer frameFolderImporter() {
    Importer importer;
    importer.name = "OBJ, OFF or PLY frames";
    importer.extensions = frameFileExtensions();
    importer.readsFolders = true;
    // Any folder: listFrameFiles says precisely what is wrong with one that has no frames.
    importer.canRead = [](const std::string& path) { return isFolder(path) || formatOf(lowerCaseExtension(path)) != nullptr; };
    importer.read = [](const std::string& path, const ImportOptions&, const ProgressCallback& progress) {
        if (isFolder(path)) return loadSequenceFolder(path, progress);
        const fs::path folder = fs::u8path(path).parent_path();  // a frame file stands for its folder
        return loadSequenceFolder(folder.empty() ? std::string(".") : folder.u8string(), progress);
    };
    return importer;
}

PolygonMesh readMeshFile(const std::string& path) { return readMeshFile(path, nullptr); }

PolygonMesh readMeshFile(const std::string& path, Surface* surface) {
    const std::string ext = lowerCaseExtension(path);
    const FrameFormat* format = formatOf(ext);
    if (!format) throw InputError(path, 0, "unsupported file type '" + ext + "' (expected " + extensionList() + ")");
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(path, 0, "is a folder, not a mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
    // Read straight into the string (the size is only a hint: whatever follows is appended).
    std::string text;
    std::error_code sizeError;
    const std::uintmax_t size = fs::is_regular_file(path, sizeError) ? fs::file_size(path, sizeError) : 0;
    if (!sizeError && size > 0) {
        text.resize(static_cast<size_t>(size));
        in.read(text.data(), static_cast<std::streamsize>(size));
        text.resize(static_cast<size_t>(in.gcount()));
        if (in.bad()) throw InputError(path, 0, "read error");
        in.clear(in.rdstate() & ~std::ios::failbit & ~std::ios::eofbit);
    }
    if (in.peek() != std::char_traits<char>::eof()) {
        std::ostringstream buffer;
        buffer << in.rdbuf();
        text += buffer.str();
    }
    if (in.bad()) throw InputError(path, 0, "read error");
    if (text.empty()) throw InputError(path, 0, "empty file");
    if (surface) *surface = Surface();
    if (format->binary) return format->parse(text, path);
    // Text formats: a NUL byte means binary junk (or a mis-named file); say so instead of
    // reporting a confusing syntax error somewhere in it.
    size_t nul = text.find('\0');
    if (nul != std::string::npos) {
        long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n'));
        throw InputError(path, line, "binary data in a text mesh file");
    }
    if (!surface || format->parse != parseObj) return format->parse(text, path);
    // An OBJ's geometry and surface from one pass.
    PolygonMesh mesh = parseObjWithSurface(text, path, surface);
    readMaterialLibraries(*surface, path);
    return mesh;
}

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

std::vector<std::string> listFrameFiles(const std::string& folder) {
    std::error_code ec;
    const fs::path dir(folder);
    if (!fs::exists(dir, ec)) throw InputError(folder, 0, "folder does not exist");
    if (!fs::is_directory(dir, ec)) throw InputError(folder, 0, "is not a folder");
    std::vector<std::string> names;
    fs::directory_iterator it(dir, ec);
    if (ec) throw InputError(folder, 0, "cannot list the folder: " + ec.message());
    for (const fs::directory_entry& entry : it) {
        const std::string name = entry.path().filename().string();
        // Hidden files are skipped: macOS "._frame1.obj" resource forks and the temporary
        // ".name.tmp-*" siblings of writeFileAtomically are not frames.
        if (name.empty() || name[0] == '.') continue;
        if (!formatOf(lowerCaseExtension(entry.path().string()))) continue;
        std::error_code typeError;
        if (!entry.is_regular_file(typeError)) continue;  // folders named "x.obj", broken links
        names.push_back(name);
    }
    if (names.empty()) throw InputError(folder, 0, "no mesh files (" + extensionList() + ") in the folder");
    std::sort(names.begin(), names.end(), naturalLess);
    std::vector<std::string> paths;
    paths.reserve(names.size());
    for (const std::string& n : names) paths.push_back((dir / n).string());
    return paths;
}

// A folder with a single frame loads fine: viewing or validating one mesh is useful, and the
// decomposition itself refuses sequences that are too short.
MeshSequence loadSequenceFolder(const std::string& folder, const ProgressCallback& progress) {
    const std::vector<std::string> files = listFrameFiles(folder);
    const int total = static_cast<int>(files.size());
    std::vector<Positions> frames;
    frames.reserve(files.size());
    std::vector<std::vector<int>> referencePolygons;
    Triangles faces;
    Surface surface;  // frame 0's: the reference's texture coordinates, normals and materials
    for (int f = 0; f < total; ++f) {
        const std::string& file = files[static_cast<size_t>(f)];
        reportProgress(progress, {"loading", f + 1, total, 0.0, fileName(file)});
        PolygonMesh mesh = readMeshFile(file, f == 0 ? &surface : nullptr);
        if (f == 0) {
            faces = triangulate(mesh.polygons);
            referencePolygons = std::move(mesh.polygons);
        } else {
            const std::string& first = files[0];
            if (mesh.vertices.rows() != frames[0].rows())
                throw InputError(file, 0, "has " + std::to_string(mesh.vertices.rows()) + " vertices but " + fileName(first) +
                                              " has " + std::to_string(frames[0].rows()));
            // Compare polygons, not triangles, so the face index matches the files.
            const size_t common = std::min(mesh.polygons.size(), referencePolygons.size());
            for (size_t p = 0; p < common; ++p)
                if (mesh.polygons[p] != referencePolygons[p])
                    throw InputError(file, 0, "face " + std::to_string(p) + " is " + polygonText(mesh.polygons[p]) + " but in " +
                                                  fileName(first) + " it is " + polygonText(referencePolygons[p]) +
                                                  " (0-based vertex indices; every frame needs the same face list)");
            if (mesh.polygons.size() != referencePolygons.size())
                throw InputError(file, 0, "has " + std::to_string(mesh.polygons.size()) + " faces but " + fileName(first) + " has " +
                                              std::to_string(referencePolygons.size()) + " (first extra or missing face: " +
                                              std::to_string(common) + ")");
        }
        frames.push_back(std::move(mesh.vertices));
    }
    MeshSequence sequence = makeSequence(std::move(faces), std::move(frames), files);
    sequence.surface = std::move(surface);
    return sequence;
}

}  // namespace sdg
