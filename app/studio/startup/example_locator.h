#pragma once
// Where the bundled example sequence (resources/example, 40 frames of Dem Bones' bone) is: the
// source tree when running from the build tree, ${CMAKE_INSTALL_DATADIR}/sparsedg/example once
// installed (also relative to the executable, for relocated installs). SPARSEDG_EXAMPLE_DIR in
// the environment overrides both.
#include <QString>

namespace studio {

// The folder, or an empty string when none of the candidates holds the example.
QString findExampleFolder();

}  // namespace studio
