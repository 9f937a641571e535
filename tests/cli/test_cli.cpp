// The sparsedg command-line tool, run as a user would: exit codes, messages, files.
#include <catch2/catch.hpp>

#include <cstdio>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/io/result_file.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// A small folder: the first `count` frames of the bundled example.
void copyExampleFrames(const std::string& folder, int count) {
    int copied = 0;
    for (int i = 0; copied < count; i += 10, ++copied) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.obj", i);
        fs::copy_file(test::sourcePath("resources/example/") + name, folder + "/" + name);
    }
}

}  // namespace

TEST_CASE("cli: help and unknown input", "[cli]") {
    std::string out;
    CHECK(test::runCli("--help", &out) == 0);
    CHECK_THAT(out, Catch::Contains("decompose"));
    // The top-level help names every format the importer registry reads, and the glTF output.
    for (const Importer& importer : ImporterRegistry::global().importers())
        for (const std::string& extension : importer.extensions) CHECK_THAT(out, Catch::Contains(extension));
    CHECK_THAT(out, Catch::Contains("OUT.glb|OUT.gltf"));
    CHECK(test::runCli("decompose --help", &out) == 0);
    CHECK_THAT(out, Catch::Contains("--dmin"));
    CHECK_THAT(out, Catch::Contains("--component-solver"));  // every option of settingsOptions() is explained
    CHECK(test::runCli("frobnicate", &out) != 0);
    CHECK_THAT(out, Catch::Contains("unknown command"));
    CHECK(test::runCli("decompose", &out) != 0);
    CHECK(test::runCli("decompose x -o y.h5 --bogus", &out) != 0);
    CHECK_THAT(out, Catch::Contains("--bogus"));
}

