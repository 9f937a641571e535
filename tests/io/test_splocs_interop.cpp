// Moving over from the reference SPLOCS tool and back: its animation file in, its components
// file out, compared with what the tool itself wrote for the same input (K = 10).
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <string>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"
#include "../support.h"

using namespace sdg;

namespace {

// An N x 3 float64 dataset of an HDF5 file.
Positions readPositions(const std::string& path, const std::string& name) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    REQUIRE(ds >= 0);
    const hid_t space = H5Dget_space(ds);
    hsize_t dims[2] = {0, 0};
    REQUIRE(H5Sget_simple_extent_ndims(space) == 2);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    REQUIRE(dims[1] == 3);
    Positions p(static_cast<Eigen::Index>(dims[0]), 3);
    REQUIRE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) >= 0);
    H5Sclose(space);
    H5Dclose(ds);
    H5Fclose(file);
    return p;
}

}  // namespace

TEST_CASE("the reference tool's files: animation in, components out, as the tool wrote them", "[interop]") {
    const std::string tool = test::dataPath("splocs-cyl5k/reference-tool-files/");
    const MeshSequence seq = loadSplocsAnimation(tool + "animation_input.h5");
    DecompositionSettings s;
    s.setPaperMode();
    s.solver.compat = true;
    s.method = Method::Vertex;
    s.solver.components = 10;
    const Decomposition d = decompose(seq, s);

    test::TempDir dir;
    const std::string ours = dir.file("components_K10.h5");
    saveSplocsComponents(ours, d);
    const std::string theirs = tool + "components_K10.h5";
    const Positions restOurs = readPositions(ours, "default"), restTheirs = readPositions(theirs, "default");
    CHECK((restOurs - restTheirs).cwiseAbs().maxCoeff() < 1e-6);
    double worst = 0;
    for (int k = 0; k < 10; ++k) {
        char name[16];
        std::snprintf(name, sizeof name, "comp%03d", k);
        const Positions a = readPositions(ours, name), b = readPositions(theirs, name);
        const double scale = (b - restTheirs).cwiseAbs().maxCoeff();
        const double error = (a - b).cwiseAbs().maxCoeff() / scale;
        INFO(name << ": max |comp - comp_ref| / max |comp_ref - default| = " << error);
        CHECK(error < 1e-5);
        worst = std::max(worst, error);
    }
    std::printf("reference tool components K=10: worst max|comp - comp_ref| / max|comp_ref - default| = %.3g\n", worst);
}
