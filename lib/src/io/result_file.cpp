// Decomposition results as one HDF5 file (the HDF5 calls: io/hdf5/hdf5_file.h; the reference
// SPLOCS tool's HDF5 files: io/splocs_files.h).
//
// Result file layout, format "sparsedg-result" version 4 (version 1 to 3 files still load: versions
// 2 to 4 only add optional groups and datasets, each listed below with what its absence means). Arrays are row-major (C order), so h5py
// returns exactly these shapes. b = 3 numbers per element for method "vertex" (elements E = V
// vertices), b = 9 for "dg" (elements E = M triangles).
//
//   / (root) attributes (from method to lambda_scaling: one per parameter row of the settings
//   table, decompose/settings_schema.h, which is what reads and writes them)
//     format            string   "sparsedg-result"
//     version           int32    4 (1 to 3 are read too)
//     method            string   "dg" | "vertex"
//     K                 int32    number of components
//     d_min, d_max      float64  support radii (normalised units)
//     lambda, rho       float64  sparsity weight, ADMM penalty
//     iterations        int32    outer iterations asked for
//     admm_iterations   int32    ADMM steps per outer iteration
//     tolerance         float64  relative convergence tolerance (0 = fixed iteration count)
//     constraint        string   "nonnegative" | "signed"
//     component_solver  string   "automatic" | "admm" | "fast"
//     compat            int32    0/1, reference-compatibility pipeline
//     solver_compat     int32    0/1, reference-compatibility solver steps
//     align             int32    0/1, rigid alignment before normalising
//     heat_time_factor  float64  m of the heat method
//     global_motion     string   "auto" | "on" | "off", the setting (docs/method.md section 9)
//     rotation_lifting  string   "auto" | "on" | "off", the setting
//     stretch           string   "linear" | "log", stretch representation of the features
//     lambda_scaling         string "none", "sqrt" or "linear": lambda per block of b numbers
//     global_motion_applied  int32  0/1, frames are reproduced with their motion re-applied
//     rotations_lifted       int32  0/1, rotation vectors were made consistent
//     data_scale        float64  the 1/std(X) factor the solver applied
//     iterations_run    int32    outer iterations actually run
//   /mesh/faces                  int32    M x 3      0-based vertex indices
//   /mesh/reference              float64  V x 3      frame 0 in the decomposition's space
//   /normalization/offset        float64  3          input = normalised * scale + offset
//   /normalization/scale         float64  scalar
//   /frames/names                string   F          where each frame came from
//   /frames/motions/rotation     float64  F x 3 x 3  only if frame motions were kept: R of
//   /frames/motions/translation  float64  F x 3      x_aligned = x R^T + t (row vectors)
//   /sequences/names             string   S          optional (absent: one sequence, as in version 1
//   /sequences/origins           string   S          files): the S >= 2 sequences trained on as one set,
//   /sequences/first_frames      int32    S          each one's name, input path as given, first frame and
//   /sequences/frame_counts      int32    S          frame count; they follow each other and cover F
//   /weights                     float64  F x K
//   /components                  float64  K x (b E)  element i in columns b i .. b i + b - 1, in
//                                                    feature units (normalised displacement or q)
//   /lambda                      float64  K x E      final per-element penalties (scaled space)
//   /centres                     int32    K          support centre (element index) per component
//   /objective                   float64  n          objective after each outer iteration
//   /poses/names                 string   P          optional (version 2): the pose library's
//   /poses/weights               float64  P x K      named poses, in library order; names unique
//                                                    and non-empty. Absent = an empty library.
//   /poses/edit_pose             int32    L          optional (version 4; absent: no pose has
//   /poses/edit_radius           float64  L          edits): the poses' local edits
//   /poses/edit_change           float64  L x K      (core/edited_pose.h), in order: the pose each
//   /poses/edit_centre_counts    int32    L          belongs to (non-decreasing), its radius, weight
//   /poses/edit_centres          int32    N          changes and centre count; then all centres
//   /poses/edit_offsets          float64  N x 3      (vertex indices) and their offsets (input units;
//                                                    an edit without offsets is stored as zeros)
//   /poses/edit_hold_counts      int32    L          optional (absent: none): how many held vertices
//                                                    follow each edit's centres in edit_centres and
//                                                    edit_offsets (N counts them too)
//   /lambda_choice/lambda        float64  C          optional (absent: lambda was given, not chosen):
//   /lambda_choice/validation_erms float64 C         lambda_choice "validation"'s candidates, each
//   /lambda_choice/moving_share  float64  C          one's validation E_rms (x1000) and mean moving
//   /lambda_choice/chosen        int32    scalar     share; the index chosen; the inner training and
//   /lambda_choice/frames        int32    2          validation frame counts (pipeline/lambda_choice.h)
//   /lambda_choice/dead_components int32 C          optional (absent: 0 each): each one's dead components
//   /noise_level/vertex          float64  3          optional (absent: not measured): the training
//   /noise_level/noisy           int32    scalar     frames' median vertex jitter, motion (input
//                                                    units) and jitter / motion; 1: noisy as
//                                                    captures can be (decompose/noise_level.h)
//   /surface/...                                     optional (version 3): what the input said about
//                                                    the reference's surface (core/surface.h), for
//                                                    the exports; absent = nothing (a file without
//                                                    vt, vn, usemtl, or version 1 and 2 files). Each
//                                                    dataset is optional on its own:
//   /surface/texcoords           float64  T x 2      (u, v), OBJ's convention (v up)
//   /surface/corner_texcoords    int32    M x 3      row of texcoords per triangle corner, -1: none
//   /surface/corner_normals      int32    M x 3      normal slot per corner, -1: none (normals are
//   /surface/normal_count        int32    scalar     recomputed per pose); the number of slots
//   /surface/materials           string   G          material names, in order of first use
//   /surface/triangle_materials  int32    M          material of each triangle, -1: none
//   /surface/material_libraries  string   L          OBJ mtllib names as written
//   /surface/material_library_texts string L         their texts when they were beside the input
//                                                    (else empty), written next to exported OBJs
//   /surface/material_library_folders string L       optional: the absolute folder each was read
//                                                    from (else empty), where its textures are
//   /surface/group_lines         string   N          the OBJ's o, g and s lines, in file order
//   /surface/group_line_faces    int32    N          the faces before each (the face count: at the end)
//   /surface/polygon_sizes       int32    P          the input's polygons (fan-triangulated, in order)
//   /surface/source_vertices     int32    N          per vertex of the input file, its vertex (-1:
//                                                    dropped); absent: the file's own order
// Strings are fixed-length, null-padded UTF-8 (h5py: bytes; use .decode() or .asstr()). Every
// non-empty array is chunked with a Fletcher-32 checksum (scalars are compact), /components and /lambda (mostly zeros)
// also shuffle + deflate; h5py reads all of that transparently. The file format is HDF5 1.10
// (checksummed metadata; readers need HDF5 >= 1.10). Values are stored bit for bit (IEEE 754 LE).
//
// Files are written through an AtomicFile (io/atomic_file.h: a temporary sibling, synced and
// renamed over the target), so a failed save never damages an existing file.
#include "sparsedg/io/result_file.h"

