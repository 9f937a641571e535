// The artist's round trip (issue 23): an OBJ sequence with texture coordinates, normals, two
// material groups, quads and an .mtl, decomposed and exported by every OBJ path (reconstruct,
// export --animation, export --components, fit, the pose library): the input's vt lines and
// face corners come back unchanged, in the input's vertex order, with the materials and the
// .mtl beside; vn recomputed per pose. Without any of that the files are what they were.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <charconv>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../support.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/io/pose_library_export.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/pose/pose_model.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

constexpr int kAround = 12, kRings = 10;

std::string shortest(double v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The texture's bytes (not an image: only copied, never decoded here).
const std::string kSkin("\x89PNG\r\n\x1a\n\0skin", 12);
const char* kMtl = "# two materials\nnewmtl Lower part\nKd 0.8 0.2 0.2\n\nnewmtl Upper\nKd 0.2 0.2 0.8\nmap_Kd skin.png\n";

// The articulated tube's frames as OBJ files a modeller would write: quads, vt with a seam (one
// more column of vt than of vertices), smooth vn on the lower half (one per vertex) and flat vn on
// the upper half (one per quad), "Lower part" and "Upper" groups, mtllib, o/g/s lines. Every frame
// has the same vt and face lines; v and vn are the frame's.
std::string texturedTubeFrame(const Positions& x, int frame) {
    std::string s = "# textured tube, frame " + std::to_string(frame) + "\nmtllib tube.mtl\no Tube\n";
    for (Eigen::Index v = 0; v < x.rows(); ++v) s += "v " + shortest(x(v, 0)) + " " + shortest(x(v, 1)) + " " + shortest(x(v, 2)) + "\n";
    for (int r = 0; r < kRings; ++r)
        for (int a = 0; a <= kAround; ++a)
            s += "vt " + shortest(static_cast<double>(a) / kAround) + " " + shortest(static_cast<double>(r) / (kRings - 1)) + "\n";
    // vn values: anything unit (exports recompute them); the smooth ones first, then flat ones.
    const int half = (kRings - 1) / 2;
    for (Eigen::Index v = 0; v < x.rows(); ++v) s += "vn 0 0 1\n";
    for (int q = 0; q < (kRings - 1 - half) * kAround; ++q) s += "vn 1 0 0\n";
    int flat = 0;
    for (int r = 0; r + 1 < kRings; ++r) {
        if (r == 0) s += "usemtl Lower part\ns 1\n";
        if (r == half) s += "g upper\nusemtl Upper\ns off\n";
        for (int a = 0; a < kAround; ++a) {
            const int v00 = r * kAround + a, v01 = r * kAround + (a + 1) % kAround, v10 = v00 + kAround, v11 = v01 + kAround;
            const int t00 = r * (kAround + 1) + a, t01 = t00 + 1, t10 = t00 + kAround + 1, t11 = t01 + kAround + 1;
            const int corners[4][2] = {{v00, t00}, {v01, t01}, {v11, t11}, {v10, t10}};
            s += "f";
            for (const auto& c : corners) {
                const int vn = r < half ? c[0] : static_cast<int>(x.rows()) + flat;
                s += " " + std::to_string(c[0] + 1) + "/" + std::to_string(c[1] + 1) + "/" + std::to_string(vn + 1);
            }
            s += "\n";
            if (r >= half) ++flat;
        }
    }
    return s;
}

void writeTexturedTube(const std::string& folder, int frames) {
    fs::create_directories(folder);
    const MeshSequence tube = test::articulatedTube(frames, kAround, kRings);
    for (int f = 0; f < frames; ++f)
        test::writeText(folder + "/" + numberedObjName("frame", f, frames), texturedTubeFrame(tube.frames[static_cast<size_t>(f)], f));
    test::writeText(folder + "/tube.mtl", kMtl);
    test::writeText(folder + "/skin.png", kSkin);
}

std::vector<std::string> lines(const std::string& text, const std::vector<std::string>& keys) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        for (const std::string& key : keys)
            if (line.rfind(key + " ", 0) == 0) out.push_back(line);
    return out;
}

// What must be the input's in every exported OBJ: mtllib, vt, usemtl and f lines, in order.
const std::vector<std::string> kKept = {"mtllib", "vt", "usemtl", "f"};

