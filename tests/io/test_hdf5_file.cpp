// The internal HDF5 wrapper (lib/src/io/hdf5/hdf5_file.h) that the result file and the reference
// SPLOCS tool's files share: values back bit for bit, the storage it promises (checksummed chunks,
// compression where asked, compact scalars), atomic writes, and errors naming file and dataset.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "io/hdf5/hdf5_file.h"
#include "sparsedg/core/errors.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
    return names;
}

// A file of every kind of value the wrapper writes.
void writeSample(const std::string& path) {
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    hdf5::silenceErrors();
    hdf5::writeAtomically(path, [](hdf5::Writer& out) {
        out.attribute("name", std::string("r\u00e9sultat"));
        out.attribute("empty", std::string());
        out.attribute("count", -7);
        out.attribute("third", 1.0 / 3.0);
        const std::vector<double> m = {0.1, -0.0, std::numeric_limits<double>::denorm_min(), 1e308, M_PI, -2.5};
        out.doubles("/matrix", {2, 3}, m.data());
        const double scalar = std::sqrt(2.0);
        out.doubles("/scalar", {}, &scalar);
        out.group("/g");
        const std::vector<int32_t> ints = {INT32_MIN, -1, 0, INT32_MAX};
        out.int32s("/g/ints", {4}, ints.data());
        const std::vector<int64_t> wide = {INT64_MIN, 3, INT64_MAX};
        out.int64s("/g/wide", {3}, wide.data());
        out.strings("/g/names", {"a", "", "longer name \u00fc", "b"});
        out.strings("/g/none", {});
        std::vector<double> big(5000);
        for (size_t i = 0; i < big.size(); ++i) big[i] = i % 7 == 0 ? std::sin(static_cast<double>(i)) : 0.0;
        out.doubles("/big", {50, 100}, big.data(), true);
        out.doubles("/empty", {0, 3}, nullptr);
    });
}

// The filters of a dataset's creation property list.
std::vector<H5Z_filter_t> filtersOf(hid_t file, const char* name, H5D_layout_t* layout) {
    const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
    REQUIRE(ds >= 0);
    const hid_t plist = H5Dget_create_plist(ds);
    *layout = H5Pget_layout(plist);
    std::vector<H5Z_filter_t> filters;
    for (int i = 0; i < H5Pget_nfilters(plist); ++i) {
        unsigned flags = 0, config = 0;
        size_t n = 0;
        filters.push_back(H5Pget_filter2(plist, static_cast<unsigned>(i), &flags, &n, nullptr, 0, nullptr, &config));
    }
    H5Pclose(plist);
    H5Dclose(ds);
    return filters;
}

}  // namespace

TEST_CASE("hdf5 wrapper: attributes and datasets read back bit for bit, with their shapes", "[hdf5_file]") {
    test::TempDir dir;
    const std::string path = dir.file("sample.h5");
    writeSample(path);
    CHECK(entries(dir.path()) == std::vector<std::string>{"sample.h5"});  // no temporary left
    CHECK(hdf5::isHdf5(path));

    std::lock_guard<std::mutex> lock(hdf5::mutex());
    hdf5::Id file = hdf5::openForReading(path);
    const hdf5::Reader in(file.get(), path);
    CHECK(in.stringAttribute("name") == "r\u00e9sultat");
    CHECK(in.stringAttribute("empty").empty());
    CHECK(in.intAttribute("count") == -7);
    CHECK(in.doubleAttribute("third") == 1.0 / 3.0);
    std::vector<hsize_t> dims;
    const std::vector<double> m = in.doubles("/matrix", &dims);
    CHECK(dims == std::vector<hsize_t>{2, 3});
    REQUIRE(m.size() == 6);
    CHECK(std::signbit(m[1]));
    CHECK(m[2] == std::numeric_limits<double>::denorm_min());
    CHECK(m[4] == M_PI);
    const hdf5::RowMatrix rows = hdf5::toMatrix(m, 2, 3);
    CHECK(rows(1, 2) == -2.5);  // row-major: the second row's last value
    CHECK(in.doubles("/scalar", &dims) == std::vector<double>{std::sqrt(2.0)});
    CHECK(dims.empty());
    CHECK(in.integers("/g/ints", &dims) == std::vector<int64_t>{INT32_MIN, -1, 0, INT32_MAX});
    CHECK(in.integers("/g/wide", &dims) == std::vector<int64_t>{INT64_MIN, 3, INT64_MAX});
    CHECK(in.strings("/g/names", &dims) == std::vector<std::string>{"a", "", "longer name \u00fc", "b"});
    CHECK(in.strings("/g/none", &dims).empty());
    CHECK(in.shape("/empty", H5T_FLOAT) == std::vector<hsize_t>{0, 3});
    CHECK(in.doubles("/empty", &dims).empty());
    CHECK(in.exists("/g/ints"));
    CHECK_FALSE(in.exists("/g/missing"));
    CHECK_FALSE(in.exists("/nowhere/ints"));  // a missing group is no error
    CHECK(hdf5::shapeText({}) == "scalar");
    CHECK(hdf5::shapeText({7}) == "7");
    CHECK(hdf5::shapeText({2, 3, 4}) == "2 x 3 x 4");
}

