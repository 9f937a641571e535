// Exporting a pose library: one OBJ per pose with the edited pose's rule (PoseModel::pose), file
// names that are safe and unique whatever the pose names are.
#include <catch2/catch.hpp>

#include <filesystem>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/io/polygon_mesh.h"
#include "sparsedg/io/pose_library_export.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

TEST_CASE("pose file names are safe, readable and unique", "[poses][export]") {
    PoseLibrary library(1);
    const Eigen::VectorXd w = Eigen::VectorXd::Zero(1);
    for (const char* name : {"smile", "a/b", "a_b", "A_B", "..", "*?", "Lächeln", " wide open. ", "smile-2", "Smile"})
        library.add(name, w);
    const std::vector<std::string> names = poseFileNames(library);
    const std::vector<std::string> expected = {"smile.obj", "a_b.obj",     "a_b-2.obj",    "A_B-3.obj",   "pose.obj",
                                               "pose-2.obj", "Lächeln.obj", "wide open.obj", "smile-2.obj", "Smile-3.obj"};
    CHECK(names == expected);
}

TEST_CASE("every saved pose is exported as the pose its weights give", "[poses][export]") {
    const MeshSequence sequence = loadSequenceFolder(test::sourcePath("resources/example"));
    DecompositionSettings s;
    s.solver.components = 3;
    s.solver.iterations = 2;
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        s.method = method;
        const Decomposition d = decompose(sequence, s);
        const PoseModel model(d);
        PoseLibrary library(3);
        library.add("frame 5", d.solution.weights.row(5).transpose());
        library.add("mixed/odd", Eigen::Vector3d(0.7, -0.3, 1.2));
        test::TempDir dir;
        const std::string folder = dir.file("poses");
        const std::vector<std::string> written = exportPoseLibrary(folder, model, library);
        REQUIRE(written.size() == 2);
        CHECK(fs::path(written[1]).filename() == "mixed_odd.obj");
        for (int p = 0; p < 2; ++p) {
            const PolygonMesh mesh = readMeshFile(written[static_cast<size_t>(p)]);
            const Positions expected = PoseModel(d).pose(library.at(p).weights);
            REQUIRE(mesh.vertices.rows() == expected.rows());
            // Full precision; the exporting model's incremental path agrees with a fresh one to ~1e-15.
            const double size = (expected.colwise().maxCoeff() - expected.colwise().minCoeff()).norm();
            CHECK((mesh.vertices - expected).cwiseAbs().maxCoeff() < 1e-12 * size);
            CHECK(static_cast<Eigen::Index>(mesh.polygons.size()) == d.faces.rows());
        }
        // Two different poses give two different meshes.
        CHECK(readMeshFile(written[0]).vertices != readMeshFile(written[1]).vertices);
        // Nothing else in the folder (no temporary siblings).
        int entries = 0;
        for (const auto& e : fs::directory_iterator(folder)) entries += e.is_regular_file() ? 1 : 0;
        CHECK(entries == 2);

        PoseLibrary wrongK(2);
        wrongK.add("p", Eigen::Vector2d::Zero());
        CHECK_THROWS_AS(exportPoseLibrary(folder, model, wrongK), ParameterError);
    }
}
