// The reference SPLOCS tool's HDF5 files (Neumann et al. 2013's splocs scripts): the animation it
// reads and writes, `verts` F x N x 3 and `tris` M x 3, and the components file it writes,
// `default`, `tris`, `comp000`... The HDF5 calls: io/hdf5/hdf5_file.h.
#include "sparsedg/io/splocs_files.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "hdf5/hdf5_file.h"
#include "result_consistency.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/make_sequence.h"
#include "sparsedg/io/result_file.h"

namespace sdg {

using hdf5::Id;
using hdf5::Reader;
using hdf5::shapeText;
using hdf5::Writer;

MeshSequence loadSplocsAnimation(const std::string& path) {
    std::vector<Positions> frames;
    Triangles faces;
    {
        std::lock_guard<std::mutex> lock(hdf5::mutex());
        Id file = hdf5::openForReading(path);
        Reader in(file.get(), path);
        try {
            std::vector<hsize_t> vertDims, triDims;
            in.shape("/verts", H5T_FLOAT).swap(vertDims);
            if (vertDims.size() != 3 || vertDims[2] != 3)
                in.fail("dataset /verts has shape " + shapeText(vertDims) + ", expected F x N x 3");
            in.shape("/tris", H5T_INTEGER).swap(triDims);
            if (triDims.size() != 2 || triDims[1] != 3)
                in.fail("dataset /tris has shape " + shapeText(triDims) + ", expected M x 3");
            const hsize_t F = vertDims[0], N = vertDims[1];
            if (F == 0 || N == 0) in.fail("dataset /verts is empty");
            const std::vector<double> verts = in.doubles("/verts", &vertDims);
            const std::vector<int64_t> tris = in.integers("/tris", &triDims);
            faces.resize(static_cast<Eigen::Index>(triDims[0]), 3);
            for (size_t i = 0; i < tris.size(); ++i) {
                if (tris[i] < 0 || static_cast<hsize_t>(tris[i]) >= N)
                    in.fail("dataset /tris: triangle " + std::to_string(i / 3) + " refers to vertex " +
                            std::to_string(tris[i]) + " but there are " + std::to_string(N) + " vertices");
                faces.data()[i] = static_cast<int>(tris[i]);
            }
            const size_t frameSize = static_cast<size_t>(N) * 3;
            for (hsize_t f = 0; f < F; ++f) {
                Positions p(static_cast<Eigen::Index>(N), 3);
                std::copy(verts.begin() + f * frameSize, verts.begin() + (f + 1) * frameSize, p.data());
                frames.push_back(std::move(p));
            }
        } catch (const std::bad_alloc&) {
            in.fail("the datasets are too large to load (damaged file?)");
        }
    }
    std::vector<std::string> names;
    const std::string base = std::filesystem::path(path).filename().string();
    for (size_t f = 0; f < frames.size(); ++f) names.push_back(base + " frame " + std::to_string(f));
    // The same checks as a folder of frames (NaN, reference mesh validity).
    return makeSequence(std::move(faces), std::move(frames), std::move(names));
}

void saveSplocsComponents(const std::string& path, const Decomposition& d) {
    // The reference tool's components are displacements: only a displacement representation has them.
    if (!d.representation().posesAreDisplacements())
        throw ParameterError("cannot save " + path +
                             ": the SPLOCS components format holds vertex displacements; this is a deformation-gradient "
                             "result (method dg)");
    const std::string problem = resultInconsistency(d);
    if (!problem.empty()) throw ParameterError("cannot save " + path + ": inconsistent decomposition: " + problem);
    const Eigen::Index V = d.reference.rows();
    // Frame 0 is the rest placement (its motion, if any, is the identity).
    const Positions rest = d.normalization.toInput(d.reference);
    const Eigen::Matrix<int64_t, Eigen::Dynamic, 3, Eigen::RowMajor> tris = d.faces.cast<int64_t>();

    std::lock_guard<std::mutex> lock(hdf5::mutex());
    hdf5::silenceErrors();
    hdf5::writeAtomically(path, [&](Writer& out) {
        const hsize_t dims[2] = {static_cast<hsize_t>(V), 3};
        out.doubles("/default", {dims[0], dims[1]}, rest.data());
        out.int64s("/tris", {static_cast<hsize_t>(tris.rows()), 3}, tris.data());
        for (int k = 0; k < d.componentCount(); ++k) {
            Positions shape = rest;
            for (Eigen::Index v = 0; v < V; ++v)
                for (int j = 0; j < 3; ++j) shape(v, j) += d.solution.components(k, 3 * v + j) * d.normalization.scale;
            char name[32];
            std::snprintf(name, sizeof(name), "/comp%03d", k);
            out.doubles(name, {dims[0], dims[1]}, shape.data());
        }
    });
}

void saveSplocsAnimation(const std::string& path, const MeshSequence& sequence) {
    const Eigen::Index F = sequence.frameCount(), N = sequence.vertexCount();
    if (F == 0 || N == 0) throw ParameterError("cannot save " + path + ": the sequence has no frames or no vertices");
    // F x N x 3 row-major: frame after frame, each N x 3 row-major like Positions.
    std::vector<double> verts(static_cast<size_t>(F) * static_cast<size_t>(N) * 3);
    for (Eigen::Index f = 0; f < F; ++f) {
        const Positions& p = sequence.frames[static_cast<size_t>(f)];
        if (p.rows() != N)
            throw ParameterError("cannot save " + path + ": frame " + std::to_string(f) + " has " + std::to_string(p.rows()) +
                                 " vertices, frame 0 has " + std::to_string(N));
        std::copy(p.data(), p.data() + N * 3, verts.begin() + f * N * 3);
    }
    const Eigen::Matrix<int64_t, Eigen::Dynamic, 3, Eigen::RowMajor> tris = sequence.faces.cast<int64_t>();

    std::lock_guard<std::mutex> lock(hdf5::mutex());
    hdf5::silenceErrors();
    hdf5::writeAtomically(path, [&](Writer& out) {
        out.setDeflateLevel(9);  // archived data: size matters more than the seconds of writing
        out.doubles("/verts", {static_cast<hsize_t>(F), static_cast<hsize_t>(N), 3}, verts.data(), true);
        out.int64s("/tris", {static_cast<hsize_t>(tris.rows()), 3}, tris.data(), true);
    });
}

Importer splocsAnimationImporter() {
    Importer importer;
    importer.name = "Reference SPLOCS animation";
    importer.extensions = {".h5", ".hdf5"};
    importer.canRead = [](const std::string& path) { return isHdf5File(path) && !isResultFile(path); };
    importer.read = [](const std::string& path, const ImportOptions&, const ProgressCallback& progress) {
        reportProgress(progress, {"loading", 1, 1, 0.0, path});
        return loadSplocsAnimation(path);
    };
    return importer;
}

}  // namespace sdg
