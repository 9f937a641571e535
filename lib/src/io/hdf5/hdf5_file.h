#pragma once
// Internal to the io layer: the HDF5 wrapper the HDF5 formats share (the result file,
// io/result_file.h, and the reference SPLOCS tool's files, io/splocs_files.h). Owned identifiers,
// one lock for every call into HDF5, atomic writes of checksummed datasets, and reads that check
// each dataset's element class and shape and fail with an InputError naming the file and dataset.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sdg::hdf5 {

// HDF5 may not be thread-safe in every build; all our calls into it go through this one lock.
std::mutex& mutex();

// Errors become exceptions with our own messages; HDF5's stack dump on stderr is only noise.
void silenceErrors();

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

// "scalar", "7", "2 x 3".
std::string shapeText(const std::vector<hsize_t>& dims);

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// `values` (row-major) as a rows x cols matrix.
RowMatrix toMatrix(const std::vector<double>& values, hsize_t rows, hsize_t cols);

// Writes groups, scalar attributes and datasets into an open file; a failure throws Error
// "cannot save <path>: writing <what> failed".
class Writer {
public:
    Writer(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}

    Id group(const std::string& name);

    void attribute(const std::string& name, const std::string& value);
    void attribute(const std::string& name, int value);
    void attribute(const std::string& name, double value);

    // Every non-empty array is chunked with a Fletcher-32 checksum; `compress` adds shuffle +
    // deflate (for arrays of at least 4096 values). Scalars (empty `dims`) are compact.
    void doubles(const std::string& name, const std::vector<hsize_t>& dims, const double* data, bool compress = false);
    void int32s(const std::string& name, const std::vector<hsize_t>& dims, const int32_t* data);
    void int64s(const std::string& name, const std::vector<hsize_t>& dims, const int64_t* data, bool compress = false);
    // Deflate level of compressed datasets: 1 (fast) for results, 9 for archived animations.
    void setDeflateLevel(unsigned level) { deflateLevel_ = level; }
    // Fixed-length, null-padded UTF-8 strings, as wide as the longest.
    void strings(const std::string& name, const std::vector<std::string>& values);

    [[noreturn]] void fail(const std::string& what) const;

private:
    void writeAttribute(const std::string& name, hid_t fileType, hid_t memType, const void* value);
    void dataset(const std::string& name, hid_t fileType, hid_t memType, const std::vector<hsize_t>& dims, const void* data,
                 bool compress);

    hid_t file_;
    std::string path_;
    unsigned deflateLevel_ = 1;
};

// Runs `write` on a fresh HDF5 file (the 1.10 format: checksummed metadata) at the temporary path
// of an AtomicFile (io/atomic_file.h), then commits it: a failed save never damages `path`. The
// caller holds mutex().
void writeAtomically(const std::string& path, const std::function<void(Writer&)>& write);

// Reads from an open file. Every failure is an InputError naming the file and the dataset or
// attribute.
class Reader {
public:
    Reader(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& message) const;

    // True if every component of the absolute `name` exists.
    bool exists(const std::string& name) const;

    // Opens a dataset and checks its element class; `dims` receives its shape.
    Id open(const std::string& name, H5T_class_t expectedClass, std::vector<hsize_t>* dims) const;
    std::vector<hsize_t> shape(const std::string& name, H5T_class_t cls) const;
    // Fails with "dataset <name> has shape <actual>, expected <meaning> = <expected>".
    void expectShape(const std::string& name, const std::vector<hsize_t>& actual, const std::vector<hsize_t>& expected,
                     const std::string& meaning) const;

    // Whole dataset converted to double (float32 or float64 on disk).
    std::vector<double> doubles(const std::string& name, std::vector<hsize_t>* dims) const;
    std::vector<int64_t> integers(const std::string& name, std::vector<hsize_t>* dims) const;
    // A one-dimensional dataset of fixed- or variable-length strings.
    std::vector<std::string> strings(const std::string& name, std::vector<hsize_t>* dims) const;

    bool hasAttribute(const std::string& name) const;
    std::string stringAttribute(const std::string& name) const;
    int intAttribute(const std::string& name) const;  // in int32's range
    double doubleAttribute(const std::string& name) const;

private:
    void read(const std::string& name, hid_t ds, hid_t memType, void* buffer, size_t n) const;
    Id openAttribute(const std::string& name, H5T_class_t cls) const;

    hid_t file_;
    std::string path_;
};

// Opens an existing file read-only, with the checks every loader needs ("no such file", "not an
// HDF5 file", "cannot open the HDF5 file (truncated or damaged)"). The caller holds mutex().
Id openForReading(const std::string& path);

// Opens the `size` bytes at `data` as an HDF5 file held in memory (the core driver with a file
// image: nothing is read from or written to disk); `name` names it in messages. The caller holds
// mutex().
Id openImageForReading(const void* data, size_t size, const std::string& name);

// By content (the signature), whatever the name; false for missing files. Takes mutex().
bool isHdf5(const std::string& path);

}  // namespace sdg::hdf5
