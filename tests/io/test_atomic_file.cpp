// The one atomic writer: temporary sibling, fsync, rename; nothing partial is ever left behind.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
    return names;
}

}  // namespace

TEST_CASE("writeFileAtomically leaves only the target behind", "[atomic_file]") {
    test::TempDir dir;
    const std::string path = dir.file("out file ü.txt");
    writeFileAtomically(path, "first");
    writeFileAtomically(path, std::string("second\0binary", 13));
    REQUIRE(test::readText(path) == std::string("second\0binary", 13));
    REQUIRE(entries(dir.path()) == std::vector<std::string>{fs::path(path).filename().string()});
}

TEST_CASE("writing into a missing folder throws naming the file and creates nothing", "[atomic_file]") {
    test::TempDir dir;
    const std::string path = dir.file("no such folder/out.txt");
    try {
        writeFileAtomically(path, "data");
        FAIL("no exception");
    } catch (const Error& e) {
        REQUIRE(std::string(e.what()).find(path) != std::string::npos);
    }
    REQUIRE(fs::is_empty(dir.path()));
}

TEST_CASE("an AtomicFile writes through its hidden temporary sibling, only commit replaces the target", "[atomic_file]") {
    test::TempDir dir;
    const std::string path = dir.file("result.h5");
    test::writeText(path, "old");
    {
        AtomicFile file(path);
        // A sibling in the same folder (one file system: the rename is atomic), hidden.
        REQUIRE(fs::path(file.temporaryPath()).parent_path() == fs::path(path).parent_path());
        REQUIRE(fs::path(file.temporaryPath()).filename().string().rfind(".result.h5.tmp-", 0) == 0);
        std::ofstream(file.temporaryPath()) << "half written";
        // No commit: as if the writer had thrown.
    }
    REQUIRE(test::readText(path) == "old");
    REQUIRE(entries(dir.path()) == std::vector<std::string>{"result.h5"});

    AtomicFile file(path);
    std::ofstream(file.temporaryPath()) << "new";
    REQUIRE(test::readText(path) == "old");  // untouched until the commit
    file.commit();
    REQUIRE(test::readText(path) == "new");
    REQUIRE(entries(dir.path()) == std::vector<std::string>{"result.h5"});
}

TEST_CASE("a replaced file keeps its permissions", "[atomic_file]") {
    test::TempDir dir;
    const std::string path = dir.file("table.csv");
    test::writeText(path, "a");
    REQUIRE(::chmod(path.c_str(), 0640) == 0);
    writeFileAtomically(path, "b");
    struct stat st {};
    REQUIRE(::stat(path.c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0640);
    CHECK(test::readText(path) == "b");
}