// The normal of each vn slot as this test computes it on its own: the smooth slots (one per
// vertex) average the area-weighted normals of the quads' triangles around the vertex, a flat
// slot is its quad's normal.
void checkNormals(const std::string& objText, const std::string& label) {
    INFO(label);
    const PolygonMesh mesh = parseObj(objText, label);
    const std::vector<std::string> vn = lines(objText, {"vn"});
    const int V = kAround * kRings, half = (kRings - 1) / 2;
    REQUIRE(static_cast<int>(vn.size()) == V + (kRings - 1 - half) * kAround);
    std::vector<Eigen::Vector3d> expected(vn.size(), Eigen::Vector3d::Zero());
    int flat = 0;
    for (size_t p = 0; p < mesh.polygons.size(); ++p) {
        const std::vector<int>& q = mesh.polygons[p];
        const auto x = [&](int i) { return Eigen::Vector3d(mesh.vertices.row(q[static_cast<size_t>(i)]).transpose()); };
        const Eigen::Vector3d n1 = (x(1) - x(0)).cross(x(2) - x(0)), n2 = (x(2) - x(0)).cross(x(3) - x(0));
        const bool lower = static_cast<int>(p) / kAround < half;
        if (lower) {
            // Fan (0 1 2), (0 2 3): corner 0 in both, 1 in the first, 2 in both, 3 in the second.
            expected[static_cast<size_t>(q[0])] += n1 + n2;
            expected[static_cast<size_t>(q[1])] += n1;
            expected[static_cast<size_t>(q[2])] += n1 + n2;
            expected[static_cast<size_t>(q[3])] += n2;
        } else {
            expected[static_cast<size_t>(V + flat++)] = n1 + n2;
        }
    }
    double worst = 0;
    for (size_t i = 0; i < vn.size(); ++i) {
        std::istringstream in(vn[i].substr(3));
        Eigen::Vector3d n;
        in >> n.x() >> n.y() >> n.z();
        // A slot no triangle touches (the smooth slots of the upper rings) is (0, 0, 1).
        const Eigen::Vector3d want = expected[i].isZero() ? Eigen::Vector3d(0, 0, 1) : expected[i].normalized();
        worst = std::max(worst, (n - want).norm());
    }
    CHECK(worst < 1e-12);
}

}  // namespace