#include <cstdint>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "hdf5/hdf5_file.h"
#include "result_consistency.h"
#include "result_poses.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/decompose/settings_schema.h"

namespace sdg {

namespace {

using hdf5::Id;
using hdf5::Reader;
using hdf5::RowMatrix;
using hdf5::shapeText;
using hdf5::toMatrix;
using hdf5::Writer;

constexpr const char* kFormat = "sparsedg-result";
constexpr int kVersion = 4;
// Oldest version this build reads: versions 2 to 4 added only optional groups and datasets
// (/poses, /surface, /poses/edit_*), so version 1 files load as-is.
constexpr int kOldestReadableVersion = 1;
// An integer dataset of `rows` x `cols` (cols 0: one-dimensional, rows entries) as ints, every
// value in [minimum, INT32_MAX].
std::vector<int> readInts(const Reader& in, const std::string& name, hsize_t rows, hsize_t cols, int64_t minimum,
                          const std::string& meaning) {
    std::vector<hsize_t> dims;
    in.open(name, H5T_INTEGER, &dims);
    const std::vector<hsize_t> expected = cols ? std::vector<hsize_t>{rows, cols} : std::vector<hsize_t>{rows};
    in.expectShape(name, dims, expected, meaning);
    const std::vector<int64_t> values = in.integers(name, &dims);
    std::vector<int> out(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        if (values[i] < minimum || values[i] > INT32_MAX)
            in.fail("dataset " + name + ": entry " + std::to_string(i) + " is " + std::to_string(values[i]) + ", out of range");
        out[i] = static_cast<int>(values[i]);
    }
    return out;
}


Triangles toTriangles(const std::vector<int>& values, hsize_t rows) {
    Triangles t(static_cast<Eigen::Index>(rows), 3);
    std::copy(values.begin(), values.end(), t.data());
    return t;
}

// The optional group /lambda_choice (absent: no choice was made).
LambdaChoiceReport readLambdaChoice(const Reader& in) {
    LambdaChoiceReport choice;
    if (!in.exists("/lambda_choice")) return choice;
    std::vector<hsize_t> dims;
    const std::vector<double> lambdas = in.doubles("/lambda_choice/lambda", &dims);
    const std::vector<double> erms = in.doubles("/lambda_choice/validation_erms", &dims);
    const std::vector<double> moving = in.doubles("/lambda_choice/moving_share", &dims);
    if (lambdas.empty() || erms.size() != lambdas.size() || moving.size() != lambdas.size())
        in.fail("the datasets of /lambda_choice have " + std::to_string(lambdas.size()) + " lambdas, " +
                std::to_string(erms.size()) + " errors and " + std::to_string(moving.size()) + " moving shares");
    const std::vector<int64_t> chosen = in.integers("/lambda_choice/chosen", &dims);
    const std::vector<int64_t> frames = in.integers("/lambda_choice/frames", &dims);
    if (chosen.size() != 1 || chosen[0] < 0 || chosen[0] >= static_cast<int64_t>(lambdas.size()))
        in.fail("dataset /lambda_choice/chosen must be one index of the " + std::to_string(lambdas.size()) + " candidates");
    if (frames.size() != 2) in.fail("dataset /lambda_choice/frames must hold 2 frame counts");
    std::vector<int64_t> dead(lambdas.size(), 0);  // files from before the count: none counted
    if (in.exists("/lambda_choice/dead_components")) {
        dead = in.integers("/lambda_choice/dead_components", &dims);
        if (dead.size() != lambdas.size())
            in.fail("dataset /lambda_choice/dead_components has " + std::to_string(dead.size()) + " counts for " +
                    std::to_string(lambdas.size()) + " candidates");
    }
    for (size_t i = 0; i < lambdas.size(); ++i)
        choice.candidates.push_back({lambdas[i], erms[i], moving[i], static_cast<int>(dead[i])});
    choice.chosen = static_cast<int>(chosen[0]);
    choice.trainingFrames = static_cast<int>(frames[0]);
    choice.validationFrames = static_cast<int>(frames[1]);
    return choice;
}

// The optional group /noise_level (absent: not measured).
NoiseLevel readNoiseLevel(const Reader& in) {
    NoiseLevel level;
    if (!in.exists("/noise_level")) return level;
    std::vector<hsize_t> dims;
    const std::vector<double> vertex = in.doubles("/noise_level/vertex", &dims);
    const std::vector<int64_t> noisy = in.integers("/noise_level/noisy", &dims);
    if (vertex.size() != 3) in.fail("dataset /noise_level/vertex must hold 3 values (jitter, motion, their ratio)");
    if (noisy.size() != 1 || (noisy[0] != 0 && noisy[0] != 1)) in.fail("dataset /noise_level/noisy must be one 0 or 1");
    level.medianNoise = vertex[0];
    level.medianMotion = vertex[1];
    level.medianRatio = vertex[2];
    level.noisy = noisy[0] == 1;
    return level;
}

// The optional group /surface (absent: an empty surface). Shapes are checked against M (the
// triangles) before anything is read; the values by surfaceInconsistency with the whole result.
Surface readSurface(const Reader& in, hsize_t M) {
    Surface s;
    if (!in.exists("/surface")) return s;
    std::vector<hsize_t> dims;
    if (in.exists("/surface/texcoords")) {
        in.open("/surface/texcoords", H5T_FLOAT, &dims);
        if (dims.size() != 2 || dims[1] != 2) in.fail("dataset /surface/texcoords has shape " + shapeText(dims) + ", expected T x 2");
        const hsize_t T = dims[0];
        s.texcoords = toMatrix(in.doubles("/surface/texcoords", &dims), T, 2);
    }
    if (in.exists("/surface/corner_texcoords"))
        s.cornerTexcoords = toTriangles(readInts(in, "/surface/corner_texcoords", M, 3, -1, "M x 3"), M);
    if (in.exists("/surface/corner_normals")) {
        s.cornerNormals = toTriangles(readInts(in, "/surface/corner_normals", M, 3, -1, "M x 3"), M);
        const auto countDims = in.shape("/surface/normal_count", H5T_INTEGER);
        if (!countDims.empty() && countDims != std::vector<hsize_t>{1})
            in.fail("dataset /surface/normal_count has shape " + shapeText(countDims) + ", expected a scalar");
        const int64_t count = in.integers("/surface/normal_count", &dims).at(0);
        if (count < 0 || count > INT32_MAX) in.fail("dataset /surface/normal_count is out of range");
        s.normalCount = static_cast<int>(count);
    }
    if (in.exists("/surface/triangle_materials")) {
        s.triangleMaterials = readInts(in, "/surface/triangle_materials", M, 0, -1, "M");
        s.materials = in.strings("/surface/materials", &dims);
    }
    if (in.exists("/surface/material_libraries")) {
        const std::vector<std::string> names = in.strings("/surface/material_libraries", &dims);
        std::vector<std::string> texts;
        if (in.exists("/surface/material_library_texts")) texts = in.strings("/surface/material_library_texts", &dims);
        if (!texts.empty() && texts.size() != names.size())
            in.fail("/surface: " + std::to_string(names.size()) + " material libraries but " + std::to_string(texts.size()) + " texts");
        std::vector<std::string> folders;
        if (in.exists("/surface/material_library_folders")) folders = in.strings("/surface/material_library_folders", &dims);
        if (!folders.empty() && folders.size() != names.size())
            in.fail("/surface: " + std::to_string(names.size()) + " material libraries but " + std::to_string(folders.size()) + " folders");
        for (size_t i = 0; i < names.size(); ++i)
            s.materialLibraries.push_back({names[i], texts.empty() ? std::string() : texts[i], folders.empty() ? std::string() : folders[i]});
    }
    if (in.exists("/surface/group_lines")) {
        const std::vector<std::string> lines = in.strings("/surface/group_lines", &dims);
        const std::vector<int> faces = readInts(in, "/surface/group_line_faces", lines.size(), 0, 0, "one per group line");
        for (size_t i = 0; i < lines.size(); ++i) s.groupLines.push_back({faces[i], lines[i]});
    }
    if (in.exists("/surface/polygon_sizes")) {
        const auto sizeDims = in.shape("/surface/polygon_sizes", H5T_INTEGER);
        if (sizeDims.size() != 1 || sizeDims[0] > M) in.fail("dataset /surface/polygon_sizes has shape " + shapeText(sizeDims) + ", expected at most M");
        s.polygonSizes = readInts(in, "/surface/polygon_sizes", sizeDims[0], 0, 3, "P");
    }
    if (in.exists("/surface/source_vertices")) {
        const auto sourceDims = in.shape("/surface/source_vertices", H5T_INTEGER);
        if (sourceDims.size() != 1) in.fail("dataset /surface/source_vertices has shape " + shapeText(sourceDims) + ", expected N");
        s.sourceVertices = readInts(in, "/surface/source_vertices", sourceDims[0], 0, -1, "N");
    }
    return s;
}

Decomposition readDecomposition(const Id& file, const std::string& path) {
    Reader in(file.get(), path);
    if (!in.hasAttribute("format") || in.stringAttribute("format") != kFormat)
        in.fail(std::string("not a SparseDG result file (root attribute format is not \"") + kFormat + "\")");
    const int version = in.intAttribute("version");
    if (version < kOldestReadableVersion || version > kVersion)
        in.fail("result file version " + std::to_string(version) + " is not supported (this build reads versions " +
                std::to_string(kOldestReadableVersion) + " to " + std::to_string(kVersion) + ")");

    Decomposition d;
    DecompositionSettings& s = d.settings;
    // Every parameter of the result, as the settings table names and types it.
    for (const Setting& setting : settingsSchema()) {
        if (!setting.isResultParameter()) continue;
        const std::string context = std::string("attribute ") + setting.attribute;
        try {
            if (setting.valueInOlderFiles && !in.hasAttribute(setting.attribute)) {
                setting.set(s, setting.valueInOlderFiles, context);
                continue;
            }
            switch (setting.type) {
                case SettingType::Integer:
                case SettingType::Boolean: setting.setValue(s, in.intAttribute(setting.attribute), context); break;
                case SettingType::Real: setting.setValue(s, in.doubleAttribute(setting.attribute), context); break;
                case SettingType::Choice: setting.set(s, in.stringAttribute(setting.attribute), context); break;
            }
        } catch (const ParameterError& e) {
            in.fail(e.what());
        }
    }
    d.globalMotionApplied = in.intAttribute("global_motion_applied") != 0;
    d.rotationsLifted = in.intAttribute("rotations_lifted") != 0;
    d.solution.dataScale = in.doubleAttribute("data_scale");
    d.solution.iterationsRun = in.intAttribute("iterations_run");

    // Shapes first, so that a mismatch is reported before anything large is read.
    const auto faceDims = in.shape("/mesh/faces", H5T_INTEGER);
    const auto refDims = in.shape("/mesh/reference", H5T_FLOAT);
    const auto weightDims = in.shape("/weights", H5T_FLOAT);
    if (faceDims.size() != 2 || faceDims[1] != 3) in.fail("dataset /mesh/faces has shape " + shapeText(faceDims) + ", expected M x 3");
    if (refDims.size() != 2 || refDims[1] != 3) in.fail("dataset /mesh/reference has shape " + shapeText(refDims) + ", expected V x 3");
    if (weightDims.size() != 2) in.fail("dataset /weights has shape " + shapeText(weightDims) + ", expected F x K");
    const hsize_t M = faceDims[0], V = refDims[0], F = weightDims[0], K = weightDims[1];
    if (K != static_cast<hsize_t>(s.solver.components))
        in.fail("dataset /weights has " + std::to_string(K) + " columns but attribute K is " +
                std::to_string(s.solver.components));
    const Representation& representation = representationOf(s.method);
    const bool perTriangle = representation.elementsAreTriangles();
    const hsize_t E = perTriangle ? M : V, b = static_cast<hsize_t>(representation.blockSize());
    const std::string elements = perTriangle ? "M" : "V";
    in.expectShape("/components", in.shape("/components", H5T_FLOAT), {K, b * E},
                   "K x (" + std::to_string(b) + " " + elements + ")");
    in.expectShape("/lambda", in.shape("/lambda", H5T_FLOAT), {K, E}, "K x " + elements);
    in.expectShape("/centres", in.shape("/centres", H5T_INTEGER), {K}, "K");
    const auto objectiveDims = in.shape("/objective", H5T_FLOAT);
    if (objectiveDims.size() != 1) in.fail("dataset /objective has shape " + shapeText(objectiveDims) + ", expected one dimension");
    const auto nameDims = in.shape("/frames/names", H5T_STRING);
    if (nameDims != std::vector<hsize_t>{F} && nameDims != std::vector<hsize_t>{0})
        in.fail("dataset /frames/names has shape " + shapeText(nameDims) + ", expected F = " + std::to_string(F));
    in.expectShape("/normalization/offset", in.shape("/normalization/offset", H5T_FLOAT), {3}, "3");
    const auto scaleDims = in.shape("/normalization/scale", H5T_FLOAT);
    if (!scaleDims.empty() && scaleDims != std::vector<hsize_t>{1})
        in.fail("dataset /normalization/scale has shape " + shapeText(scaleDims) + ", expected a scalar");
    const bool motions = in.exists("/frames/motions");
    if (motions) {
        in.expectShape("/frames/motions/rotation", in.shape("/frames/motions/rotation", H5T_FLOAT), {F, 3, 3}, "F x 3 x 3");
        in.expectShape("/frames/motions/translation", in.shape("/frames/motions/translation", H5T_FLOAT), {F, 3}, "F x 3");
    }

    std::vector<hsize_t> dims;
    const std::vector<int64_t> faces = in.integers("/mesh/faces", &dims);
    d.faces.resize(static_cast<Eigen::Index>(M), 3);
    for (size_t i = 0; i < faces.size(); ++i) {
        if (faces[i] < 0 || static_cast<hsize_t>(faces[i]) >= V)
            in.fail("dataset /mesh/faces: triangle " + std::to_string(i / 3) + " refers to vertex " +
                    std::to_string(faces[i]) + " but there are " + std::to_string(V) + " vertices");
        d.faces.data()[i] = static_cast<int>(faces[i]);
    }
    d.reference = toMatrix(in.doubles("/mesh/reference", &dims), V, 3);
    const std::vector<double> offset = in.doubles("/normalization/offset", &dims);
    d.normalization.offset = Eigen::RowVector3d(offset[0], offset[1], offset[2]);
    d.normalization.scale = in.doubles("/normalization/scale", &dims).at(0);
    d.frameNames = in.strings("/frames/names", &dims);
    if (motions) {
        const std::vector<double> rotation = in.doubles("/frames/motions/rotation", &dims);
        const std::vector<double> translation = in.doubles("/frames/motions/translation", &dims);
        d.frameMotions.resize(static_cast<size_t>(F));
        for (size_t f = 0; f < d.frameMotions.size(); ++f) {
            for (int i = 0; i < 3; ++i) {
                for (int j = 0; j < 3; ++j) d.frameMotions[f].rotation(i, j) = rotation[9 * f + 3 * i + j];
                d.frameMotions[f].translation(i) = translation[3 * f + i];
            }
        }
    }
    if (in.exists("/sequences")) {
        const std::vector<std::string> names = in.strings("/sequences/names", &dims);
        const std::vector<std::string> origins = in.strings("/sequences/origins", &dims);
        const std::vector<int64_t> firsts = in.integers("/sequences/first_frames", &dims);
        const std::vector<int64_t> counts = in.integers("/sequences/frame_counts", &dims);
        if (origins.size() != names.size() || firsts.size() != names.size() || counts.size() != names.size())
            in.fail("the datasets of /sequences have " + std::to_string(names.size()) + " names, " +
                    std::to_string(origins.size()) + " origins, " + std::to_string(firsts.size()) + " first frames and " +
                    std::to_string(counts.size()) + " frame counts");
        for (size_t i = 0; i < names.size(); ++i) {
            if (firsts[i] < 0 || counts[i] < 0 || firsts[i] > static_cast<int64_t>(F) || counts[i] > static_cast<int64_t>(F))
                in.fail("/sequences: sequence " + std::to_string(i) + " lies outside the " + std::to_string(F) + " frames");
            d.sequences.push_back({names[i], origins[i], static_cast<int>(firsts[i]), static_cast<int>(counts[i])});
        }
    }
    d.solution.weights = toMatrix(in.doubles("/weights", &dims), F, K);
    d.solution.components = toMatrix(in.doubles("/components", &dims), K, b * E);
    d.solution.penalties = toMatrix(in.doubles("/lambda", &dims), K, E);
    for (int64_t c : in.integers("/centres", &dims)) {
        if (c < 0 || static_cast<hsize_t>(c) >= E)
            in.fail("dataset /centres: centre " + std::to_string(c) + " is not one of the " + std::to_string(E) + " elements");
        d.solution.centres.push_back(static_cast<int>(c));
    }
    d.solution.objective = in.doubles("/objective", &dims);
    d.poses = readPoseLibrary(in, K, static_cast<hsize_t>(d.reference.rows()));
    d.lambdaChoice = readLambdaChoice(in);
    d.noiseLevel = readNoiseLevel(in);
    d.surface = readSurface(in, M);
    const std::string problem = resultInconsistency(d);
    if (!problem.empty()) in.fail(problem);
    return d;
}


}  // namespace

void saveDecomposition(const std::string& path, const Decomposition& d) { saveDecomposition(path, d, d.poses); }

void saveDecomposition(const std::string& path, const Decomposition& d, const PoseLibrary& poses) {
    std::string problem = resultInconsistency(d);
    if (problem.empty()) problem = resultPoseLibraryInconsistency(poses, d.componentCount(), d.reference.rows());
    if (!problem.empty()) throw ParameterError("cannot save " + path + ": inconsistent decomposition: " + problem);
    const hsize_t V = static_cast<hsize_t>(d.reference.rows()), M = static_cast<hsize_t>(d.faces.rows());
    const hsize_t F = static_cast<hsize_t>(d.solution.weights.rows()), K = static_cast<hsize_t>(d.solution.weights.cols());
    const hsize_t E = static_cast<hsize_t>(d.elementCount());

    std::lock_guard<std::mutex> lock(hdf5::mutex());
    hdf5::silenceErrors();
    hdf5::writeAtomically(path, [&](Writer& out) {
        const DecompositionSettings& s = d.settings;
        out.attribute("format", std::string(kFormat));
        out.attribute("version", kVersion);
        for (const Setting& setting : settingsSchema()) {
            if (!setting.isResultParameter()) continue;
            for (const char* name : {setting.attribute, setting.legacyAttribute}) {
                if (!name) continue;
                switch (setting.type) {
                    case SettingType::Integer:
                    case SettingType::Boolean: out.attribute(name, static_cast<int>(setting.value(s))); break;
                    case SettingType::Real: out.attribute(name, setting.value(s)); break;
                    case SettingType::Choice: out.attribute(name, setting.get(s)); break;
                }
            }
        }
        out.attribute("global_motion_applied", d.globalMotionApplied ? 1 : 0);
        out.attribute("rotations_lifted", d.rotationsLifted ? 1 : 0);
        out.attribute("data_scale", d.solution.dataScale);
        out.attribute("iterations_run", d.solution.iterationsRun);

        out.group("/mesh");
        static_assert(sizeof(int) == sizeof(int32_t), "faces are stored as int32");
        out.int32s("/mesh/faces", {M, 3}, d.faces.data());
        out.doubles("/mesh/reference", {V, 3}, d.reference.data());

        out.group("/normalization");
        out.doubles("/normalization/offset", {3}, d.normalization.offset.data());
        out.doubles("/normalization/scale", {}, &d.normalization.scale);

        out.group("/frames");
        out.strings("/frames/names", d.frameNames);
        if (!d.frameMotions.empty()) {
            out.group("/frames/motions");
            std::vector<double> rotation, translation;
            for (const RigidMotion& m : d.frameMotions) {
                for (int i = 0; i < 3; ++i) {
                    for (int j = 0; j < 3; ++j) rotation.push_back(m.rotation(i, j));
                    translation.push_back(m.translation(i));
                }
            }
            out.doubles("/frames/motions/rotation", {F, 3, 3}, rotation.data());
            out.doubles("/frames/motions/translation", {F, 3}, translation.data());
        }

        if (!d.sequences.empty()) {
            out.group("/sequences");
            std::vector<std::string> names, origins;
            std::vector<int32_t> firsts, counts;
            for (const SequenceRange& r : d.sequences) {
                names.push_back(r.name);
                origins.push_back(r.origin);
                firsts.push_back(r.firstFrame);
                counts.push_back(r.frameCount);
            }
            const hsize_t S = d.sequences.size();
            out.strings("/sequences/names", names);
            out.strings("/sequences/origins", origins);
            out.int32s("/sequences/first_frames", {S}, firsts.data());
            out.int32s("/sequences/frame_counts", {S}, counts.data());
        }

        // Eigen::MatrixXd is column-major; HDF5 and h5py expect row-major.
        const RowMatrix weights = d.solution.weights, components = d.solution.components, lambda = d.solution.penalties;
        out.doubles("/weights", {F, K}, weights.data());
        out.doubles("/components", {K, static_cast<hsize_t>(d.blockSize()) * E}, components.data(), true);
        out.doubles("/lambda", {K, E}, lambda.data(), true);
        const std::vector<int32_t> centres(d.solution.centres.begin(), d.solution.centres.end());
        out.int32s("/centres", {K}, centres.data());
        out.doubles("/objective", {d.solution.objective.size()}, d.solution.objective.data());

        const LambdaChoiceReport& choice = d.lambdaChoice;
        if (!choice.empty()) {
            out.group("/lambda_choice");
            std::vector<double> lambdas, erms, moving;
            std::vector<int32_t> dead;
            for (const LambdaCandidate& c : choice.candidates) {
                lambdas.push_back(c.lambda);
                erms.push_back(c.validationErms);
                moving.push_back(c.movingShare);
                dead.push_back(c.deadComponents);
            }
            const hsize_t C = choice.candidates.size();
            out.doubles("/lambda_choice/lambda", {C}, lambdas.data());
            out.doubles("/lambda_choice/validation_erms", {C}, erms.data());
            out.doubles("/lambda_choice/moving_share", {C}, moving.data());
            out.int32s("/lambda_choice/dead_components", {C}, dead.data());
            const int32_t chosen = choice.chosen;
            out.int32s("/lambda_choice/chosen", {}, &chosen);
            const int32_t frames[2] = {choice.trainingFrames, choice.validationFrames};
            out.int32s("/lambda_choice/frames", {2}, frames);
        }
        if (d.noiseLevel.measured()) {
            out.group("/noise_level");
            const double vertex[3] = {d.noiseLevel.medianNoise, d.noiseLevel.medianMotion, d.noiseLevel.medianRatio};
            out.doubles("/noise_level/vertex", {3}, vertex);
            const int32_t noisy = d.noiseLevel.noisy ? 1 : 0;
            out.int32s("/noise_level/noisy", {}, &noisy);
        }

        if (!poses.empty()) {
            out.group("/poses");
            std::vector<std::string> names;
            RowMatrix poseWeights(poses.size(), static_cast<Eigen::Index>(K));
            for (int p = 0; p < poses.size(); ++p) {
                names.push_back(poses.at(p).name);
                poseWeights.row(p) = poses.at(p).weights.transpose();
            }
            out.strings("/poses/names", names);
            out.doubles("/poses/weights", {static_cast<hsize_t>(poses.size()), K}, poseWeights.data());
            writePoseEdits(out, poses, K);
        }

        const Surface& surface = d.surface;
        if (!surface.empty()) {
            out.group("/surface");
            if (surface.hasTexcoords()) {
                out.doubles("/surface/texcoords", {static_cast<hsize_t>(surface.texcoords.rows()), 2}, surface.texcoords.data());
                out.int32s("/surface/corner_texcoords", {M, 3}, surface.cornerTexcoords.data());
            }
            if (surface.hasNormals()) {
                out.int32s("/surface/corner_normals", {M, 3}, surface.cornerNormals.data());
                const int32_t count = surface.normalCount;
                out.int32s("/surface/normal_count", {}, &count);
            }
            if (surface.hasMaterials()) {
                out.strings("/surface/materials", surface.materials);
                out.int32s("/surface/triangle_materials", {M}, surface.triangleMaterials.data());
            }
            if (!surface.materialLibraries.empty()) {
                std::vector<std::string> names, texts, folders;
                for (const MaterialLibrary& l : surface.materialLibraries) {
                    names.push_back(l.name);
                    texts.push_back(l.text);
                    folders.push_back(l.folder);
                }
                out.strings("/surface/material_libraries", names);
                out.strings("/surface/material_library_texts", texts);
                out.strings("/surface/material_library_folders", folders);
            }
            if (!surface.groupLines.empty()) {
                std::vector<std::string> lines;
                std::vector<int32_t> faces;
                for (const GroupLine& g : surface.groupLines) {
                    lines.push_back(g.line);
                    faces.push_back(g.polygon);
                }
                out.strings("/surface/group_lines", lines);
                out.int32s("/surface/group_line_faces", {faces.size()}, faces.data());
            }
            if (surface.hasPolygons())
                out.int32s("/surface/polygon_sizes", {surface.polygonSizes.size()}, surface.polygonSizes.data());
            if (!surface.sourceVertices.empty())
                out.int32s("/surface/source_vertices", {surface.sourceVertices.size()}, surface.sourceVertices.data());
        }
    });
}

Decomposition loadDecomposition(const std::string& path) {
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    try {
        return readDecomposition(hdf5::openForReading(path), path);
    } catch (const std::bad_alloc&) {
        throw InputError(path, 0, "the datasets are too large to load (damaged file?)");
    } catch (const std::length_error&) {
        throw InputError(path, 0, "the datasets are too large to load (damaged file?)");
    }
}

Decomposition loadDecompositionFromMemory(const void* data, size_t size, const std::string& name) {
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    try {
        return readDecomposition(hdf5::openImageForReading(data, size, name), name);
    } catch (const std::bad_alloc&) {
        throw InputError(name, 0, "the datasets are too large to load (damaged file?)");
    } catch (const std::length_error&) {
        throw InputError(name, 0, "the datasets are too large to load (damaged file?)");
    }
}

bool isHdf5File(const std::string& path) { return hdf5::isHdf5(path); }

bool isResultFile(const std::string& path) {
    if (!isHdf5File(path)) return false;
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    try {
        Id file = hdf5::openForReading(path);
        const Reader in(file.get(), path);
        return in.hasAttribute("format") && in.stringAttribute("format") == kFormat;
    } catch (const InputError&) {
        return false;  // damaged: whatever it is, it cannot be opened as a result
    }
}

}  // namespace sdg
