// libFuzzer target for the strict frame readers: every input must either parse into a mesh that
// satisfies the reader's contract or throw sdg::Error; an OBJ the geometry parser accepts must
// give a surface (io/obj_file.h: parseObjWithSurface) that fits its triangles, or an InputError.
// Any other exception, a sanitizer report or a broken invariant is a bug. Build and run with
// tests/fuzz/run_fuzz.sh.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/off_file.h"
#include "sparsedg/io/ply_file.h"
#include "sparsedg/io/obj_surface.h"

namespace {

// What callers rely on: finite positions, polygons of >= 3 distinct in-range indices.
void checkContract(const sdg::PolygonMesh& mesh) {
    if (mesh.vertices.rows() == 0 || mesh.polygons.empty()) std::abort();
    if (!mesh.vertices.allFinite()) std::abort();
    size_t triangles = 0;
    for (const auto& polygon : mesh.polygons) {
        if (polygon.size() < 3) std::abort();
        for (size_t i = 0; i < polygon.size(); ++i) {
            if (polygon[i] < 0 || polygon[i] >= mesh.vertices.rows()) std::abort();
            for (size_t j = 0; j < i; ++j)
                if (polygon[i] == polygon[j]) std::abort();
        }
        triangles += polygon.size() - 2;
    }
    if (static_cast<size_t>(sdg::triangulate(mesh.polygons).rows()) != triangles) std::abort();
}

template <typename Parser>
void run(Parser parse, std::string_view text, const char* name) {
    try {
        checkContract(parse(text, name));
    } catch (const sdg::Error&) {
        // Rejected input: the expected outcome for most fuzz data.
    }
}

}  // namespace

// The surface of an OBJ whose geometry parsed: it fits the triangles (the table sizes and
// ranges surfaceInconsistency checks), or it is an InputError; the geometry read in the same
// pass (parseObjWithSurface) is parseObj's, and a file parseObj refuses is refused with it too.
void runObjSurface(std::string_view text) {
    sdg::PolygonMesh mesh;
    bool geometry = true;
    try {
        mesh = sdg::parseObj(text, "fuzz.obj");
    } catch (const sdg::Error&) {
        geometry = false;
    }
    try {
        sdg::Surface surface;
        const sdg::PolygonMesh same = sdg::parseObjWithSurface(text, "fuzz.obj", &surface);
        if (!geometry || same.vertices != mesh.vertices || same.polygons != mesh.polygons) std::abort();
        if (!sdg::surfaceInconsistency(surface, mesh.vertices.rows(), sdg::triangulate(mesh.polygons)).empty()) std::abort();
    } catch (const sdg::InputError&) {
    }
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    run(sdg::parseObj, text, "fuzz.obj");
    runObjSurface(text);
    run(sdg::parseOff, text, "fuzz.off");
    run(sdg::parsePly, text, "fuzz.ply");
    return 0;
}
