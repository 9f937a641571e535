// The FBX pre-check (lib/src/io/assimp/fbx_check.h), called on bytes directly: curves that travel
// further than kMaxCurveTravel and arrays their bytes cannot hold are refused, with the line (ASCII)
// or the byte (binary). (Binary FBX from Blender, through the importer:
// tests/io/test_assimp_importer.cpp.)
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>

#include "io/assimp/fbx_check.h"
#include "sparsedg/core/errors.h"
#include "../support.h"

using namespace sdg;
using sdg::assimp::checkFbx;
using sdg::assimp::kMaxCurveTravel;

namespace {

const std::string kHead = "; FBX 7.4.0 project file\n";

std::string curve(const std::string& values) {
    return kHead + "KeyValueFloat: *3 {\n\ta: " + values + "\n}\n";
}

}  // namespace

TEST_CASE("fbx check: ASCII curves that travel far, and counts larger than the file, are refused with the line", "[fbx_check]") {
    CHECK(test::inputErrorOf([&] { checkFbx(curve("0,1e12,0"), "far.fbx"); }).find(
              "far.fbx:2: KeyValueFloat: an animation curve whose 3 values travel 2e+12") == 0);
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(curve("0,1e999,0"), "inf.fbx"); }), Catch::Contains("travel inf"));
    const std::string count = kHead + "Vertices: *99999999999 {\n\ta: 0\n}\n";
    CHECK(test::inputErrorOf([&] { checkFbx(count, "count.fbx"); }) ==
          "count.fbx:2: an array of 99999999999 values, more than the file's " + std::to_string(count.size()) +
              " bytes can hold (a damaged file)");
}

TEST_CASE("fbx check: a curve that turns a few times, travel at the limit, and other text pass", "[fbx_check]") {
    CHECK_NOTHROW(checkFbx(curve("0,720,-1e3"), "turns.fbx"));
    CHECK_NOTHROW(checkFbx(curve("0," + std::to_string(kMaxCurveTravel / 2) + ",0"), "limit.fbx"));  // travels exactly the limit
    CHECK_THROWS_AS(checkFbx(curve("0," + std::to_string(kMaxCurveTravel / 2 + 1) + ",0"), "over.fbx"), InputError);
    CHECK_NOTHROW(checkFbx(curve("0,1e-999,0"), "tiny.fbx"));  // below a double: 0
    CHECK_NOTHROW(checkFbx(curve("x,y"), "words.fbx"));  // not numbers: Assimp's to refuse
    CHECK_NOTHROW(checkFbx("", "empty.fbx"));
}

TEST_CASE("fbx check: a binary file's stored KeyValueFloat array is read and checked, naming the byte", "[fbx_check]") {
    // The smallest binary FBX: magic, version, one record "KeyValueFloat" with a stored float
    // array of 3 values, then the null record that closes the top list.
    const auto build = [](float middle, uint32_t count) {
        std::string b(std::string("Kaydara FBX Binary  \0", 21) + std::string("\x1a\x00", 2));
        const uint32_t version = 7400;
        b.append(reinterpret_cast<const char*>(&version), 4);
        const std::string name = "KeyValueFloat";
        const float values[3] = {0.0f, middle, 0.0f};
        std::string property = "f";
        const uint32_t encoding = 0, length = sizeof values;
        property.append(reinterpret_cast<const char*>(&count), 4);
        property.append(reinterpret_cast<const char*>(&encoding), 4);
        property.append(reinterpret_cast<const char*>(&length), 4);
        property.append(reinterpret_cast<const char*>(values), sizeof values);
        const size_t at = b.size();
        const uint32_t end = static_cast<uint32_t>(at + 13 + name.size() + property.size());
        const uint32_t properties = 1, propertyLength = static_cast<uint32_t>(property.size());
        b.append(reinterpret_cast<const char*>(&end), 4);
        b.append(reinterpret_cast<const char*>(&properties), 4);
        b.append(reinterpret_cast<const char*>(&propertyLength), 4);
        b += static_cast<char>(name.size());
        b += name + property;
        b += std::string(13, '\0');
        return b;
    };
    CHECK_NOTHROW(checkFbx(build(90.0f, 3), "good.fbx"));
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(build(-5.2e10f, 3), "far.fbx"); }),
               Catch::StartsWith("far.fbx: byte 27 (KeyValueFloat): an animation curve whose 3 values travel"));
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(build(1.0f, 4), "count.fbx"); }),
               Catch::StartsWith("count.fbx: byte 27 (KeyValueFloat): an array of 4 values in 12"));
}

