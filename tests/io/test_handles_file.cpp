// The handles file of `sparsedg fit --handles` (io/handles_file.h): what it accepts, and errors
// that name the file and line for what it does not.
#include <catch2/catch.hpp>

#include <clocale>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/handles_file.h"

using namespace sdg;

TEST_CASE("handles file: vertex and target per line, comments and blank lines", "[io][handles]") {
    const VertexTargets t = parseHandles("# a comment\n\n3 0.5 -1 2e2\r\n  7.0\t1 2 3 # integral: an index\n0 +1 0 0\n", "h.txt", 10);
    CHECK(t.vertices == std::vector<int>{3, 7, 0});
    REQUIRE(t.positions.rows() == 3);
    CHECK(t.positions.row(0) == Eigen::RowVector3d(0.5, -1, 200));
    CHECK(t.positions.row(1) == Eigen::RowVector3d(1, 2, 3));
    CHECK(t.positions.row(2) == Eigen::RowVector3d(1, 0, 0));
    CHECK(t.weights.size() == 0);
    CHECK_FALSE(t.normalised);
}

TEST_CASE("handles file: bad lines name the file and line, nothing is cast before it is checked", "[io][handles]") {
    const auto error = [](const std::string& text) { return test::inputErrorOf([&] { parseHandles(text, "h.txt", 10); }); };
    CHECK_THAT(error("1 0 0 0\n10 0 0 0\n"), Catch::Contains("h.txt:2") && Catch::Contains("does not exist (0..9)"));
    CHECK_THAT(error("-1 0 0 0\n"), Catch::Contains("h.txt:1") && Catch::Contains("does not exist"));
    CHECK_THAT(error("2.5 0 0 0\n"), Catch::Contains("h.txt:1") && Catch::Contains("does not exist"));
    CHECK_THAT(error("1e300 0 0 0\n"), Catch::Contains("h.txt:1") && Catch::Contains("does not exist"));
    CHECK_THAT(error("nan 0 0 0\n"), Catch::Contains("h.txt:1") && Catch::Contains("a vertex index"));
    CHECK_THAT(error("1 0 inf 0\n"), Catch::Contains("h.txt:1") && Catch::Contains("a number (y)"));
    CHECK_THAT(error("1 0 0 1e999\n"), Catch::Contains("h.txt:1") && Catch::Contains("a number (z)"));
    CHECK_THAT(error("1 0 0\n"), Catch::Contains("h.txt:1") && Catch::Contains("3 fields"));
    CHECK_THAT(error("4 0 0 0\n4 1 1 1\n"), Catch::Contains("h.txt:2") && Catch::Contains("already has a handle (line 1)"));
    CHECK_THAT(error("# nothing\n\n"), Catch::Contains("h.txt") && Catch::Contains("no handles"));
}

TEST_CASE("handles file: numbers are read the same under any C locale", "[io][handles]") {
    // The studio sets the user's locale; a German "0,5" must not become the meaning of "0.5".
    const char* previous = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = previous ? previous : "C";
    const bool german = std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr;
    const VertexTargets t = parseHandles("1 0.5 0.25 0.125\n", "h.txt", 10);
    std::setlocale(LC_NUMERIC, saved.c_str());
    INFO("de_DE.UTF-8 " << (german ? "set" : "not installed: the C locale only"));
    CHECK(t.positions.row(0) == Eigen::RowVector3d(0.5, 0.25, 0.125));
}