TEST_CASE("cli surface: an OBJ sequence's vt, corners, materials and .mtl survive every OBJ export", "[cli][surface]") {
    test::TempDir dir;
    const std::string frames = dir.file("tube"), result = dir.file("r.h5");
    const int F = 8;
    writeTexturedTube(frames, F);
    const std::string input0 = test::readText(frames + "/frame_0000.obj");
    std::string out;
    REQUIRE(test::runCli("decompose " + quoted(frames) + " -o " + quoted(result) + " -K 4 --iterations 10 -q", &out) == 0);
    const Decomposition d = loadDecomposition(result);
    REQUIRE(d.surface.hasTexcoords());
    CHECK(d.surface.texcoords.rows() == (kAround + 1) * kRings);
    CHECK(d.surface.materials == std::vector<std::string>{"Lower part", "Upper"});
    CHECK(d.surface.polygonSizes == std::vector<int>(static_cast<size_t>((kRings - 1) * kAround), 4));
    REQUIRE(d.surface.materialLibraries.size() == 1);
    CHECK(d.surface.materialLibraries[0].text == kMtl);

    // info says what is kept, for the input and the result.
    REQUIRE(test::runCli("info " + quoted(result), &out) == 0);
    CHECK_THAT(out, Catch::Contains("surface       130 texture coordinates, 180 normal slots, materials \"Lower part\", \"Upper\", "
                                    "108 polygons, mtllib tube.mtl (kept) (/surface)"));
    REQUIRE(test::runCli("info " + quoted(frames), &out) == 0);
    CHECK_THAT(out, Catch::Contains("surface       130 texture coordinates"));

    const auto checkFile = [&](const std::string& path, const std::string& label) {
        INFO(label << ": " << path);
        REQUIRE(fs::exists(path));
        const std::string text = test::readText(path);
        CHECK(lines(text, kKept) == lines(input0, kKept));
        checkNormals(text, label);
        CHECK(test::readText((fs::path(path).parent_path() / "tube.mtl").string()) == kMtl);
        // The texture the .mtl names beside it, and the o, g and s lines in their order.
        CHECK(test::readText((fs::path(path).parent_path() / "skin.png").string()) == kSkin);
        CHECK(lines(text, {"o", "g", "s"}) == std::vector<std::string>{"o Tube", "s 1", "g upper", "s off"});
        return text;
    };

    // reconstruct --frame 0: the input's vertex order (each v within the reconstruction's error of frame 0's).
    const std::string pose = dir.file("poses/pose.obj");
    fs::create_directories(dir.file("poses"));
    REQUIRE(test::runCli("reconstruct " + quoted(result) + " -o " + quoted(pose) + " --frame 0", &out) == 0);
    const std::string poseText = checkFile(pose, "reconstruct");
    const Positions reconstructed = parseObj(poseText, pose).vertices, input = parseObj(input0, "frame 0").vertices;
    REQUIRE(reconstructed.rows() == input.rows());
    CHECK((reconstructed - input).rowwise().norm().maxCoeff() < 0.02);  // a vertex's own position, the tube is 1 long

    // export --animation: every frame; the normals are each pose's (the tube bends, frames differ).
    REQUIRE(test::runCli("export " + quoted(result) + " -o " + quoted(dir.file("animation")) + " --animation", &out) == 0);
    std::vector<std::string> vnOfFrames;
    for (int f = 0; f < F; ++f) {
        const std::string text = checkFile(dir.file("animation/" + numberedObjName("frame", f, F)), "export --animation frame " + std::to_string(f));
        vnOfFrames.push_back(lines(text, {"vn"})[static_cast<size_t>(4 * kAround + 3)]);  // ring 4, past the first joint
    }
    CHECK(vnOfFrames.front() != vnOfFrames[F / 2]);

    // export --components (OBJ) and fit --handles.
    REQUIRE(test::runCli("export " + quoted(result) + " -o " + quoted(dir.file("components")) + " --components", &out) == 0);
    checkFile(dir.file("components/" + numberedObjName("component", 2, 4)), "export --components");
    test::writeText(dir.file("handles.txt"), "0 0 0 0\n119 0.1 0.9 0.1\n");
    fs::create_directories(dir.file("fit"));
    REQUIRE(test::runCli("fit " + quoted(result) + " --handles " + quoted(dir.file("handles.txt")) + " -o " + quoted(dir.file("fit/fit.obj")), &out) == 0);
    checkFile(dir.file("fit/fit.obj"), "fit");

    // The pose library export (the studio's File > Export Pose Library).
    const PoseModel model(d);
    PoseLibrary library(d.componentCount());
    Eigen::VectorXd w = Eigen::VectorXd::Zero(d.componentCount());
    w(1) = 0.7;
    library.add("half bent", w);
    const std::vector<std::string> written = exportPoseLibrary(dir.file("library"), model, library);
    REQUIRE(written.size() == 1);
    checkFile(written[0], "pose library");

    // Exported into the input's own folder, the input's .mtl is left as it is (the same file).
    test::writeText(frames + "/tube.mtl", "newmtl Lower part\nnewmtl Upper\n# edited by the artist\n");
    REQUIRE(test::runCli("reconstruct " + quoted(result) + " -o " + quoted(frames + "/posed.obj") + " --frame 3", &out) == 0);
    CHECK(test::readText(frames + "/tube.mtl") == "newmtl Lower part\nnewmtl Upper\n# edited by the artist\n");
    CHECK(lines(test::readText(frames + "/posed.obj"), kKept) == lines(input0, kKept));
}

TEST_CASE("cli surface: without vt, vn or materials the exports and the result file are what they were", "[cli][surface]") {
    test::TempDir dir;
    const std::string frames = dir.file("tube"), result = dir.file("r.h5");
    test::writeObjFrames(test::articulatedTube(6, kAround, kRings), frames);
    std::string out;
    REQUIRE(test::runCli("decompose " + quoted(frames) + " -o " + quoted(result) + " -K 3 --iterations 5 -q", &out) == 0);
    const Decomposition d = loadDecomposition(result);
    CHECK(d.surface.empty());
    REQUIRE(test::runCli("info " + quoted(result), &out) == 0);
    CHECK(out.find("surface ") == std::string::npos);
    const PoseModel model(d);
    REQUIRE(test::runCli("reconstruct " + quoted(result) + " -o " + quoted(dir.file("pose.obj")) + " --frame 2", &out) == 0);
    // The plain writer's bytes (io/obj_file.h), as before surfaces existed.
    writeObj(dir.file("plain.obj"), model.pose(d.solution.weights.row(2).transpose()), d.faces, "pose reconstructed by sparsedg");
    CHECK(test::readText(dir.file("pose.obj")) == test::readText(dir.file("plain.obj")));
    REQUIRE(test::runCli("export " + quoted(result) + " -o " + quoted(dir.file("animation")) + " --animation", &out) == 0);
    const std::string frame1 = test::readText(dir.file("animation/" + numberedObjName("frame", 1, 6)));
    CHECK(lines(frame1, {"vt", "vn", "usemtl", "mtllib"}).empty());
    CHECK(std::distance(fs::directory_iterator(dir.file("animation")), fs::directory_iterator()) == 6);  // no .mtl
}
