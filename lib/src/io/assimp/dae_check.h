#pragma once
// Internal to the Assimp importer (io/assimp_importer.h): what a Collada file must not hold before
// Assimp 5.2 reads it, because Assimp would spend gigabytes on it instead of refusing it.
#include <string>
#include <string_view>

namespace sdg::assimp {

// Assimp 5.2's Collada parser allocates what an array's or a primitive's count="N" (and an
// accessor's stride) says before it reads the items: a damaged count made it take 1.6 GB and
// minutes (fuzzing, issue 23). In a valid file every count and stride is at most the file's size
// in bytes (each item takes at least one), so a larger one is refused before Assimp sees it.
// Also refused: bytes that are not XML 1.0 characters (UTF-8 text without control characters
// but tab, line feed and carriage return). Either is an InputError naming `path` and the line.
void checkDae(std::string_view text, const std::string& path);

}  // namespace sdg::assimp
