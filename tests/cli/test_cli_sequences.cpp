// decompose and evaluate with several inputs as one training set, run as a user would.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "sparsedg/io/result_file.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Frames first, first + 10, ... of the bundled example (`count` of them) into a new folder.
void copyExampleFrames(const std::string& folder, int first, int count) {
    fs::create_directories(folder);
    for (int i = 0; i < count; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.obj", first + 10 * i);
        fs::copy_file(test::sourcePath("resources/example/") + name, folder + "/" + name);
    }
}

// RFC 4180: fields in double quotes may hold commas, doubled quotes and line breaks.
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
    std::vector<std::vector<std::string>> rows(1);
    std::string cell;
    bool inQuotes = false, rowOpen = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        rowOpen = true;
        if (inQuotes) {
            if (c != '"') cell += c;
            else if (i + 1 < text.size() && text[i + 1] == '"') cell += text[++i];
            else inQuotes = false;
        } else if (c == '"') {
            inQuotes = true;
        } else if (c == ',') {
            rows.back().push_back(cell);
            cell.clear();
        } else if (c == '\n') {
            rows.back().push_back(cell);
            cell.clear();
            rows.emplace_back();
            rowOpen = false;
        } else {
            cell += c;
        }
    }
    if (rowOpen) rows.back().push_back(cell);
    else rows.pop_back();
    return rows;
}

}  // namespace

TEST_CASE("cli: decompose and evaluate two folders as one training set", "[cli][sequences]") {
    test::TempDir dir;
    const std::string walk = dir.file("walk"), run = dir.file("run");
    copyExampleFrames(walk, 0, 8);
    copyExampleFrames(run, 200, 6);
    std::string out;
    REQUIRE(test::runCli("decompose " + quoted(walk) + " " + quoted(run) + " -o " + quoted(dir.file("r.h5")) +
                             " -K 3 --iterations 3",
                         &out) == 0);
    CHECK_THAT(out, Catch::Contains("loaded 14 frames of 2 sequences"));
    CHECK_THAT(out, Catch::Contains("sequence walk: frames 0..7 (8) from " + walk));
    CHECK_THAT(out, Catch::Contains("sequence run: frames 8..13 (6) from " + run));
    const Decomposition d = loadDecomposition(dir.file("r.h5"));
    REQUIRE(d.frameCount() == 14);
    REQUIRE(d.sequences.size() == 2);
    CHECK(d.sequences[1].origin == run);
    CHECK_THAT(d.frameNames[8], Catch::EndsWith("frame_200.obj"));
    REQUIRE(test::runCli("info " + quoted(dir.file("r.h5")), &out) == 0);
    CHECK_THAT(out, Catch::Contains("sequence      run: frames 8..13 from " + run));

    const std::string csv = dir.file("table.csv");
    REQUIRE(test::runCli("evaluate " + quoted(walk) + " " + quoted(run) +
                             " --train-every 2 -K 3 --iterations 3 --method dg -q --csv " + quoted(csv),
                         &out) == 0);
    // walk: frames 0, 2, 4, 6 train; run: its frames 0, 2, 4 (8, 10, 12 of the set).
    CHECK_THAT(out, Catch::Contains("2 sequences: 14 frames (7 train: frames 0, n, 2n, ... of each sequence for n = 2; 7 test)"));
    CHECK_THAT(out, Catch::Contains("(4 test frames)") && Catch::Contains("(3 test frames)"));
    const auto rows = csvRows(test::readText(csv));
    REQUIRE(rows.size() == 4);
    CHECK(rows[0].back() == "test_frames");
    CHECK(rows[0][15] == "sequence");
    REQUIRE(rows[1].size() == 17);
    CHECK(rows[1][15] == "all");
    CHECK(rows[1][16] == "7");
    CHECK(rows[2][15] == "walk");
    CHECK(rows[2][16] == "4");
    CHECK(rows[3][15] == "run");
    CHECK(rows[3][16] == "3");
    // The pooled STED_t is the frame-weighted mean of the two.
    const double pooled = std::stod(rows[1][6]), walkT = std::stod(rows[2][6]), runT = std::stod(rows[3][6]);
    CHECK(pooled == Approx((4 * walkT + 3 * runT) / 7).epsilon(1e-8));
}

TEST_CASE("cli: evaluate's CSV quotes a sequence name that holds a comma or a quote", "[cli][sequences]") {
    test::TempDir dir;
    const std::string walk = dir.file("walk, slow"), run = dir.file("run \"fast\"");
    copyExampleFrames(walk, 0, 4);
    copyExampleFrames(run, 200, 4);
    const std::string csv = dir.file("table.csv");
    std::string out;
    REQUIRE(test::runCli("evaluate " + quoted(walk) + " " + quoted(run) +
                             " --train-every 2 -K 2 --iterations 2 --method dg -q --csv " + quoted(csv),
                         &out) == 0);
    const std::string text = test::readText(csv);
    CHECK_THAT(text, Catch::Contains(",\"walk, slow\",2\n") && Catch::Contains(",\"run \"\"fast\"\"\",2\n"));
    const auto rows = csvRows(text);
    REQUIRE(rows.size() == 4);
    for (const auto& row : rows) CHECK(row.size() == 17);  // no name splits a row
    CHECK(rows[2][15] == "walk, slow");
    CHECK(rows[3][15] == "run \"fast\"");
}

TEST_CASE("cli: a second input with another mesh is an error naming it", "[cli][sequences]") {
    test::TempDir dir;
    copyExampleFrames(dir.file("walk"), 0, 3);
    fs::create_directories(dir.file("tetra"));
    for (const char* name : {"a.obj", "b.obj"})
        test::writeText(dir.file("tetra/") + name, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
    std::string out;
    CHECK(test::runCli("decompose " + quoted(dir.file("walk")) + " " + quoted(dir.file("tetra")) + " -o " +
                           quoted(dir.file("r.h5")) + " -q",
                       &out) == 1);
    CHECK_THAT(out, Catch::Contains(dir.file("tetra") + ": has 4 vertices but " + dir.file("walk") + " has"));
    CHECK_FALSE(fs::exists(dir.file("r.h5")));
    CHECK(test::runCli("evaluate " + quoted(dir.file("walk")) + " " + quoted(dir.file("tetra")) + " -q", &out) == 1);
    CHECK_THAT(out, Catch::Contains(dir.file("tetra") + ": has 4 vertices"));
}