TEST_CASE("fbx check: ASCII animation times that Assimp cannot take are refused with the line", "[fbx_check]") {
    const auto file = [](const std::string& start, const std::string& stop, const std::string& keys) {
        return kHead + "Objects:  {\n\tAnimationStack: 1, \"AnimStack::Take\", \"\" {\n\t\tProperties70:  {\n" +
               "\t\t\tP: \"LocalStart\", \"KTime\", \"Time\", \"\"," + start + "\n" +
               "\t\t\tP: \"LocalStop\", \"KTime\", \"Time\", \"\"," + stop + "\n\t\t}\n\t}\n" +
               "\tAnimationCurve: 2, \"AnimCurve::\", \"\" {\n\t\tKeyTime: *2 {\n\t\t\ta: " + keys + "\n\t\t}\n\t}\n}\n";
    };
    CHECK_NOTHROW(checkFbx(file("0", "46186158000", "0,46186158000"), "good.fbx"));
    CHECK_NOTHROW(checkFbx(file("0", "0", "-5,99999999999"), "no-range.fbx"));  // no range: every key counts
    CHECK_NOTHROW(checkFbx(file("20000", "30000", "10000,10001"), "margin.fbx"));  // 10,000 ticks either side, as Assimp
    CHECK(test::inputErrorOf([&] { checkFbx(file("46186158000", "0", "0,1"), "inverted.fbx"); }) ==
          "inverted.fbx:3: AnimationStack: an animation stack whose LocalStart (1 s) is after its LocalStop (0 s) (a damaged file)");
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(file("0", "46186158000", "92372316000,138558474000"), "late.fbx"); }),
               Catch::StartsWith("late.fbx:10: KeyTime: an animation curve whose 2 keys, from 2 s to 3 s, all lie outside the time "
                                 "range of every animation stack (0 s to 1 s)"));
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(file("0", "0", ""), "empty.fbx"); }),
               Catch::Contains("empty.fbx:10: KeyTime: an animation curve without keys"));
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(file("0", "0", "0,9223372036854775807"), "far.fbx"); }),
               Catch::Contains("far.fbx:10: KeyTime: an animation key at time 9223372036854775807, beyond any animation"));
    CHECK_THAT(test::inputErrorOf([&] { checkFbx(file("0", "99999999999999999999", "0,1"), "over.fbx"); }),
               Catch::Contains("over.fbx:3: AnimationStack: an animation stack whose time"));
    // Assimp reads a stack's time only from a KTime with its value; otherwise the template's
    // (Definitions), else 0. Fuzzing changed the type of a LocalStop to "KThme": Assimp read it
    // as 0, kept no key and aborted.
    std::string retyped = file("46186158000", "92372316000", "46186158000,92372316000");
    retyped.replace(retyped.find("\"LocalStop\", \"KTime\""), 22, "\"LocalStop\", \"KThme\"");
    CHECK(test::inputErrorOf([&] { checkFbx(retyped, "retyped.fbx"); }) ==
          "retyped.fbx:3: AnimationStack: an animation stack whose LocalStart (1 s) is after its LocalStop (0 s) (its LocalStop is "
          "no KTime value: the template's, or 0) (a damaged file)");
    const std::string templated = kHead + "Definitions:  {\n\tObjectType: \"AnimationStack\" {\n\t\tPropertyTemplate: \"FbxAnimStack\" {\n" +
                                  "\t\t\tProperties70:  {\n\t\t\t\tP: \"LocalStop\", \"KTime\", \"Time\", \"\",92372316000\n\t\t\t}\n\t\t}\n\t}\n}\n" +
                                  retyped.substr(kHead.size());
    CHECK_NOTHROW(checkFbx(templated, "templated.fbx"));  // the template's LocalStop: 2 s
}
