#pragma once
// Helpers shared by the tests: paths to the shared data, temporary folders, small meshes.
#include <catch2/catch.hpp>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/mesh.h"

namespace sdg::test {

// ../shared/<relative>; skips nothing: the shared folder is part of the test contract.
std::string sharedPath(const std::string& relative);
std::string sourcePath(const std::string& relative);

// A fresh empty folder under the system temp dir, removed when the object dies.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

void writeText(const std::string& path, const std::string& text);
std::string readText(const std::string& path);

// Unit icosphere: 12 vertices at level 0, 10*4^l+2 vertices at level l (2,562 at level 4).
TriangleMesh icosphere(int subdivisions);
// Subdivided axis-aligned box [0,sx]x[0,sy]x[0,sz], nx x ny x nz cells per side, closed, consistent.
TriangleMesh box(double sx, double sy, double sz, int nx, int ny, int nz);
// Open grid in the z = 0 plane, [0,sx] x [0,sy], nx x ny cells.
TriangleMesh grid(double sx, double sy, int nx, int ny);

// The message of the InputError thrown by f (fails the test if none is thrown).
template <typename F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("no InputError thrown");
    return {};
}

// Runs the built CLI with arguments (shell-quoted by the caller); returns the exit code and
// fills `output` with stdout+stderr.
int runCli(const std::string& arguments, std::string* output = nullptr);

}  // namespace sdg::test
