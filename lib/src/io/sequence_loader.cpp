#include "sparsedg/io/sequence_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/mesh_io.h"
#include "sparsedg/geometry/mesh_validation.h"

namespace sdg {

namespace fs = std::filesystem;

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string polygonText(const std::vector<int>& polygon) {
    std::string s = "(";
    for (size_t i = 0; i < polygon.size(); ++i) s += (i ? " " : "") + std::to_string(polygon[i]);
    return s + ")";
}

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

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
        const std::string ext = lowerExtension(entry.path());
        if (ext != ".obj" && ext != ".off" && ext != ".ply") continue;
        std::error_code typeError;
        if (!entry.is_regular_file(typeError)) continue;  // folders named "x.obj", broken links
        names.push_back(name);
    }
    if (names.empty()) throw InputError(folder, 0, "no mesh files (.obj, .off or .ply) in the folder");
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
    for (int f = 0; f < total; ++f) {
        const std::string& file = files[static_cast<size_t>(f)];
        reportProgress(progress, {"loading", f + 1, total, 0.0, fileName(file)});
        PolygonMesh mesh = readMeshFile(file);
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
    return makeSequence(std::move(faces), std::move(frames), files);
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
