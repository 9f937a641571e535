// The marker file of `sparsedg evaluate --marker-file` (io/marker_file.h): vertex ids, or a
// handles file whose coordinates are not used; errors name the file and line.
#include <catch2/catch.hpp>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/marker_file.h"

using namespace sdg;

TEST_CASE("marker file: one vertex per line, or a handles file's lines", "[io][markers]") {
    CHECK(parseMarkers("# markers\n3\n\n 7.0 # integral\r\n0 1 2 3\n", "m.txt", 10) == std::vector<int>{3, 7, 0});
}

TEST_CASE("marker file: bad lines name the file and line", "[io][markers]") {
    const auto error = [](const std::string& text) { return test::inputErrorOf([&] { parseMarkers(text, "m.txt", 10); }); };
    CHECK_THAT(error("1\n10\n"), Catch::Contains("m.txt:2") && Catch::Contains("does not exist (0..9)"));
    CHECK_THAT(error("-1\n"), Catch::Contains("m.txt:1") && Catch::Contains("does not exist"));
    CHECK_THAT(error("2.5\n"), Catch::Contains("m.txt:1") && Catch::Contains("does not exist"));
    CHECK_THAT(error("1e300\n"), Catch::Contains("m.txt:1") && Catch::Contains("does not exist"));
    CHECK_THAT(error("x\n"), Catch::Contains("m.txt:1") && Catch::Contains("a vertex index"));
    CHECK_THAT(error("1 2\n"), Catch::Contains("m.txt:1") && Catch::Contains("2 fields"));
    CHECK_THAT(error("1 0 nan 0\n"), Catch::Contains("m.txt:1") && Catch::Contains("a number"));
    CHECK_THAT(error("4\n4\n"), Catch::Contains("m.txt:2") && Catch::Contains("a marker already (line 1)"));
    CHECK_THAT(error("# nothing\n"), Catch::Contains("m.txt") && Catch::Contains("no markers"));
    CHECK_THAT(test::inputErrorOf([] { readMarkerFile("/nonexistent/markers.txt", 10); }), Catch::Contains("cannot open"));
}
