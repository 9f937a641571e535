// The Collada pre-check (lib/src/io/assimp/dae_check.h), called on bytes directly: counts and
// strides the file cannot hold and bytes that are no XML character are refused, with the line;
// what fits is left to Assimp. (Through the importer: tests/io/test_assimp_importer.cpp.)
#include <catch2/catch.hpp>

#include <string>

#include "io/assimp/dae_check.h"
#include "sparsedg/core/errors.h"
#include "../support.h"

using namespace sdg;
using sdg::assimp::checkDae;

namespace {

const std::string kSource = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
                            "<COLLADA>\n"
                            "<float_array id=\"p\" count=\"6\">0 0 0 1 0 0</float_array>\n"
                            "<accessor count=\"2\" stride=\"3\"/>\n"
                            "<p>0 1</p>\n"
                            "</COLLADA>\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("dae check: counts and strides within the file's bytes pass, with leading zeros or spaces", "[dae_check]") {
    CHECK_NOTHROW(checkDae(kSource, "good.dae"));
    CHECK_NOTHROW(checkDae(replaced(kSource, "count=\"6\"", "count=\" 0006\""), "zeros.dae"));
    // A count of exactly the file's size is still possible; one more is not.
    const std::string placeholder = replaced(kSource, "count=\"2\"", "count=\"000\"");
    const std::string size = std::to_string(placeholder.size()), more = std::to_string(placeholder.size() + 1);
    REQUIRE(size.size() == 3);
    REQUIRE(more.size() == 3);
    CHECK_NOTHROW(checkDae(replaced(placeholder, "count=\"000\"", "count=\"" + size + "\""), "fits.dae"));
    CHECK_THROWS_AS(checkDae(replaced(placeholder, "count=\"000\"", "count=\"" + more + "\""), "over.dae"), InputError);
    // Not a count attribute: "count=" without a quote, and a key at the very end.
    CHECK_NOTHROW(checkDae(kSource + "<!-- count=99999999999 -->\ncount=", "tail.dae"));
}

TEST_CASE("dae check: a count or stride larger than the file is refused, naming the file and its line", "[dae_check]") {
    const std::string huge = replaced(kSource, "count=\"6\"", "count=\"268435456\"");
    CHECK(test::inputErrorOf([&] { checkDae(huge, "bad.dae"); }) ==
          "bad.dae:3: a Collada count of 268435456 is more than the file's " + std::to_string(huge.size()) +
              " bytes can hold (a damaged file)");
    const std::string longer = replaced(kSource, "stride=\"3\"", "stride=\"" + std::string(40, '0') + std::string(30, '9') + "\"");
    CHECK_THAT(test::inputErrorOf([&] { checkDae(longer, "long.dae"); }),
               Catch::StartsWith("long.dae:4: a Collada stride of 99999999999999999999... is more than the file's"));
}

TEST_CASE("dae check: bytes that are not XML characters are refused with their offset and line", "[dae_check]") {
    std::string binary = kSource;
    const size_t at = binary.find("<p>") + 4;
    binary[at] = '\xff';
    CHECK(test::inputErrorOf([&] { checkDae(binary, "bin.dae"); }) ==
          "bin.dae:5: not XML text: byte " + std::to_string(at) + " is not a character of a Collada file (a damaged file)");
    std::string control = kSource;
    control[control.find("COLLADA")] = '\x01';
    CHECK_THAT(test::inputErrorOf([&] { checkDae(control, "ctl.dae"); }), Catch::StartsWith("ctl.dae:2: not XML text"));
    // A UTF-8 sequence cut by the end of the file.
    CHECK_THAT(test::inputErrorOf([&] { checkDae(kSource + "\xc3", "cut.dae"); }), Catch::Contains("not XML text"));
    // Multi-byte UTF-8 (a name in Greek, an emoji), tab and CRLF are characters.
    CHECK_NOTHROW(checkDae(kSource + "<!-- \xce\xb1\xce\xb2 \xf0\x9f\x98\x80 -->\t\r\n", "utf8.dae"));
}
