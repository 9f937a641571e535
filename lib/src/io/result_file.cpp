// Decomposition results as one HDF5 file, and the reference SPLOCS tool's HDF5 files.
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

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/atomic_file.h"
#include "sparsedg/io/make_sequence.h"
#include "sparsedg/decompose/settings_schema.h"

namespace sdg {

namespace {

constexpr const char* kFormat = "sparsedg-result";
constexpr int kVersion = 4;
// Oldest version this build reads: versions 2 to 4 added only optional groups and datasets
// (/poses, /surface, /poses/edit_*), so version 1 files load as-is.
constexpr int kOldestReadableVersion = 1;

// HDF5 may not be thread-safe in every build; all our calls into it go through one lock.
std::mutex& hdf5Mutex() {
    static std::mutex m;
    return m;
}

// Errors become exceptions with our own messages; HDF5's stack dump on stderr is only noise.
void silenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// Owns one HDF5 identifier.
class Id {
public:
    using Closer = herr_t (*)(hid_t);
    Id() = default;
    Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Id(const Id&) = delete;
    Id& operator=(const Id&) = delete;
    Id(Id&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = H5I_INVALID_HID; }
    Id& operator=(Id&& other) noexcept {
        if (this != &other) {
            close();
            id_ = other.id_;
            closer_ = other.closer_;
            other.id_ = H5I_INVALID_HID;
        }
        return *this;
    }
    ~Id() { close(); }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // Returns false if closing failed (for files: data may not have reached the disk).
    bool close() {
        bool ok = true;
        if (id_ >= 0 && closer_) ok = closer_(id_) >= 0;
        id_ = H5I_INVALID_HID;
        return ok;
    }

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string shapeText(const std::vector<hsize_t>& dims) {
    if (dims.empty()) return "scalar";
    std::string s;
    for (size_t i = 0; i < dims.size(); ++i) s += (i ? " x " : "") + std::to_string(dims[i]);
    return s;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// ---------------------------------------------------------------------------------------------
// Writing

class Writer {
public:
    Writer(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}

    Id group(const std::string& name) {
        Id g(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!g.valid()) fail("group " + name);
        return g;
    }

    void attribute(const std::string& name, const std::string& value) {
        Id type = stringType(value.size());
        std::vector<char> text(std::max<size_t>(value.size(), 1), '\0');
        std::copy(value.begin(), value.end(), text.begin());
        writeAttribute(name, type.get(), type.get(), text.data());
    }
    void attribute(const std::string& name, int value) {
        const int32_t v = value;
        writeAttribute(name, H5T_STD_I32LE, H5T_NATIVE_INT32, &v);
    }
    void attribute(const std::string& name, double value) {
        writeAttribute(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
    }

    void doubles(const std::string& name, const std::vector<hsize_t>& dims, const double* data, bool compress = false) {
        dataset(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, data, compress);
    }
    void int32s(const std::string& name, const std::vector<hsize_t>& dims, const int32_t* data) {
        dataset(name, H5T_STD_I32LE, H5T_NATIVE_INT32, dims, data, false);
    }
    void int64s(const std::string& name, const std::vector<hsize_t>& dims, const int64_t* data, bool compress = false) {
        dataset(name, H5T_STD_I64LE, H5T_NATIVE_INT64, dims, data, compress);
    }
    // Deflate level of compressed datasets: 1 (fast) for results, 9 for archived animations.
    void setDeflateLevel(unsigned level) { deflateLevel_ = level; }
    void strings(const std::string& name, const std::vector<std::string>& values) {
        size_t width = 1;
        for (const auto& v : values) width = std::max(width, v.size());
        std::vector<char> packed(values.size() * width, '\0');
        for (size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), packed.begin() + i * width);
        Id type = stringType(width);
        dataset(name, type.get(), type.get(), {values.size()}, packed.data(), false);
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw Error("cannot save " + path_ + ": writing " + what + " failed");
    }

private:
    // Fixed-length, null-padded UTF-8 (numpy "S" in h5py). Not variable-length: those live in
    // HDF5's global heap, and libhdf5 1.10 crashes on a damaged global heap instead of failing.
    static Id stringType(size_t width) {
        Id t(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(t.get(), std::max<size_t>(width, 1));
        H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
        H5Tset_cset(t.get(), H5T_CSET_UTF8);
        return t;
    }

    void writeAttribute(const std::string& name, hid_t fileType, hid_t memType, const void* value) {
        Id space(H5Screate(H5S_SCALAR), H5Sclose);
        Id a(H5Acreate2(file_, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!a.valid() || H5Awrite(a.get(), memType, value) < 0) fail("attribute " + name);
    }

    static bool filterAvailable(H5Z_filter_t filter) {
        unsigned config = 0;
        return H5Zfilter_avail(filter) > 0 && H5Zget_filter_info(filter, &config) >= 0 &&
               (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED);
    }

    void dataset(const std::string& name, hid_t fileType, hid_t memType, const std::vector<hsize_t>& dims,
                 const void* data, bool compress) {
        hsize_t count = 1;
        for (hsize_t d : dims) count *= d;
        Id space(dims.empty() ? H5Screate(H5S_SCALAR)
                              : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                 H5Sclose);
        Id create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        if (!space.valid() || !create.valid()) fail("dataset " + name);
        // Chunked (about 1 MiB per chunk) so that every non-empty array carries a Fletcher-32
        // checksum: a damaged file fails to load instead of loading wrong numbers. Zero-sized
        // and scalar datasets cannot be chunked.
        if (!dims.empty() && count > 0 && filterAvailable(H5Z_FILTER_FLETCHER32)) {
            const hsize_t limit = 131072;
            std::vector<hsize_t> chunk = dims;
            hsize_t tail = 1;
            for (size_t i = 1; i < dims.size(); ++i) tail *= dims[i];
            if (dims.size() == 2 && tail > limit) {
                chunk[0] = 1;
                chunk[1] = limit;
            } else {
                chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], limit / std::max<hsize_t>(tail, 1)));
            }
            const bool deflate = compress && count >= 4096 && filterAvailable(H5Z_FILTER_DEFLATE);
            if (H5Pset_chunk(create.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
                (deflate && (H5Pset_shuffle(create.get()) < 0 || H5Pset_deflate(create.get(), deflateLevel_) < 0)) ||
                H5Pset_fletcher32(create.get()) < 0)
                fail("dataset " + name + " (filters)");
        } else if (dims.empty() && H5Pset_layout(create.get(), H5D_COMPACT) < 0) {
            // A scalar lives inside the (checksummed) object header.
            fail("dataset " + name);
        }
        Id ds(H5Dcreate2(file_, name.c_str(), fileType, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
              H5Dclose);
        if (!ds.valid()) fail("dataset " + name);
        if (count > 0 && H5Dwrite(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
            fail("dataset " + name);
        if (!ds.close()) fail("dataset " + name);
    }

    hid_t file_;
    std::string path_;
    unsigned deflateLevel_ = 1;
};

// Runs `write` on a fresh HDF5 file at the temporary path of an AtomicFile, then commits it.
template <typename WriteFn>
void writeHdf5Atomically(const std::string& path, WriteFn write) {
    AtomicFile target(path);
    {
        Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        // The 1.10 file format: superblock, object headers and chunk indexes carry checksums,
        // so a damaged file is reported instead of misread (readable by HDF5 >= 1.10, h5py).
        H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST);
        Id file(H5Fcreate(target.temporaryPath().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
        if (!file.valid()) throw Error("cannot save " + path + ": HDF5 cannot create " + target.temporaryPath());
        Writer writer(file.get(), path);
        write(writer);
        if (H5Fflush(file.get(), H5F_SCOPE_LOCAL) < 0 || !file.close())
            throw Error("cannot save " + path + ": closing the HDF5 file failed (disk full?)");
    }
    target.commit();
}

// ---------------------------------------------------------------------------------------------
// Consistency of a Decomposition (shared by save and load so both enforce the same contract)

// Returns an empty string if consistent, else what is wrong, naming the dataset.
std::string inconsistency(const Decomposition& d) {
    const Eigen::Index V = d.reference.rows(), M = d.faces.rows();
    const Eigen::Index E = d.elementCount(), b = d.blockSize();
    const Eigen::Index F = d.solution.weights.rows(), K = d.solution.weights.cols();
    for (Eigen::Index t = 0; t < M; ++t)
        for (int j = 0; j < 3; ++j)
            if (d.faces(t, j) < 0 || d.faces(t, j) >= V)
                return "/mesh/faces: triangle " + std::to_string(t) + " refers to vertex " + std::to_string(d.faces(t, j)) +
                       " of " + std::to_string(V);
    if (d.settings.solver.components != K)
        return "attribute K = " + std::to_string(d.settings.solver.components) + " but /weights has " +
               std::to_string(K) + " columns";
    if (d.solution.components.rows() != K || d.solution.components.cols() != b * E)
        return "/components is " + std::to_string(d.solution.components.rows()) + " x " +
               std::to_string(d.solution.components.cols()) + ", expected K x (b * elements) = " + std::to_string(K) +
               " x " + std::to_string(b * E);
    if (d.solution.penalties.rows() != K || d.solution.penalties.cols() != E)
        return "/lambda is " + std::to_string(d.solution.penalties.rows()) + " x " + std::to_string(d.solution.penalties.cols()) +
               ", expected K x elements = " + std::to_string(K) + " x " + std::to_string(E);
    if (static_cast<Eigen::Index>(d.solution.centres.size()) != K)
        return "/centres has " + std::to_string(d.solution.centres.size()) + " entries, expected K = " + std::to_string(K);
    for (size_t k = 0; k < d.solution.centres.size(); ++k)
        if (d.solution.centres[k] < 0 || d.solution.centres[k] >= E)
            return "/centres: centre " + std::to_string(d.solution.centres[k]) + " of component " + std::to_string(k) +
                   " is not one of the " + std::to_string(E) + " elements";
    if (!d.frameNames.empty() && static_cast<Eigen::Index>(d.frameNames.size()) != F)
        return "/frames/names has " + std::to_string(d.frameNames.size()) + " entries, expected F = " + std::to_string(F);
    if (!d.frameMotions.empty() && static_cast<Eigen::Index>(d.frameMotions.size()) != F)
        return "/frames/motions has " + std::to_string(d.frameMotions.size()) + " frames, expected F = " +
               std::to_string(F);
    const std::string sequences = rangeInconsistency(d.sequences, static_cast<int>(F));
    if (!sequences.empty()) return "/sequences: " + sequences;
    return surfaceInconsistency(d.surface, V, d.faces);
}

// Empty if `poses` can be stored with a decomposition of K components.
std::string poseLibraryInconsistency(const PoseLibrary& poses, Eigen::Index K, Eigen::Index V) {
    if (poses.empty()) return {};
    if (poses.componentCount() != K)
        return "/poses holds poses of " + std::to_string(poses.componentCount()) + " weights, expected K = " + std::to_string(K);
    for (const NamedPose& pose : poses.poses())
        for (const LocalEdit& edit : pose.edits) {
            const std::string problem = localEditProblem(edit, K, V);
            if (!problem.empty()) return "/poses: pose \"" + pose.name + "\": " + problem;
        }
    return {};
}

// ---------------------------------------------------------------------------------------------
// Reading

class Reader {
public:
    Reader(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& message) const { throw InputError(path_, 0, message); }

    // True if every component of the absolute `name` exists.
    bool exists(const std::string& name) const {
        size_t pos = 0;
        while ((pos = name.find('/', pos + 1)) != std::string::npos)
            if (H5Lexists(file_, name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
        return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0;
    }

    // Opens a dataset and checks its element class; `dims` receives its shape.
    Id open(const std::string& name, H5T_class_t expectedClass, std::vector<hsize_t>* dims) const {
        if (!exists(name)) fail("dataset " + name + " is missing");
        Id ds(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!ds.valid()) fail(name + " is not a readable dataset");
        Id type(H5Dget_type(ds.get()), H5Tclose);
        const H5T_class_t cls = H5Tget_class(type.get());
        if (cls != expectedClass) fail("dataset " + name + " has the wrong element type (" + className(expectedClass) + " expected)");
        Id space(H5Dget_space(ds.get()), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        if (rank < 0) fail("dataset " + name + " has an unreadable shape");
        dims->assign(static_cast<size_t>(rank), 0);
        if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims->data(), nullptr);
        return ds;
    }

    std::vector<hsize_t> shape(const std::string& name, H5T_class_t cls) const {
        std::vector<hsize_t> dims;
        open(name, cls, &dims);
        return dims;
    }

    void expectShape(const std::string& name, const std::vector<hsize_t>& actual, const std::vector<hsize_t>& expected,
                     const std::string& meaning) const {
        if (actual != expected)
            fail("dataset " + name + " has shape " + shapeText(actual) + ", expected " + meaning + " = " +
                 shapeText(expected));
    }

    // Whole dataset converted to double (float32 or float64 on disk).
    std::vector<double> doubles(const std::string& name, std::vector<hsize_t>* dims) const {
        Id ds = open(name, H5T_FLOAT, dims);
        std::vector<double> values(count(*dims));
        read(name, ds.get(), H5T_NATIVE_DOUBLE, values.data(), values.size());
        return values;
    }
    std::vector<int64_t> integers(const std::string& name, std::vector<hsize_t>* dims) const {
        Id ds = open(name, H5T_INTEGER, dims);
        std::vector<int64_t> values(count(*dims));
        read(name, ds.get(), H5T_NATIVE_INT64, values.data(), values.size());
        return values;
    }

    std::vector<std::string> strings(const std::string& name, std::vector<hsize_t>* dims) const {
        Id ds = open(name, H5T_STRING, dims);
        if (dims->size() != 1) fail("dataset " + name + " must be one-dimensional");
        const size_t n = static_cast<size_t>((*dims)[0]);
        std::vector<std::string> out;
        if (n == 0) return out;
        Id fileType(H5Dget_type(ds.get()), H5Tclose);
        Id memType(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_cset(memType.get(), H5Tget_cset(fileType.get()));
        if (H5Tis_variable_str(fileType.get()) > 0) {
            H5Tset_size(memType.get(), H5T_VARIABLE);
            std::vector<char*> buffer(n, nullptr);
            if (H5Dread(ds.get(), memType.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0)
                fail("cannot read dataset " + name + " (truncated or damaged file)");
            for (char* s : buffer) out.emplace_back(s ? s : "");
            Id space(H5Dget_space(ds.get()), H5Sclose);
#if H5_VERSION_GE(1, 12, 0)
            H5Treclaim(memType.get(), space.get(), H5P_DEFAULT, buffer.data());
#else
            H5Dvlen_reclaim(memType.get(), space.get(), H5P_DEFAULT, buffer.data());
#endif
        } else {
            const size_t size = H5Tget_size(fileType.get());
            // The file's own padding: a null-terminated memory type would drop the last character.
            H5Tset_size(memType.get(), size);
            H5Tset_strpad(memType.get(), H5T_STR_NULLPAD);
            std::vector<char> buffer(n * size);
            if (H5Dread(ds.get(), memType.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0)
                fail("cannot read dataset " + name + " (truncated or damaged file)");
            for (size_t i = 0; i < n; ++i) out.emplace_back(&buffer[i * size], strnlen(&buffer[i * size], size));
        }
        return out;
    }

    bool hasAttribute(const std::string& name) const { return H5Aexists(file_, name.c_str()) > 0; }

    std::string stringAttribute(const std::string& name) const {
        Id a = openAttribute(name, H5T_STRING);
        Id fileType(H5Aget_type(a.get()), H5Tclose);
        Id memType(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_cset(memType.get(), H5Tget_cset(fileType.get()));
        if (H5Tis_variable_str(fileType.get()) > 0) {
            H5Tset_size(memType.get(), H5T_VARIABLE);
            char* text = nullptr;
            if (H5Aread(a.get(), memType.get(), &text) < 0 || !text) fail("cannot read attribute " + name);
            std::string value(text);
            H5free_memory(text);
            return value;
        }
        const size_t size = H5Tget_size(fileType.get());
        H5Tset_size(memType.get(), size);
        H5Tset_strpad(memType.get(), H5T_STR_NULLPAD);
        std::vector<char> buffer(size + 1, '\0');
        if (H5Aread(a.get(), memType.get(), buffer.data()) < 0) fail("cannot read attribute " + name);
        return std::string(buffer.data(), strnlen(buffer.data(), size));
    }
    int intAttribute(const std::string& name) const {
        Id a = openAttribute(name, H5T_INTEGER);
        int64_t v = 0;
        if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) fail("cannot read attribute " + name);
        if (v < INT32_MIN || v > INT32_MAX) fail("attribute " + name + " is out of range");
        return static_cast<int>(v);
    }
    double doubleAttribute(const std::string& name) const {
        Id a = openAttribute(name, H5T_FLOAT);
        double v = 0;
        if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot read attribute " + name);
        return v;
    }

private:
    static std::string className(H5T_class_t cls) {
        switch (cls) {
            case H5T_FLOAT: return "floating point";
            case H5T_INTEGER: return "integer";
            case H5T_STRING: return "string";
            default: return "other";
        }
    }
    static size_t count(const std::vector<hsize_t>& dims) {
        hsize_t n = 1;
        for (hsize_t d : dims) n *= d;
        return static_cast<size_t>(n);
    }
    void read(const std::string& name, hid_t ds, hid_t memType, void* buffer, size_t n) const {
        if (n > 0 && H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) < 0)
            fail("cannot read dataset " + name + " (truncated or damaged file)");
    }
    Id openAttribute(const std::string& name, H5T_class_t cls) const {
        if (!hasAttribute(name)) fail("attribute " + name + " is missing");
        Id a(H5Aopen(file_, name.c_str(), H5P_DEFAULT), H5Aclose);
        if (!a.valid()) fail("cannot open attribute " + name);
        Id type(H5Aget_type(a.get()), H5Tclose);
        if (H5Tget_class(type.get()) != cls) fail("attribute " + name + " has the wrong type (" + className(cls) + " expected)");
        Id space(H5Aget_space(a.get()), H5Sclose);
        if (H5Sget_simple_extent_npoints(space.get()) != 1) fail("attribute " + name + " must be a single value");
        return a;
    }

    hid_t file_;
    std::string path_;
};

// Opens an existing file read-only, with the checks every loader needs.
Id openForReading(const std::string& path) {
    silenceHdf5();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, 0, "no such file");
    if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path, 0, "not an HDF5 file");
    Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
#if H5_VERSION_GE(1, 10, 7)
    // Read-only opens need no lock; file systems without locking must still work.
    H5Pset_file_locking(fapl.get(), false, true);
#endif
    Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
    if (!file.valid()) throw InputError(path, 0, "cannot open the HDF5 file (truncated or damaged)");
    return file;
}

// Opens the `size` bytes at `data` as an HDF5 file held in memory (the core driver with a file
// image: nothing is read from or written to disk); `name` names it in messages.
Id openImageForReading(const void* data, size_t size, const std::string& name) {
    silenceHdf5();
    if (!data || size == 0) throw InputError(name, 0, "empty file");
    Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    // The image is copied into the property list; no backing store.
    if (!fapl.valid() || H5Pset_fapl_core(fapl.get(), 1 << 16, false) < 0 ||
        H5Pset_file_image(fapl.get(), const_cast<void*>(data), size) < 0)
        throw InputError(name, 0, "cannot hold the HDF5 file in memory");
    Id file(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
    if (!file.valid()) throw InputError(name, 0, "not an HDF5 file, or a truncated or damaged one");
    return file;
}

RowMatrix toMatrix(const std::vector<double>& values, hsize_t rows, hsize_t cols) {
    RowMatrix m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    if (!values.empty()) std::copy(values.begin(), values.end(), m.data());
    return m;
}

// The optional /poses/edit_* datasets: each pose's local edits (absent: none), checked against the
// P poses, K components and V vertices.
std::vector<std::vector<LocalEdit>> readPoseEdits(const Reader& in, hsize_t P, hsize_t K, hsize_t V) {
    std::vector<std::vector<LocalEdit>> edits(static_cast<size_t>(P));
    if (!in.exists("/poses/edit_pose")) return edits;
    const auto poseDims = in.shape("/poses/edit_pose", H5T_INTEGER);
    if (poseDims.size() != 1) in.fail("dataset /poses/edit_pose has shape " + shapeText(poseDims) + ", expected L");
    const hsize_t L = poseDims[0];
    in.expectShape("/poses/edit_radius", in.shape("/poses/edit_radius", H5T_FLOAT), {L}, "L");
    in.expectShape("/poses/edit_change", in.shape("/poses/edit_change", H5T_FLOAT), {L, K}, "L x K");
    in.expectShape("/poses/edit_centre_counts", in.shape("/poses/edit_centre_counts", H5T_INTEGER), {L}, "L");
    std::vector<hsize_t> dims;
    const std::vector<int64_t> owner = in.integers("/poses/edit_pose", &dims);
    const std::vector<double> radius = in.doubles("/poses/edit_radius", &dims);
    const RowMatrix change = toMatrix(in.doubles("/poses/edit_change", &dims), L, K);
    const std::vector<int64_t> counts = in.integers("/poses/edit_centre_counts", &dims);
    std::vector<int64_t> holdCounts(static_cast<size_t>(L), 0);
    if (in.exists("/poses/edit_hold_counts")) {
        in.expectShape("/poses/edit_hold_counts", in.shape("/poses/edit_hold_counts", H5T_INTEGER), {L}, "L");
        holdCounts = in.integers("/poses/edit_hold_counts", &dims);
    }
    hsize_t N = 0;
    for (hsize_t l = 0; l < L; ++l) {
        if (counts[l] < 1)
            in.fail("dataset /poses/edit_centre_counts: edit " + std::to_string(l) + " has " + std::to_string(counts[l]) +
                    " centres, expected at least 1");
        if (holdCounts[l] < 0)
            in.fail("dataset /poses/edit_hold_counts: edit " + std::to_string(l) + " holds " + std::to_string(holdCounts[l]) +
                    " vertices");
        N += static_cast<hsize_t>(counts[l] + holdCounts[l]);
    }
    in.expectShape("/poses/edit_centres", in.shape("/poses/edit_centres", H5T_INTEGER), {N},
                   "N (the sum of the centre and hold counts)");
    in.expectShape("/poses/edit_offsets", in.shape("/poses/edit_offsets", H5T_FLOAT), {N, 3}, "N x 3");
    const std::vector<int64_t> centres = in.integers("/poses/edit_centres", &dims);
    const RowMatrix offsets = toMatrix(in.doubles("/poses/edit_offsets", &dims), N, 3);
    hsize_t next = 0;
    int64_t previous = 0;
    for (hsize_t l = 0; l < L; ++l) {
        const std::string which = "/poses: edit " + std::to_string(l);
        if (owner[l] < previous || owner[l] >= static_cast<int64_t>(P))
            in.fail(which + " belongs to pose " + std::to_string(owner[l]) + ", expected " + std::to_string(previous) + ".." +
                    std::to_string(static_cast<int64_t>(P) - 1) + " (non-decreasing)");
        previous = owner[l];
        LocalEdit edit;
        edit.radius = radius[l];
        edit.change = change.row(static_cast<Eigen::Index>(l)).transpose();
        edit.offsets.resize(counts[l] + holdCounts[l], 3);
        for (int64_t j = 0; j < counts[l] + holdCounts[l]; ++j, ++next) {
            const int64_t c = centres[next];
            if (c < 0 || static_cast<hsize_t>(c) >= V)
                in.fail(which + ": vertex " + std::to_string(c) + " is not one of the " + std::to_string(V) + " vertices");
            (j < counts[l] ? edit.centres : edit.holds).push_back(static_cast<int>(c));
            edit.offsets.row(j) = offsets.row(static_cast<Eigen::Index>(next));
        }
        const std::string problem = localEditProblem(edit, static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(V));
        if (!problem.empty()) in.fail(which + ": " + problem);
        edits[static_cast<size_t>(owner[l])].push_back(std::move(edit));
    }
    return edits;
}

// The optional group /poses (absent: an empty library of K weights per pose).
PoseLibrary readPoseLibrary(const Reader& in, hsize_t K, hsize_t V) {
    PoseLibrary poses(static_cast<int>(K));
    if (!in.exists("/poses")) return poses;
    const auto nameDims = in.shape("/poses/names", H5T_STRING);
    if (nameDims.size() != 1) in.fail("dataset /poses/names has shape " + shapeText(nameDims) + ", expected P");
    const hsize_t P = nameDims[0];
    in.expectShape("/poses/weights", in.shape("/poses/weights", H5T_FLOAT), {P, K}, "P x K");
    std::vector<hsize_t> dims;
    const std::vector<std::string> names = in.strings("/poses/names", &dims);
    const RowMatrix weights = toMatrix(in.doubles("/poses/weights", &dims), P, K);
    const std::vector<std::vector<LocalEdit>> edits = readPoseEdits(in, P, K, V);
    for (hsize_t p = 0; p < P; ++p) {
        try {
            poses.add(names[static_cast<size_t>(p)],
                      EditedPose{weights.row(static_cast<Eigen::Index>(p)).transpose(), edits[static_cast<size_t>(p)]});
        } catch (const ParameterError& e) {
            in.fail("/poses: pose " + std::to_string(p) + ": " + e.what());
        }
    }
    return poses;
}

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
    for (size_t i = 0; i < lambdas.size(); ++i) choice.candidates.push_back({lambdas[i], erms[i], moving[i]});
    choice.chosen = static_cast<int>(chosen[0]);
    choice.trainingFrames = static_cast<int>(frames[0]);
    choice.validationFrames = static_cast<int>(frames[1]);
    return choice;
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
        for (size_t i = 0; i < names.size(); ++i) s.materialLibraries.push_back({names[i], texts.empty() ? std::string() : texts[i]});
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
    const hsize_t E = s.method == Method::Vertex ? V : M, b = s.method == Method::Vertex ? 3 : 9;
    const std::string elements = s.method == Method::Vertex ? "V" : "M";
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
    d.surface = readSurface(in, M);
    const std::string problem = inconsistency(d);
    if (!problem.empty()) in.fail(problem);
    return d;
}


// The poses' local edits as /poses/edit_* (nothing when no pose has any).
void writePoseEdits(Writer& out, const PoseLibrary& poses, hsize_t K) {
    std::vector<int32_t> owner, counts, holdCounts, centres;
    bool anyHolds = false;
    std::vector<double> radius, change, offsets;
    for (int p = 0; p < poses.size(); ++p)
        for (const LocalEdit& edit : poses.at(p).edits) {
            owner.push_back(p);
            radius.push_back(edit.radius);
            for (Eigen::Index k = 0; k < edit.change.size(); ++k) change.push_back(edit.change(k));
            counts.push_back(static_cast<int32_t>(edit.centres.size()));
            holdCounts.push_back(static_cast<int32_t>(edit.holds.size()));
            anyHolds = anyHolds || !edit.holds.empty();
            std::vector<int> points = edit.centres;
            points.insert(points.end(), edit.holds.begin(), edit.holds.end());
            for (size_t j = 0; j < points.size(); ++j) {
                centres.push_back(points[j]);
                for (int axis = 0; axis < 3; ++axis)
                    offsets.push_back(edit.offsets.rows() ? edit.offsets(static_cast<Eigen::Index>(j), axis) : 0.0);
            }
        }
    if (owner.empty()) return;
    const hsize_t L = owner.size(), N = centres.size();
    out.int32s("/poses/edit_pose", {L}, owner.data());
    out.doubles("/poses/edit_radius", {L}, radius.data());
    out.doubles("/poses/edit_change", {L, K}, change.data());
    out.int32s("/poses/edit_centre_counts", {L}, counts.data());
    out.int32s("/poses/edit_centres", {N}, centres.data());
    out.doubles("/poses/edit_offsets", {N, 3}, offsets.data());
    if (anyHolds) out.int32s("/poses/edit_hold_counts", {L}, holdCounts.data());
}

}  // namespace

void saveDecomposition(const std::string& path, const Decomposition& d) { saveDecomposition(path, d, d.poses); }

void saveDecomposition(const std::string& path, const Decomposition& d, const PoseLibrary& poses) {
    std::string problem = inconsistency(d);
    if (problem.empty()) problem = poseLibraryInconsistency(poses, d.componentCount(), d.reference.rows());
    if (!problem.empty()) throw ParameterError("cannot save " + path + ": inconsistent decomposition: " + problem);
    const hsize_t V = static_cast<hsize_t>(d.reference.rows()), M = static_cast<hsize_t>(d.faces.rows());
    const hsize_t F = static_cast<hsize_t>(d.solution.weights.rows()), K = static_cast<hsize_t>(d.solution.weights.cols());
    const hsize_t E = static_cast<hsize_t>(d.elementCount());

    std::lock_guard<std::mutex> lock(hdf5Mutex());
    silenceHdf5();
    writeHdf5Atomically(path, [&](Writer& out) {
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
            for (const LambdaCandidate& c : choice.candidates) {
                lambdas.push_back(c.lambda);
                erms.push_back(c.validationErms);
                moving.push_back(c.movingShare);
            }
            const hsize_t C = choice.candidates.size();
            out.doubles("/lambda_choice/lambda", {C}, lambdas.data());
            out.doubles("/lambda_choice/validation_erms", {C}, erms.data());
            out.doubles("/lambda_choice/moving_share", {C}, moving.data());
            const int32_t chosen = choice.chosen;
            out.int32s("/lambda_choice/chosen", {}, &chosen);
            const int32_t frames[2] = {choice.trainingFrames, choice.validationFrames};
            out.int32s("/lambda_choice/frames", {2}, frames);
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
                std::vector<std::string> names, texts;
                for (const MaterialLibrary& l : surface.materialLibraries) {
                    names.push_back(l.name);
                    texts.push_back(l.text);
                }
                out.strings("/surface/material_libraries", names);
                out.strings("/surface/material_library_texts", texts);
            }
            if (surface.hasPolygons())
                out.int32s("/surface/polygon_sizes", {surface.polygonSizes.size()}, surface.polygonSizes.data());
            if (!surface.sourceVertices.empty())
                out.int32s("/surface/source_vertices", {surface.sourceVertices.size()}, surface.sourceVertices.data());
        }
    });
}

Decomposition loadDecomposition(const std::string& path) {
    std::lock_guard<std::mutex> lock(hdf5Mutex());
    try {
        return readDecomposition(openForReading(path), path);
    } catch (const std::bad_alloc&) {
        throw InputError(path, 0, "the datasets are too large to load (damaged file?)");
    } catch (const std::length_error&) {
        throw InputError(path, 0, "the datasets are too large to load (damaged file?)");
    }
}

Decomposition loadDecompositionFromMemory(const void* data, size_t size, const std::string& name) {
    std::lock_guard<std::mutex> lock(hdf5Mutex());
    try {
        return readDecomposition(openImageForReading(data, size, name), name);
    } catch (const std::bad_alloc&) {
        throw InputError(name, 0, "the datasets are too large to load (damaged file?)");
    } catch (const std::length_error&) {
        throw InputError(name, 0, "the datasets are too large to load (damaged file?)");
    }
}

bool isHdf5File(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    std::lock_guard<std::mutex> lock(hdf5Mutex());
    silenceHdf5();
    return H5Fis_hdf5(path.c_str()) > 0;
}

bool isResultFile(const std::string& path) {
    if (!isHdf5File(path)) return false;
    std::lock_guard<std::mutex> lock(hdf5Mutex());
    try {
        Id file = openForReading(path);
        const Reader in(file.get(), path);
        return in.hasAttribute("format") && in.stringAttribute("format") == kFormat;
    } catch (const InputError&) {
        return false;  // damaged: whatever it is, it cannot be opened as a result
    }
}

MeshSequence loadSplocsAnimation(const std::string& path) {
    std::vector<Positions> frames;
    Triangles faces;
    {
        std::lock_guard<std::mutex> lock(hdf5Mutex());
        Id file = openForReading(path);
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
    const std::string base = fileName(path);
    for (size_t f = 0; f < frames.size(); ++f) names.push_back(base + " frame " + std::to_string(f));
    // The same checks as a folder of frames (NaN, reference mesh validity).
    return makeSequence(std::move(faces), std::move(frames), std::move(names));
}

void saveSplocsComponents(const std::string& path, const Decomposition& d) {
    if (d.method() != Method::Vertex)
        throw ParameterError("cannot save " + path +
                             ": the SPLOCS components format holds vertex displacements; this is a deformation-gradient "
                             "result (method dg)");
    const std::string problem = inconsistency(d);
    if (!problem.empty()) throw ParameterError("cannot save " + path + ": inconsistent decomposition: " + problem);
    const Eigen::Index V = d.reference.rows();
    // Frame 0 is the rest placement (its motion, if any, is the identity).
    const Positions rest = d.normalization.toInput(d.reference);
    const Eigen::Matrix<int64_t, Eigen::Dynamic, 3, Eigen::RowMajor> tris = d.faces.cast<int64_t>();

    std::lock_guard<std::mutex> lock(hdf5Mutex());
    silenceHdf5();
    writeHdf5Atomically(path, [&](Writer& out) {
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

    std::lock_guard<std::mutex> lock(hdf5Mutex());
    silenceHdf5();
    writeHdf5Atomically(path, [&](Writer& out) {
        out.setDeflateLevel(9);  // archived data: size matters more than the seconds of writing
        out.doubles("/verts", {static_cast<hsize_t>(F), static_cast<hsize_t>(N), 3}, verts.data(), true);
        out.int64s("/tris", {static_cast<hsize_t>(tris.rows()), 3}, tris.data(), true);
    });
}

}  // namespace sdg
