// The textures an .mtl names (io/material_textures.h): the statements and their options, the
// map_Kd a material shows, and copies that never overwrite a file.
#include <catch2/catch.hpp>

#include <filesystem>

#include "../support.h"
#include "sparsedg/io/material_textures.h"

using namespace sdg;
namespace fs = std::filesystem;

TEST_CASE("material textures: every map statement's file, its options skipped, names with spaces whole", "[io][material_textures]") {
    const std::string mtl =
        "# a comment naming map_Kd nothing.png\n"
        "map_Kd before any material.png\n"
        "newmtl Skin tone\n"
        "Kd 1 1 1\n"
        "  map_Kd   -s 2 2 1 -o 0.5 0.5 -clamp on textures/skin face.png  \r\n"
        "map_Bump -bm 0.3 bump.png\n"
        "bump -imfchan l height.png\n"
        "newmtl Cloth\n"
        "norm normal.png\n"
        "map_Kd -boost\n";  // an option with no file after it: nothing
    const std::vector<TextureReference> refs = textureReferences(mtl);
    REQUIRE(refs.size() == 5);
    CHECK(refs[0].material.empty());
    CHECK(refs[0].file == "before any material.png");
    CHECK(refs[1].material == "Skin tone");
    CHECK(refs[1].key == "map_Kd");
    CHECK(refs[1].file == "textures/skin face.png");
    CHECK(mtl.substr(refs[1].begin, refs[1].file.size()) == refs[1].file);
    CHECK(refs[2].file == "bump.png");
    CHECK(refs[3].key == "bump");
    CHECK(refs[3].file == "height.png");
    CHECK(refs[4].material == "Cloth");
    CHECK(refs[4].file == "normal.png");
}

TEST_CASE("material textures: a material's map_Kd resolves against its library's folder", "[io][material_textures]") {
    Surface s;
    s.materialLibraries = {{"a.mtl", "newmtl Skin\nmap_Kd tex\\skin.png\nnewmtl Cloth\nKd 0 0 1\n", "/data/model"},
                           {"b.mtl", "newmtl Cloth\nmap_Kd /abs/cloth.jpg\n", "/elsewhere"},
                           {"c.mtl", "newmtl Hair\nmap_Kd hair.png\n", ""}};
    CHECK(diffuseTexturePath(s, "Skin") == "/data/model/tex/skin.png");
    CHECK(diffuseTexturePath(s, "Cloth") == "/abs/cloth.jpg");
    CHECK(diffuseTexturePath(s, "Hair").empty());  // the folder is not known
    CHECK(diffuseTexturePath(s, "Nothing").empty());
}

TEST_CASE("material textures: copies never overwrite, identical files serve, names that leave the folder are flattened",
          "[io][material_textures]") {
    test::TempDir dir;
    fs::create_directories(dir.file("in/maps"));
    fs::create_directories(dir.file("shared"));
    fs::create_directories(dir.file("out"));
    test::writeText(dir.file("in/maps/skin.png"), "skin bytes");
    test::writeText(dir.file("shared/cloth.png"), "cloth bytes");
    const MaterialLibrary library{"m.mtl",
                                  "newmtl Skin\nmap_Kd maps/skin.png\nnewmtl Cloth\nmap_Kd ../shared/cloth.png\n"
                                  "map_Ks gone.png\nmap_Ka " + dir.file("shared/cloth.png") + "\n",
                                  dir.file("in")};
    test::writeText(dir.file("out/cloth.png"), "someone else's cloth");
    std::vector<std::string> written;
    const std::string text = copyTextures(library, dir.file("out"), &written);
    CHECK(test::readText(dir.file("out/maps/skin.png")) == "skin bytes");
    CHECK(test::readText(dir.file("out/cloth.png")) == "someone else's cloth");
    CHECK(test::readText(dir.file("out/cloth-2.png")) == "cloth bytes");
    CHECK(text == "newmtl Skin\nmap_Kd maps/skin.png\nnewmtl Cloth\nmap_Kd cloth-2.png\nmap_Ks gone.png\nmap_Ka " +
                      dir.file("shared/cloth.png") + "\n");
    CHECK(written.size() == 2);
    CHECK_FALSE(fs::exists(dir.file("out/gone.png")));

    // Again: the same copies serve.
    written.clear();
    CHECK(copyTextures(library, dir.file("out"), &written) == text);
    CHECK(written.empty());
    CHECK_FALSE(fs::exists(dir.file("out/cloth-3.png")));

    // placeFile: the first free or identical name.
    bool wrote = false;
    CHECK(placeFile(dir.file("out"), "cloth.png", "third cloth", &wrote) == "cloth-3.png");
    CHECK(wrote);
    CHECK(placeFile(dir.file("out"), "cloth.png", "third cloth", &wrote) == "cloth-3.png");
    CHECK_FALSE(wrote);
    CHECK(placeFile(dir.file("out"), "cloth.png", "someone else's cloth", &wrote) == "cloth.png");
    CHECK_FALSE(wrote);
    CHECK(test::readText(dir.file("out/cloth.png")) == "someone else's cloth");
}
