#pragma once
// What the glTF consumer tests share: glTF files written by `sparsedg export` from small
// decompositions made in the test, and the tools that read them (the Khronos validator in
// tests/gltf/validator, installed by ./setup.sh; Blender).
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/decompose/decomposition.h"

namespace sdg::test {

struct ExportedGltf {
    std::string label;      // "dg --components", ...
    std::string path;       // the .glb or .gltf
    std::string result;     // the decomposition it came from
    bool components = true; // --components (else --animation)
    std::string printed;    // what `sparsedg export` printed
};

// Once per process: an articulated tube that also moves rigidly (so that global motion and
// --align store frame motions), decomposed with both methods, and exported to .glb and .gltf in
// both modes (a frame rate of kTestFramesPerSecond); and decomposed with both methods and signed
// weights (--weight-constraint signed), exported --components. Fails the test when a command fails.
const std::vector<ExportedGltf>& exportedGltfFiles();
inline constexpr int kTestFramesPerSecond = 24;

// Runs a shell command; returns the exit code, fills `output` with stdout + stderr.
int runCommand(const std::string& command, std::string* output = nullptr);
std::string shellQuoted(const std::string& s);

// The E_rms number of the export's "linearisation: E_rms X" line (NaN when there is none).
double printedLinearisationErms(const std::string& printed);

}  // namespace sdg::test