TEST_CASE("cli: bad input folders give a clear error and a non-zero exit", "[cli][input]") {
    test::TempDir dir;
    std::string out;
    const std::string result = quoted(dir.file("r.h5"));

    SECTION("empty folder") {
        fs::create_directory(dir.file("empty"));
        CHECK(test::runCli("decompose " + quoted(dir.file("empty")) + " -o " + result, &out) != 0);
        CHECK_THAT(out, Catch::Contains("empty"));
    }
    SECTION("missing folder") {
        CHECK(test::runCli("decompose " + quoted(dir.file("nope")) + " -o " + result, &out) != 0);
        CHECK_THAT(out, Catch::Contains("nope"));
    }
    SECTION("mixed vertex counts") {
        fs::create_directory(dir.file("seq"));
        test::writeText(dir.file("seq/a1.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
        test::writeText(dir.file("seq/a2.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        CHECK(test::runCli("decompose " + quoted(dir.file("seq")) + " -o " + result, &out) != 0);
        CHECK_THAT(out, Catch::Contains("a2.obj"));
    }
    SECTION("changed face list") {
        fs::create_directory(dir.file("seq"));
        test::writeText(dir.file("seq/a1.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
        test::writeText(dir.file("seq/a2.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 1\n");
        CHECK(test::runCli("decompose " + quoted(dir.file("seq")) + " -o " + result, &out) != 0);
        CHECK_THAT(out, Catch::Contains("a2.obj"));
    }
    SECTION("NaN coordinate") {
        fs::create_directory(dir.file("seq"));
        test::writeText(dir.file("seq/a1.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
        test::writeText(dir.file("seq/a2.obj"), "v 0 0 0\nv 1 nan 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
        CHECK(test::runCli("decompose " + quoted(dir.file("seq")) + " -o " + result, &out) != 0);
        CHECK_THAT(out, Catch::Contains("a2.obj:2"));
    }
    SECTION("truncated file") {
        fs::create_directory(dir.file("seq"));
        test::writeText(dir.file("seq/a1.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n");
        test::writeText(dir.file("seq/a2.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n");
        CHECK(test::runCli("decompose " + quoted(dir.file("seq")) + " -o " + result, &out) != 0);
        CHECK_THAT(out, Catch::Contains("a2.off"));
    }
    CHECK_FALSE(fs::exists(dir.file("r.h5")));
}

TEST_CASE("cli: decompose, info, reconstruct and export on a small sequence", "[cli]") {
    test::TempDir dir;
    fs::create_directory(dir.file("my frames"));
    copyExampleFrames(dir.file("my frames"), 12);
    const std::string result = dir.file("result.h5");
    std::string out;
    for (const char* method : {"dg", "vertex"}) {
        DYNAMIC_SECTION("method " << method) {
            REQUIRE(test::runCli("decompose " + quoted(dir.file("my frames")) + " -o " + quoted(result) + " -K 4 --method " +
                                     method + " --iterations 3",
                                 &out) == 0);
            CHECK_THAT(out, Catch::Contains("iteration 002, E="));
            REQUIRE(fs::exists(result));
            REQUIRE(test::runCli("info " + quoted(result), &out) == 0);
            CHECK_THAT(out, Catch::Contains("K = 4"));
            CHECK_THAT(out, Catch::Contains("support_1pct"));
            CHECK_THAT(out, Catch::Contains("moving share"));
            CHECK_THAT(out, !Catch::Contains("/poses"));
            // The training frames' noise level (issue 31), as the result keeps it. (The verdict is not
            // checked: 12 frames of the example read 0.010, at the threshold.)
            const NoiseLevel level = loadDecomposition(result).noiseLevel;
            REQUIRE(level.measured());
            char noiseLine[96];
            std::snprintf(noiseLine, sizeof noiseLine, "noise level   training frames' vertex jitter %.3g, motion %.3g",
                          level.medianNoise, level.medianMotion);
            CHECK_THAT(out, Catch::Contains(noiseLine) && Catch::Contains("(/noise_level)"));
            // A result with a pose library (the studio's) lists its poses.
            Decomposition withPoses = loadDecomposition(result);
            withPoses.poses.add("smile", Eigen::VectorXd::Constant(4, 0.5));
            withPoses.poses.add("wide open", Eigen::VectorXd::Constant(4, -0.25));
            saveDecomposition(result, withPoses);
            REQUIRE(test::runCli("info " + quoted(result), &out) == 0);
            CHECK_THAT(out, Catch::Contains("poses         2 saved (/poses): \"smile\", \"wide open\""));

            // reconstruct --frame 5 --weights 1=0.5 equals the library's pose for the same weights.
            const std::string pose = dir.file("pose.obj");
            REQUIRE(test::runCli("reconstruct " + quoted(result) + " -o " + quoted(pose) + " --frame 5 --weights 1=0.5", &out) == 0);
            const Decomposition d = loadDecomposition(result);
            Eigen::VectorXd w = d.solution.weights.row(5).transpose();
            w(1) = 0.5;
            const Positions expected = PoseModel(d).pose(w);
            const PolygonMesh written = readMeshFile(pose);
            REQUIRE(written.vertices.rows() == expected.rows());
            CHECK((written.vertices - expected).cwiseAbs().maxCoeff() < 1e-12);

            CHECK(test::runCli("reconstruct " + quoted(result) + " -o " + quoted(pose) + " --weights 9=1", &out) != 0);
            CHECK_THAT(out, Catch::Contains("component 9"));

            REQUIRE(test::runCli("export " + quoted(result) + " -o " + quoted(dir.file("anim")) + " --animation", &out) == 0);
            CHECK(fs::exists(dir.file("anim/frame_0000.obj")));
            CHECK(fs::exists(dir.file("anim/frame_0011.obj")));
            REQUIRE(test::runCli("export " + quoted(result) + " -o " + quoted(dir.file("comps")) + " --components", &out) == 0);
            CHECK(fs::exists(dir.file("comps/component_0003.obj")));
        }
    }
}

TEST_CASE("cli: the result-file commands check their result and output alike, with one wording", "[cli][parameters]") {
    // reconstruct, fit and export share the check (app/cli/result_arguments.h): it comes before the
    // result is read, so a missing file is never opened.
    std::string out;
    for (const char* name : {"reconstruct", "fit", "export"}) {
        const std::string command = name;
        INFO(command);
        CHECK(test::runCli(command, &out) == 2);
        CHECK_THAT(out, Catch::Contains("sparsedg " + command + ": expected one RESULT.h5 (see --help)"));
        CHECK(test::runCli(command + " a.h5 b.h5 -o out", &out) == 2);
        CHECK_THAT(out, Catch::Contains("expected one RESULT.h5"));
        CHECK(test::runCli(command + " missing.h5", &out) == 2);
        CHECK_THAT(out, Catch::Contains("sparsedg " + command + ": the output is missing: -o " +
                                        (command == "export" ? "OUT" : "POSE.obj")));
    }
}

TEST_CASE("cli: bad parameters are refused before any work", "[cli][parameters]") {
    test::TempDir dir;
    fs::create_directory(dir.file("seq"));
    copyExampleFrames(dir.file("seq"), 3);
    const std::string base = "decompose " + quoted(dir.file("seq")) + " -o " + quoted(dir.file("r.h5")) + " ";
    std::string out;
    CHECK(test::runCli(base + "-K 0", &out) == 2);
    CHECK(test::runCli(base + "-K 100000", &out) == 2);
    CHECK_THAT(out, Catch::Contains("larger than the number of mesh elements"));
    CHECK(test::runCli(base + "--dmin 0.5 --dmax 0.2", &out) == 2);
    CHECK_THAT(out, Catch::Contains("d_max"));
    CHECK(test::runCli(base + "--iterations 0", &out) == 2);
    CHECK(test::runCli(base + "-K five", &out) == 2);
    CHECK_THAT(out, Catch::Contains("five"));
    CHECK(test::runCli(base + "--method nope", &out) == 2);
    // Compat mode is the reference's exact schedule: the fast component step would break it.
    CHECK(test::runCli(base + "--method vertex --compat -K 3 --component-solver fast", &out) == 2);
    CHECK_THAT(out, Catch::Contains("compat"));
    CHECK_FALSE(fs::exists(dir.file("r.h5")));
}

TEST_CASE("cli: evaluate prints and writes the locality columns", "[cli][evaluate]") {
    test::TempDir dir;
    fs::create_directory(dir.file("seq"));
    copyExampleFrames(dir.file("seq"), 12);
    std::string out;
    const std::string csv = dir.file("table.csv");
    REQUIRE(test::runCli("evaluate " + quoted(dir.file("seq")) + " --train-every 2 -K 3 --iterations 3 -q --csv " + quoted(csv),
                         &out) == 0);
    CHECK_THAT(out, Catch::Contains("sup_1pct") && Catch::Contains("moving") && Catch::Contains("dead"));
    const std::string table = test::readText(csv);
    REQUIRE_THAT(table, Catch::StartsWith("method,K,E_rms,KG,STED,STED_s,STED_t,support,support_1pct,moving_share,dead,seconds,lambda,"
                                          "support_1pct_above_noise,moving_share_above_noise\n"));
    // One row per method; the shares lie in [0, 1], support_1pct within the support.
    std::istringstream lines(table.substr(table.find('\n') + 1));
    std::string line;
    int rows = 0;
    while (std::getline(lines, line)) {
        std::vector<std::string> cells;
        std::istringstream fields(line);
        for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
        REQUIRE(cells.size() == 15);
        CHECK(std::stod(cells[12]) == 2.0);  // the lambda used: the default, given
        const double support = std::stod(cells[7]), support1pct = std::stod(cells[8]), moving = std::stod(cells[9]);
        CHECK(support1pct > 0);
        CHECK(support1pct <= support);
        CHECK(moving > 0);
        CHECK(moving <= 1);
        CHECK(std::stoi(cells[10]) >= 0);
        CHECK(std::stod(cells[11]) > 0);  // the decomposition took some time
        // Above the noise floor: never more than at the 1% thresholds alone.
        CHECK(std::stod(cells[13]) <= support1pct);
        CHECK(std::stod(cells[14]) <= moving);
        ++rows;
    }
    CHECK(rows == 2);
}

TEST_CASE("cli: evaluate --rigidity-report prints a line per component and the mean after each row", "[cli][evaluate]") {
    test::TempDir dir;
    fs::create_directory(dir.file("seq"));
    copyExampleFrames(dir.file("seq"), 12);
    std::string out;
    REQUIRE(test::runCli("evaluate " + quoted(dir.file("seq")) + " --train-every 2 -K 3 --iterations 3 --method vertex -q "
                         "--rigidity-report", &out) == 0);
    CHECK_THAT(out, Catch::Contains("n_rigid") && Catch::Contains("core_mov"));
    std::istringstream lines(out);
    int components = 0, means = 0;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string first;
        words >> first;
        if (first == "0" || first == "1" || first == "2") ++components;
        if (first == "mean") ++means;
    }
    CHECK(components == 3);
    CHECK(means == 1);
}

TEST_CASE("cli: input through the importer registry: animation files by content, a frame file for its folder", "[cli]") {
    test::TempDir dir;
    std::string out;
    // The reference tool's animation under another extension the registry lists.
    const std::string animation = dir.file("cylinder.hdf5");
    fs::copy_file(test::dataPath("splocs-cyl5k/reference-tool-files/animation_input.h5"), animation);
    const std::string result = dir.file("r.h5");
    REQUIRE(test::runCli("decompose " + quoted(animation) + " -o " + quoted(result) + " --method vertex -K 2 --iterations 1 -q",
                         &out) == 0);
    CHECK(loadDecomposition(result).frameCount() == 40);
    // A result is not an input sequence, whatever its extension: refused by content (exit 1).
    CHECK(test::runCli("decompose " + quoted(result) + " -o " + quoted(dir.file("x.h5")), &out) == 1);
    CHECK_THAT(out, Catch::Contains(result + ": not a file the Reference SPLOCS animation importer reads"));
    CHECK(test::runCli("decompose " + quoted(dir.file("notes.txt")) + " -o " + quoted(dir.file("x.h5")), &out) == 1);
    CHECK_THAT(out, Catch::Contains("no such file or folder"));
    test::writeText(dir.file("notes.txt"), "x");
    CHECK(test::runCli("decompose " + quoted(dir.file("notes.txt")) + " -o " + quoted(dir.file("x.h5")), &out) == 1);
    CHECK_THAT(out, Catch::Contains("(.obj, .off, .ply, .h5, .hdf5, .fbx, .gltf, .glb, .dae)"));
    // A frame file stands for its folder.
    fs::create_directory(dir.file("seq"));
    copyExampleFrames(dir.file("seq"), 4);
    REQUIRE(test::runCli("decompose " + quoted(dir.file("seq/frame_000.obj")) + " -o " + quoted(result) + " -K 2 --iterations 1 -q",
                         &out) == 0);
    CHECK(loadDecomposition(result).frameCount() == 4);
}
