// The importers the registry starts with (lib/src/io/built_in_importers.cpp): their order, their
// extensions and the file-dialog filter they make.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "sparsedg/io/assimp_importer.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/splocs_files.h"

using namespace sdg;

TEST_CASE("the built-in importers, their extensions and the file-dialog filter", "[built_in_importers]") {
    const ImporterRegistry registry;
    REQUIRE(registry.importers().size() == 3);
    CHECK(registry.importers()[0].readsFolders);
    CHECK_FALSE(registry.importers()[1].readsFolders);
    CHECK(registry.importers()[2].readsScenes);
    CHECK(registry.supportedExtensions() ==
          std::vector<std::string>{".obj", ".off", ".ply", ".h5", ".hdf5", ".fbx", ".gltf", ".glb", ".dae"});
    CHECK(registry.fileDialogFilter("All") ==
          "All (*.obj *.off *.ply *.h5 *.hdf5 *.fbx *.gltf *.glb *.dae);;OBJ, OFF or PLY frames (*.obj *.off *.ply);;"
          "Reference SPLOCS animation (*.h5 *.hdf5);;FBX, glTF or Collada scene (*.fbx *.gltf *.glb *.dae)");
    CHECK(registry.hasExtension("x/FRAME.OBJ"));
    CHECK(registry.hasExtension("a.hdf5"));
    CHECK_FALSE(registry.hasExtension("notes.txt"));
    CHECK_FALSE(registry.hasExtension("noextension"));
}

TEST_CASE("the registry starts with the three importers' own definitions, in order", "[built_in_importers]") {
    const ImporterRegistry registry;
    REQUIRE(registry.importers().size() == 3);
    const Importer expected[3] = {frameFolderImporter(), splocsAnimationImporter(), assimpImporter()};
    for (int i = 0; i < 3; ++i) {
        CHECK(registry.importers()[static_cast<size_t>(i)].name == expected[i].name);
        CHECK(registry.importers()[static_cast<size_t>(i)].extensions == expected[i].extensions);
    }
    // The global registry is one of them, with the same importers.
    REQUIRE(ImporterRegistry::global().importers().size() >= 3);
    CHECK(ImporterRegistry::global().importers()[1].name == "Reference SPLOCS animation");
}