TEST_CASE("hdf5 wrapper: arrays are checksummed chunks, compressed where asked, scalars compact", "[hdf5_file]") {
    test::TempDir dir;
    const std::string path = dir.file("sample.h5");
    writeSample(path);
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    const hdf5::Id file = hdf5::openForReading(path);
    H5D_layout_t layout = H5D_LAYOUT_ERROR;
    CHECK(filtersOf(file.get(), "/matrix", &layout) == std::vector<H5Z_filter_t>{H5Z_FILTER_FLETCHER32});
    CHECK(layout == H5D_CHUNKED);
    CHECK(filtersOf(file.get(), "/big", &layout) ==
          std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE, H5Z_FILTER_FLETCHER32});
    CHECK(filtersOf(file.get(), "/scalar", &layout).empty());
    CHECK(layout == H5D_COMPACT);
    CHECK(filtersOf(file.get(), "/empty", &layout).empty());  // zero-sized: nothing to chunk
}

TEST_CASE("hdf5 wrapper: a read of the wrong kind names the file and the dataset or attribute", "[hdf5_file]") {
    test::TempDir dir;
    const std::string path = dir.file("sample.h5");
    writeSample(path);
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    const hdf5::Id file = hdf5::openForReading(path);
    const hdf5::Reader in(file.get(), path);
    std::vector<hsize_t> dims;
    CHECK(test::inputErrorOf([&] { in.doubles("/missing", &dims); }) == path + ": dataset /missing is missing");
    CHECK(test::inputErrorOf([&] { in.integers("/matrix", &dims); }) ==
          path + ": dataset /matrix has the wrong element type (integer expected)");
    CHECK(test::inputErrorOf([&] { in.strings("/g/ints", &dims); }) ==
          path + ": dataset /g/ints has the wrong element type (string expected)");
    CHECK(test::inputErrorOf([&] { in.expectShape("/matrix", {2, 3}, {3, 2}, "K x F"); }) ==
          path + ": dataset /matrix has shape 2 x 3, expected K x F = 3 x 2");
    CHECK(test::inputErrorOf([&] { in.intAttribute("missing"); }) == path + ": attribute missing is missing");
    CHECK(test::inputErrorOf([&] { in.intAttribute("third"); }) == path + ": attribute third has the wrong type (integer expected)");
    CHECK(test::inputErrorOf([&] { in.stringAttribute("count"); }) == path + ": attribute count has the wrong type (string expected)");
    CHECK(test::inputErrorOf([&] { in.fail("anything"); }) == path + ": anything");
}

TEST_CASE("hdf5 wrapper: opening checks the file, and the same bytes open from memory", "[hdf5_file]") {
    test::TempDir dir;
    const std::string path = dir.file("sample.h5");
    writeSample(path);
    test::writeText(dir.file("text.h5"), "not HDF5 at all");
    CHECK_FALSE(hdf5::isHdf5(dir.file("text.h5")));
    CHECK_FALSE(hdf5::isHdf5(dir.file("missing.h5")));
    CHECK_FALSE(hdf5::isHdf5(dir.path()));
    const std::string bytes = test::readText(path);

    std::lock_guard<std::mutex> lock(hdf5::mutex());
    CHECK(test::inputErrorOf([&] { hdf5::openForReading(dir.file("missing.h5")); }) == dir.file("missing.h5") + ": no such file");
    CHECK(test::inputErrorOf([&] { hdf5::openForReading(dir.file("text.h5")); }) == dir.file("text.h5") + ": not an HDF5 file");
    const hdf5::Id image = hdf5::openImageForReading(bytes.data(), bytes.size(), "in memory");
    const hdf5::Reader in(image.get(), "in memory");
    CHECK(in.intAttribute("count") == -7);
    std::vector<hsize_t> dims;
    CHECK(in.strings("/g/names", &dims).size() == 4);
    CHECK(test::inputErrorOf([&] { hdf5::openImageForReading(bytes.data(), 0, "nothing"); }) == "nothing: empty file");
    CHECK(test::inputErrorOf([&] { hdf5::openImageForReading(bytes.data(), bytes.size() / 3, "cut"); }) ==
          "cut: not an HDF5 file, or a truncated or damaged one");
}

TEST_CASE("hdf5 wrapper: a write that fails leaves the previous file as it was, and says what failed", "[hdf5_file]") {
    test::TempDir dir;
    const std::string path = dir.file("sample.h5");
    writeSample(path);
    const std::string before = test::readText(path);
    std::lock_guard<std::mutex> lock(hdf5::mutex());
    hdf5::silenceErrors();
    std::string message;
    try {
        hdf5::writeAtomically(path, [](hdf5::Writer& out) {
            const double one = 1.0;
            out.doubles("/x", {}, &one);
            out.doubles("/x", {}, &one);  // the same name twice
        });
    } catch (const Error& e) {
        message = e.what();
    }
    CHECK(message == "cannot save " + path + ": writing dataset /x failed");
    CHECK(test::readText(path) == before);
    CHECK(entries(dir.path()) == std::vector<std::string>{"sample.h5"});
    CHECK_THROWS_AS(hdf5::writeAtomically(dir.file("no such folder/x.h5"), [](hdf5::Writer&) {}), Error);
}
