// `sparsedg evaluate --markers / --marker-file` (app/cli/marker_table.cpp): the marker rows in
// the table and the CSV, and clear errors for options that do not go together.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "../support.h"

using namespace sdg;

namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

}  // namespace

TEST_CASE("evaluate --markers: a marker row per count after its row, in the table and the CSV", "[cli][markers]") {
    test::TempDir dir;
    test::writeObjFrames(test::articulatedTube(12, 12, 20), dir.file("tube"));
    std::string out;
    const std::string common = "evaluate '" + dir.file("tube") + "' --train-every 3 -K 2 --method vertex -q --marker-frames 2 ";
    REQUIRE(test::runCli(common + "--markers 3,6 --csv '" + dir.file("m.csv") + "'", &out) == 0);
    CHECK_THAT(out, Catch::Contains("markers   3, 2 frames: rms rest") && Catch::Contains("markers   6, 2 frames"));
    const auto csv = lines(test::readText(dir.file("m.csv")));
    REQUIRE(csv.size() == 4u);  // header, the row, two marker rows
    const auto header = fields(csv[0]);
    const auto column = [&](const std::string& name) {
        return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    REQUIRE(column("markers") < header.size());
    REQUIRE(column("floor_handle_worst") == header.size() - 1);
    for (size_t r = 1; r < csv.size(); ++r) CHECK(fields(csv[r]).size() == header.size());
    CHECK(fields(csv[1])[column("markers")].empty());
    CHECK(fields(csv[2])[column("markers")] == "3");
    CHECK(fields(csv[3])[column("markers")] == "6");
    CHECK(fields(csv[3])[column("marker_frames")] == "2");
    CHECK(fields(csv[3])[column("E_rms")].empty());
    CHECK(std::stod(fields(csv[3])[column("arap_handle_worst")]) < 1e-12);

    // A marker file (a handles file works too); errors.
    test::writeText(dir.file("markers.txt"), "0\n17 0.5 0.5 0.5\n100\n");
    REQUIRE(test::runCli(common + "--marker-file '" + dir.file("markers.txt") + "'", &out) == 0);
    CHECK_THAT(out, Catch::Contains("markers   3, 2 frames"));
    test::writeText(dir.file("bad.txt"), "0\n9999\n");
    CHECK(test::runCli(common + "--marker-file '" + dir.file("bad.txt") + "'", &out) != 0);
    CHECK_THAT(out, Catch::Contains("bad.txt:2") && Catch::Contains("does not exist"));
    CHECK(test::runCli(common + "--markers 3 --marker-file '" + dir.file("markers.txt") + "'", &out) != 0);
    CHECK_THAT(out, Catch::Contains("not both"));
    CHECK(test::runCli(common + "--marker-falloff 0.3", &out) != 0);
    CHECK_THAT(out, Catch::Contains("--marker-falloff goes with --markers"));
    CHECK(test::runCli(common + "--markers 3 --marker-falloff 0", &out) != 0);
    CHECK_THAT(out, Catch::Contains("--marker-falloff must be"));
    CHECK(test::runCli(common + "--markers 0", &out) != 0);
    CHECK_THAT(out, Catch::Contains("at least 1"));
}
