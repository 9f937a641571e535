#include "hdf5_file.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"

namespace sdg::hdf5 {

namespace {

// Fixed-length, null-padded UTF-8 (numpy "S" in h5py). Not variable-length: those live in
// HDF5's global heap, and libhdf5 1.10 crashes on a damaged global heap instead of failing.
Id stringType(size_t width) {
    Id t(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(t.get(), std::max<size_t>(width, 1));
    H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
    H5Tset_cset(t.get(), H5T_CSET_UTF8);
    return t;
}

bool filterAvailable(H5Z_filter_t filter) {
    unsigned config = 0;
    return H5Zfilter_avail(filter) > 0 && H5Zget_filter_info(filter, &config) >= 0 &&
           (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED);
}

std::string className(H5T_class_t cls) {
    switch (cls) {
        case H5T_FLOAT: return "floating point";
        case H5T_INTEGER: return "integer";
        case H5T_STRING: return "string";
        default: return "other";
    }
}

size_t count(const std::vector<hsize_t>& dims) {
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    return static_cast<size_t>(n);
}

}  // namespace

std::mutex& mutex() {
    static std::mutex m;
    return m;
}

void silenceErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string shapeText(const std::vector<hsize_t>& dims) {
    if (dims.empty()) return "scalar";
    std::string s;
    for (size_t i = 0; i < dims.size(); ++i) s += (i ? " x " : "") + std::to_string(dims[i]);
    return s;
}

RowMatrix toMatrix(const std::vector<double>& values, hsize_t rows, hsize_t cols) {
    RowMatrix m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    if (!values.empty()) std::copy(values.begin(), values.end(), m.data());
    return m;
}

// ---------------------------------------------------------------------------------------------
// Writing

Id Writer::group(const std::string& name) {
    Id g(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("group " + name);
    return g;
}

void Writer::attribute(const std::string& name, const std::string& value) {
    Id type = stringType(value.size());
    std::vector<char> text(std::max<size_t>(value.size(), 1), '\0');
    std::copy(value.begin(), value.end(), text.begin());
    writeAttribute(name, type.get(), type.get(), text.data());
}

void Writer::attribute(const std::string& name, int value) {
    const int32_t v = value;
    writeAttribute(name, H5T_STD_I32LE, H5T_NATIVE_INT32, &v);
}

void Writer::attribute(const std::string& name, double value) { writeAttribute(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value); }

void Writer::doubles(const std::string& name, const std::vector<hsize_t>& dims, const double* data, bool compress) {
    dataset(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, data, compress);
}

void Writer::int32s(const std::string& name, const std::vector<hsize_t>& dims, const int32_t* data) {
    dataset(name, H5T_STD_I32LE, H5T_NATIVE_INT32, dims, data, false);
}

void Writer::int64s(const std::string& name, const std::vector<hsize_t>& dims, const int64_t* data, bool compress) {
    dataset(name, H5T_STD_I64LE, H5T_NATIVE_INT64, dims, data, compress);
}

void Writer::strings(const std::string& name, const std::vector<std::string>& values) {
    size_t width = 1;
    for (const auto& v : values) width = std::max(width, v.size());
    std::vector<char> packed(values.size() * width, '\0');
    for (size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), packed.begin() + i * width);
    Id type = stringType(width);
    dataset(name, type.get(), type.get(), {values.size()}, packed.data(), false);
}

void Writer::fail(const std::string& what) const { throw Error("cannot save " + path_ + ": writing " + what + " failed"); }

void Writer::writeAttribute(const std::string& name, hid_t fileType, hid_t memType, const void* value) {
    Id space(H5Screate(H5S_SCALAR), H5Sclose);
    Id a(H5Acreate2(file_, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.valid() || H5Awrite(a.get(), memType, value) < 0) fail("attribute " + name);
}

void Writer::dataset(const std::string& name, hid_t fileType, hid_t memType, const std::vector<hsize_t>& dims,
                     const void* data, bool compress) {
    hsize_t count = 1;
    for (hsize_t d : dims) count *= d;
    Id space(dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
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
    Id ds(H5Dcreate2(file_, name.c_str(), fileType, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) fail("dataset " + name);
    if (count > 0 && H5Dwrite(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail("dataset " + name);
    if (!ds.close()) fail("dataset " + name);
}

void writeAtomically(const std::string& path, const std::function<void(Writer&)>& write) {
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
// Reading

void Reader::fail(const std::string& message) const { throw InputError(path_, 0, message); }

bool Reader::exists(const std::string& name) const {
    size_t pos = 0;
    while ((pos = name.find('/', pos + 1)) != std::string::npos)
        if (H5Lexists(file_, name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0;
}

Id Reader::open(const std::string& name, H5T_class_t expectedClass, std::vector<hsize_t>* dims) const {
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

std::vector<hsize_t> Reader::shape(const std::string& name, H5T_class_t cls) const {
    std::vector<hsize_t> dims;
    open(name, cls, &dims);
    return dims;
}

void Reader::expectShape(const std::string& name, const std::vector<hsize_t>& actual, const std::vector<hsize_t>& expected,
                         const std::string& meaning) const {
    if (actual != expected)
        fail("dataset " + name + " has shape " + shapeText(actual) + ", expected " + meaning + " = " + shapeText(expected));
}

std::vector<double> Reader::doubles(const std::string& name, std::vector<hsize_t>* dims) const {
    Id ds = open(name, H5T_FLOAT, dims);
    std::vector<double> values(count(*dims));
    read(name, ds.get(), H5T_NATIVE_DOUBLE, values.data(), values.size());
    return values;
}

std::vector<int64_t> Reader::integers(const std::string& name, std::vector<hsize_t>* dims) const {
    Id ds = open(name, H5T_INTEGER, dims);
    std::vector<int64_t> values(count(*dims));
    read(name, ds.get(), H5T_NATIVE_INT64, values.data(), values.size());
    return values;
}

std::vector<std::string> Reader::strings(const std::string& name, std::vector<hsize_t>* dims) const {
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

bool Reader::hasAttribute(const std::string& name) const { return H5Aexists(file_, name.c_str()) > 0; }

std::string Reader::stringAttribute(const std::string& name) const {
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

int Reader::intAttribute(const std::string& name) const {
    Id a = openAttribute(name, H5T_INTEGER);
    int64_t v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) fail("cannot read attribute " + name);
    if (v < INT32_MIN || v > INT32_MAX) fail("attribute " + name + " is out of range");
    return static_cast<int>(v);
}

double Reader::doubleAttribute(const std::string& name) const {
    Id a = openAttribute(name, H5T_FLOAT);
    double v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot read attribute " + name);
    return v;
}

void Reader::read(const std::string& name, hid_t ds, hid_t memType, void* buffer, size_t n) const {
    if (n > 0 && H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) < 0)
        fail("cannot read dataset " + name + " (truncated or damaged file)");
}

Id Reader::openAttribute(const std::string& name, H5T_class_t cls) const {
    if (!hasAttribute(name)) fail("attribute " + name + " is missing");
    Id a(H5Aopen(file_, name.c_str(), H5P_DEFAULT), H5Aclose);
    if (!a.valid()) fail("cannot open attribute " + name);
    Id type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != cls) fail("attribute " + name + " has the wrong type (" + className(cls) + " expected)");
    Id space(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail("attribute " + name + " must be a single value");
    return a;
}

// ---------------------------------------------------------------------------------------------
// Opening

Id openForReading(const std::string& path) {
    silenceErrors();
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

Id openImageForReading(const void* data, size_t size, const std::string& name) {
    silenceErrors();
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

bool isHdf5(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    std::lock_guard<std::mutex> lock(mutex());
    silenceErrors();
    return H5Fis_hdf5(path.c_str()) > 0;
}

}  // namespace sdg::hdf5
