// libFuzzer target for the scene import path (io/assimp_importer.h): the bytes go through Assimp's
// memory import, the merge of the mesh pieces, the weld, the surface and the sequence's
// validation. The first byte chooses the format (0 FBX, 1 glb, 2 glTF with embedded buffers,
// 3 Collada), the rest is the file. Collada only with SPARSEDG_FUZZ_COLLADA=1 (the damaged-scene
// replay of run_fuzz.sh), else the first byte counts modulo 3: Assimp 5.2.5's Collada parser
// spends minutes and gigabytes on damaged XML that the importer's checks do not catch (the
// mutation fuzzer finds such files within a minute; tests/fuzz/README.md), which is Assimp's to fix. Every input must either load into a sequence that
// satisfies the importer's contract or throw sdg::Error; any other exception, a sanitizer report
// or a broken invariant is a bug. An import is cancelled after kMaxFrames frames: a damaged key
// time can make a legitimately long animation (a fuzzed glb: 43,921 frames of 2 s at the 21,960
// fps of its two closest keys, 1.4 s and 670 MB in the release build) that takes longer under
// ASan than the fuzzer's timeout; the fuzzer is here for the parsers, not for that. Build and run
// with tests/fuzz/run_fuzz.sh; the seeds are in tests/fuzz/corpus/scene_import (each with its
// format byte first).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/assimp_importer.h"

namespace {

const char* const kNames[4] = {"fuzz.fbx", "fuzz.glb", "fuzz.gltf", "fuzz.dae"};

// What callers rely on: at least one frame, all of one vertex count, finite; faces in range;
// a surface that fits (core/surface.h).
void checkContract(const sdg::MeshSequence& s) {
    if (s.frames.empty() || s.faces.rows() == 0) std::abort();
    const Eigen::Index V = s.frames[0].rows();
    for (const sdg::Positions& p : s.frames)
        if (p.rows() != V || !p.allFinite()) std::abort();
    if (s.faces.minCoeff() < 0 || s.faces.maxCoeff() >= V) std::abort();
    if (!sdg::surfaceInconsistency(s.surface, V, s.faces).empty()) std::abort();
    if (s.frameNames.size() != s.frames.size()) std::abort();
}

bool collada = false;  // SPARSEDG_FUZZ_COLLADA=1

constexpr int kMaxFrames = 2000;

// Stops an import at its frame kMaxFrames + 1 (the importer throws Cancelled).
bool withinFrames(const sdg::ProgressInfo& info) { return info.stage != "loading" || info.step <= kMaxFrames; }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* flag = std::getenv("SPARSEDG_FUZZ_COLLADA");
    collada = flag && std::string(flag) == "1";
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2) return 0;
    try {
        checkContract(sdg::loadAssimpAnimationFromMemory(data + 1, size - 1, kNames[data[0] % (collada ? 4 : 3)], {}, withinFrames));
    } catch (const sdg::Error&) {
        // Rejected input (InputError, ImportChoiceError): the expected outcome for most fuzz data.
    } catch (const sdg::Cancelled&) {
        // More than kMaxFrames frames.
    }
    return 0;
}
