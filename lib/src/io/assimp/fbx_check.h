#pragma once
// Internal to the Assimp importer (io/assimp_importer.h): what an FBX file must not hold before
// Assimp 5.2 reads it, because Assimp would spend gigabytes on it, or abort, instead of refusing it.
#include <cstdint>
#include <string>
#include <string_view>

namespace sdg::assimp {

// Animation curves that travel further than kMaxCurveTravel between their keys in all: Assimp's
// FBX converter inserts a key for every 180 (degrees) a rotation curve moves between two keys,
// so a damaged key value of -5.2e10 made `sparsedg info` take 24 GB and be killed after three
// minutes (fuzzing). A limit of 1.8e8 (a million inserted keys, some 24 MB) is far beyond any
// real curve: a million half turns, or 1,800 km in centimetres.
inline constexpr double kMaxCurveTravel = 1.8e8;

// Animation times beyond this (in FBX ticks, 46,186,158,000 a second: some 3 years) overflow
// Assimp's arithmetic on key times, which subtracts them and widens ranges by 10,000 ticks.
inline constexpr int64_t kMaxFbxTime = int64_t(1) << 62;

// Binary FBX: every KeyValueFloat array (stored or zlib-compressed) is read, and one whose values
// travel further than kMaxCurveTravel, or whose declared count is more than its bytes can hold
// (a stored array's length differs from count x item size, a compressed one would inflate more
// than deflate can), is refused with an InputError naming `path` and the byte. So are the times
// Assimp's converter cannot take: a curve without keys, a time beyond kMaxFbxTime, an animation
// stack whose LocalStart is after its LocalStop, and a curve whose keys all lie outside every
// stack's range (fbx_check.cpp says why), a stack's times read as Assimp reads them (a KTime
// P record with its value, else the stacks' template in Definitions, else 0). ASCII FBX: the
// same, naming the line, for each `KeyValueFloat: *N { a: ... }`, `KeyTime: *N { a: ... }` and `AnimationStack: ... { ... }`.
// Other formats, and structure that Assimp itself refuses (a record that runs past the file), are
// left to Assimp.
void checkFbx(std::string_view bytes, const std::string& path);

}  // namespace sdg::assimp
