// sparsedg fit, run as a user would: a held-out frame as target, handles, and bad input refused
// with the file and line named, exit 1 and nothing written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Every 10th example frame up to `count` of them into `folder` (frame_000, frame_010, ...).
void copyExampleFrames(const std::string& folder, int count) {
    for (int i = 0; i < count; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.obj", 10 * i);
        fs::copy_file(test::sourcePath("resources/example/") + name, folder + "/" + name);
    }
}

double numberAfter(const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    REQUIRE(at != std::string::npos);
    return std::stod(text.substr(at + key.size()));
}

}  // namespace

TEST_CASE("cli evaluate --fit: vertex or features, anything else refused", "[cli][fit]") {
    test::TempDir dir;
    std::string out;
    CHECK(test::runCli("evaluate " + quoted(dir.path()) + " --fit nope", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--fit expects vertex or features"));
    CHECK(test::runCli("evaluate " + quoted(dir.path()) + " --fit-pull -1", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--fit-pull must be finite and >= 0"));
    REQUIRE(test::runCli("evaluate --help", &out) == 0);
    CHECK_THAT(out, Catch::Contains("--fit vertex|features"));
    CHECK_THAT(out, Catch::Contains("--fit-pull P"));
}

TEST_CASE("cli fit: a held-out frame, handles, and bad input", "[cli][fit][slow]") {
    test::TempDir dir;
    fs::create_directory(dir.file("frames"));
    copyExampleFrames(dir.file("frames"), 12);
    const std::string result = dir.file("result.h5"), pose = dir.file("pose.obj"), csv = dir.file("w.csv");
    std::string out;
    REQUIRE(test::runCli("decompose " + quoted(dir.file("frames")) + " -o " + quoted(result) + " -K 4 --iterations 3 -q", &out) == 0);
    const Decomposition d = loadDecomposition(result);
    const int V = static_cast<int>(d.reference.rows());

    SECTION("--target: an unseen frame, E_rms no higher than the feature-space start") {
        const std::string frame = test::sourcePath("resources/example/frame_250.obj");
        REQUIRE(test::runCli("fit " + quoted(result) + " --target " + quoted(frame) + " -o " + quoted(pose) +
                                 " --weights-out " + quoted(csv),
                             &out) == 0);
        const double erms = numberAfter(out, "E_rms "), start = numberAfter(out, "(start ");
        CHECK(erms > 0);
        CHECK(erms <= start);
        // The output sits where the target is (its rigid motion re-applied): close to it everywhere.
        const PolygonMesh written = readMeshFile(pose), target = readMeshFile(frame);
        REQUIRE(written.vertices.rows() == V);
        const double diagonal = (target.vertices.colwise().maxCoeff() - target.vertices.colwise().minCoeff()).norm();
        CHECK((written.vertices - target.vertices).rowwise().norm().maxCoeff() < 0.2 * diagonal);
        const std::string weights = test::readText(csv);
        CHECK(weights.rfind("component,weight\n0,", 0) == 0);
        CHECK(std::count(weights.begin(), weights.end(), '\n') == 1 + d.componentCount());
    }

    SECTION("--handles: three handles on frame 5's pose are met") {
        const Positions goal = PoseModel(d).pose(d.solution.weights.row(5).transpose());
        char text[512];
        std::snprintf(text, sizeof text, "# vertex x y z\n%d %.17g %.17g %.17g\n\n%d %.17g %.17g %.17g\n%d %.17g %.17g %.17g\n", 10,
                      goal(10, 0), goal(10, 1), goal(10, 2), 300, goal(300, 0), goal(300, 1), goal(300, 2), 600, goal(600, 0),
                      goal(600, 1), goal(600, 2));
        test::writeText(dir.file("handles.txt"), text);
        REQUIRE(test::runCli("fit " + quoted(result) + " --handles " + quoted(dir.file("handles.txt")) + " -o " + quoted(pose), &out) == 0);
        CHECK_THAT(out, Catch::Contains("of the diagonal"));
        // The fit meets the handles exactly on the plain solve (PoseModel::previewPose); the written
        // pose is the settled one (PoseModel::pose, as `reconstruct` gives it for the written
        // weights), whose stiffened undeformed triangles move vertices by a small fraction of that.
        const double share = numberAfter(out, "), ");
        CHECK(share < 0.1);  // percent of the diagonal
        const PolygonMesh written = readMeshFile(pose);
        const double diagonal = (goal.colwise().maxCoeff() - goal.colwise().minCoeff()).norm();
        for (int v : {10, 300, 600}) CHECK((written.vertices.row(v) - goal.row(v)).norm() < 1e-3 * diagonal);
        // --falloff R starts from mesh IK's weights: its prior applies, the weights alone's
        // --stillness and --mu would do nothing and are refused; with --falloff 0 they apply.
        const std::string base = "fit " + quoted(result) + " --handles " + quoted(dir.file("handles.txt")) + " -o " + quoted(pose);
        REQUIRE(test::runCli(base + " --falloff 0.2 --prior 1e-3", &out) == 0);
        CHECK_THAT(out, Catch::Contains("mesh IK's weights alone: worst handle") && Catch::Contains("falloff 0.2 of the diagonal"));
        CHECK(test::runCli(base + " --falloff 0.2 --stillness 5", &out) == 2);
        CHECK_THAT(out, Catch::Contains("--stillness and --mu go with --falloff 0 or --rigid"));
        CHECK(test::runCli(base + " --falloff auto --mu 1", &out) == 2);
        CHECK(test::runCli(base + " --falloff 0 --prior 1e-3", &out) == 2);
        CHECK_THAT(out, Catch::Contains("--prior goes with mesh IK"));
        CHECK(test::runCli(base + " --falloff 0 --stillness 5", &out) == 0);
    }

    SECTION("--rigid: frame 5's pose moved rigidly is found, pose and motion") {
        const Positions goal = PoseModel(d).pose(d.solution.weights.row(5).transpose());
        // A planted motion: 25 degrees about a tilted axis and a shift of a third of the size.
        const double diagonal = (goal.colwise().maxCoeff() - goal.colwise().minCoeff()).norm();
        RigidMotion planted;
        planted.rotation = Eigen::AngleAxisd(25.0 * M_PI / 180.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        planted.translation << 0.3 * diagonal, -0.1 * diagonal, 0.2 * diagonal;
        const Positions moved = planted.apply(goal);
        std::string text = "# frame 5's pose, moved\n";
        for (int v = 0; v < V; v += V / 12) {
            char line[160];
            std::snprintf(line, sizeof line, "%d %.17g %.17g %.17g\n", v, moved(v, 0), moved(v, 1), moved(v, 2));
            text += line;
        }
        test::writeText(dir.file("markers.txt"), text);
        const std::string base = "fit " + quoted(result) + " --handles " + quoted(dir.file("markers.txt")) + " -o " + quoted(pose);
        REQUIRE(test::runCli(base + " --rigid", &out) == 0);
        CHECK_THAT(out, Catch::Contains("rigid motion: rotation"));
        // 13 markers on a bending bone leave a little room between bend and rotation.
        CHECK(numberAfter(out, "rotation ") == Approx(25.0).margin(2.0));
        INFO(out);
        const double withRigid = numberAfter(out.substr(out.find("worst handle")), "), ");
        CHECK(withRigid < 0.5);  // percent of the diagonal
        const PolygonMesh written = readMeshFile(pose);
        CHECK((written.vertices - moved).rowwise().norm().maxCoeff() < 0.02 * diagonal);
        // Without --rigid the weights alone cannot meet the markers (a local edit, the default,
        // would reach them by its offsets: a bump, not the pose).
        REQUIRE(test::runCli(base + " --falloff 0", &out) == 0);
        CHECK(numberAfter(out.substr(out.find("worst handle")), "), ") > 10 * withRigid);
        CHECK(test::runCli("fit " + quoted(result) + " --target " + quoted(dir.file("markers.txt")) + " --rigid -o " + quoted(pose), &out) == 2);
    }

    SECTION("bad input names the file and line, exits 1 and writes nothing") {
        const std::string handles = dir.file("bad.txt");
        const std::string base = "fit " + quoted(result) + " --handles " + quoted(handles) + " -o " + quoted(pose) +
                                 " --weights-out " + quoted(csv);
        test::writeText(handles, "1 0 0 0\n" + std::to_string(V) + " 0 0 0\n");
        CHECK(test::runCli(base, &out) == 1);
        CHECK_THAT(out, Catch::Contains("bad.txt:2") && Catch::Contains("does not exist"));
        test::writeText(handles, "1 0 0 0\n2 0 zero 0\n");
        CHECK(test::runCli(base, &out) == 1);
        CHECK_THAT(out, Catch::Contains("bad.txt:2") && Catch::Contains("zero"));
        test::writeText(handles, "1 0 0\n");
        CHECK(test::runCli(base, &out) == 1);
        CHECK_THAT(out, Catch::Contains("bad.txt:1") && Catch::Contains("vertex x y z"));
        test::writeText(handles, "1 0 0 0\n1 1 1 1\n");
        CHECK(test::runCli(base, &out) == 1);
        CHECK_THAT(out, Catch::Contains("bad.txt:2") && Catch::Contains("already"));
        test::writeText(handles, "# nothing\n");
        CHECK(test::runCli(base, &out) == 1);
        CHECK_THAT(out, Catch::Contains("bad.txt") && Catch::Contains("empty"));
        // A target with the wrong vertex count.
        const TriangleMesh small = test::grid(1, 1, 2, 2);
        writeObj(dir.file("small.obj"), small.vertices, small.faces);
        CHECK(test::runCli("fit " + quoted(result) + " --target " + quoted(dir.file("small.obj")) + " -o " + quoted(pose), &out) == 1);
        CHECK_THAT(out, Catch::Contains("small.obj") && Catch::Contains("vertices"));
        CHECK(!fs::exists(pose));
        CHECK(!fs::exists(csv));
        // --target and --handles exclude each other (a parameter error).
        CHECK(test::runCli("fit " + quoted(result) + " --target " + quoted(dir.file("small.obj")) + " --handles " + quoted(handles) +
                               " -o " + quoted(pose),
                           &out) == 2);
    }
}
