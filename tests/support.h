#pragma once
// Helpers shared by the tests: paths to the repository's data, temporary folders, small meshes.
#include <catch2/catch.hpp>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/mesh.h"

namespace sdg::test {

// <source>/data/<relative>: the data sets and reference values that ship with the repository
// (data/README.md). Nothing is skipped when a file is missing: the data is part of the tests.
std::string dataPath(const std::string& relative);
std::string sourcePath(const std::string& relative);
// The data set data/<name>/<name>.h5 (reference SPLOCS animation layout), loaded once per process.
const MeshSequence& dataSequence(const std::string& name);
// Frame `frame` of that data set as a mesh (the sequence's shared faces).
TriangleMesh dataFrame(const std::string& name, int frame);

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
// An articulated limb: an open tube of `around` x `rings` vertices (radius 0.1, length 1 along
// z) with two smooth joints at a third and two thirds of its length that bend by different,
// frame-dependent angles; frame 0 is straight. Stands in for a posed character limb.
MeshSequence articulatedTube(int frames, int around = 64, int rings = 80);
// How sharply a displacement field over a mesh bends: the largest |M^-1 L u| (the cotangent
// Laplacian of geometry/cotangent_laplacian.h over the lumped mass, per vertex off the mesh's
// open border, at rest) times reach^2 over the largest |u|. Scale-free: a smooth fade of the field over `reach` gives a few
// units (a smoothstep bump 1 - 3 s^2 + 2 s^3, s = distance / reach, about 12 at its top); a tent
// at a vertex or a crease along a line grows as the mesh is refined.
double creaseMeasure(const Positions& field, const Positions& rest, const Triangles& faces, double reach);
// Writes the frames as <folder>/frame_000.obj ... (folder created; full precision, exact round trip).
void writeObjFrames(const MeshSequence& sequence, const std::string& folder);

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
// The build's command-line tool (kept out of the tests' compile lines: a path of the checkout
// there makes ccache miss from a clone elsewhere).
const char* cliPath();

}  // namespace sdg::test
