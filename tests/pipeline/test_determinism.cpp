// Same input, same settings, same bits (issue 30, item 5): a decomposition, a handle fit (plain
// and local edit) and a held-out frame's fit give identical numbers run after run and with 1 or 2
// threads, and `sparsedg decompose --threads 1 / 2` write result files with identical datasets.
// Bit for bit, not within a tolerance: a last-bit difference in the objective can stop the solver
// one iteration apart, and the fits then land in different minima.
#include <catch2/catch.hpp>
#include <hdf5.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "sparsedg/core/thread_scope.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

const MeshSequence& example() {
    static const MeshSequence sequence = loadSequenceFolder(test::sourcePath("resources/example"));
    return sequence;
}

// The even frames (the odd ones are held out).
const MeshSequence& training() {
    static const MeshSequence sequence = [] {
        MeshSequence s;
        s.faces = example().faces;
        for (size_t f = 0; f < example().frames.size(); f += 2) {
            s.frames.push_back(example().frames[f]);
            s.frameNames.push_back(example().frameNames[f]);
        }
        return s;
    }();
    return sequence;
}

template <class A, class B>
bool sameBits(const A& a, const B& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

template <class A>
double maxDifference(const A& a, const A& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() ? (a - b).cwiseAbs().maxCoeff() : -1.0;
}

Decomposition decomposeWith(Method method, int threads) {
    DecompositionSettings s;
    s.method = method;
    s.solver.components = 8;
    s.solver.iterations = 15;  // enough for the traces to part (they did from the first iterations)
    s.threads = threads;
    return decompose(training(), s);
}

void checkSame(const Decomposition& a, const Decomposition& b) {
    INFO("objective traces: " << a.solution.objective.size() << " and " << b.solution.objective.size() << " iterations");
    CHECK(sameBits(a.solution.objective, b.solution.objective));
    INFO("weights differ by " << maxDifference(a.solution.weights, b.solution.weights));
    CHECK(sameBits(a.solution.weights, b.solution.weights));
    INFO("components differ by " << maxDifference(a.solution.components, b.solution.components));
    CHECK(sameBits(a.solution.components, b.solution.components));
    CHECK(sameBits(a.solution.penalties, b.solution.penalties));
    CHECK(a.solution.centres == b.solution.centres);
    CHECK(sameBits(a.reference, b.reference));
}

// Handles: six vertices of a held-out frame, laid into the reference placement by the model
// (PoseModel::pose of that frame's fitted weights) and moved a little, so that the fit has work.
VertexTargets handlesOf(const PoseModel& model, const Decomposition& d) {
    const FrameFit frame = fitFrame(model, example().frames[21], nullptr, wholeFrameFitOptions());
    const Positions pose = model.pose(frame.fit.weights);
    VertexTargets t;
    for (int v : {3, 120, 260, 400, 555, 700}) t.vertices.push_back(v % static_cast<int>(d.reference.rows()));
    t.positions.resize(static_cast<Eigen::Index>(t.vertices.size()), 3);
    for (size_t i = 0; i < t.vertices.size(); ++i)
        t.positions.row(static_cast<Eigen::Index>(i)) = pose.row(t.vertices[i]) + Eigen::RowVector3d(0.01, -0.005, 0.0);
    return t;
}

struct Fits {
    HandleFit handles, local, plate;
    FrameFit heldOut;
};

Fits fitsWith(const Decomposition& d, int threads) {
    const ThreadScope scope(threads);
    const PoseModel model(d);
    Fits out;
    const VertexTargets targets = handlesOf(model, d);
    WeightFit fit(model);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(d.componentCount());
    out.handles = fitHandles(model, fit, targets, zero, handleFitOptions());
    out.local = fitHandlesLocally(model, targets, 0.2, MeshIkOptions{});
    out.plate = fitHandlesThinPlate(model, targets);  // fit --handles' default
    out.heldOut = fitFrame(model, example().frames[13], nullptr, wholeFrameFitOptions());
    return out;
}

void checkSame(const Fits& a, const Fits& b) {
    INFO("handle fit weights differ by " << maxDifference(a.handles.fit.weights, b.handles.fit.weights));
    CHECK(sameBits(a.handles.fit.weights, b.handles.fit.weights));
    CHECK(sameBits(a.handles.pose, b.handles.pose));
    CHECK(a.handles.fit.iterations == b.handles.fit.iterations);
    INFO("local edit poses differ by " << maxDifference(a.local.pose, b.local.pose));
    CHECK(sameBits(a.local.pose, b.local.pose));
    INFO("default handle fit poses differ by " << maxDifference(a.plate.pose, b.plate.pose));
    CHECK(sameBits(a.plate.fit.weights, b.plate.fit.weights));
    CHECK(sameBits(a.plate.pose, b.plate.pose));
    INFO("held-out weights differ by " << maxDifference(a.heldOut.fit.weights, b.heldOut.fit.weights));
    CHECK(sameBits(a.heldOut.fit.weights, b.heldOut.fit.weights));
    CHECK(sameBits(a.heldOut.pose, b.heldOut.pose));
    CHECK(a.heldOut.erms == b.heldOut.erms);
}

// Every dataset of an HDF5 file: path -> its raw bytes (numeric and fixed-length string types;
// the object headers' modification times are not datasets and are left out).
std::map<std::string, std::vector<unsigned char>> datasetsOf(const std::string& path) {
    std::map<std::string, std::vector<unsigned char>> out;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    struct Visit {
        static herr_t link(hid_t group, const char* name, const H5L_info_t*, void* data) {
            auto& datasets = *static_cast<std::map<std::string, std::vector<unsigned char>>*>(data);
            const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
            if (object < 0) return -1;
            if (H5Iget_type(object) == H5I_DATASET) {
                const hid_t type = H5Dget_type(object), space = H5Dget_space(object);
                std::vector<unsigned char>& bytes = datasets[name];
                if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) {
                    bytes.assign({'v', 'l', 's'});  // variable-length strings: present (the settings are text)
                } else {
                    const hssize_t points = H5Sget_simple_extent_npoints(space);
                    bytes.resize(static_cast<size_t>(points) * H5Tget_size(type));
                    if (!bytes.empty() && H5Dread(object, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) return -1;
                }
                H5Sclose(space);
                H5Tclose(type);
            }
            H5Oclose(object);
            return 0;
        }
    };
    const herr_t status = H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, &Visit::link, &out);
    H5Fclose(file);
    REQUIRE(status >= 0);
    return out;
}

}  // namespace

TEST_CASE("a decomposition has the same bits run after run and with 1 or 2 threads", "[determinism]") {
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO(methodName(method));
        const Decomposition one = decomposeWith(method, 1);
        const Decomposition two = decomposeWith(method, 2);
        const Decomposition again = decomposeWith(method, 2);
        REQUIRE(one.solution.objective.size() > 2);
        checkSame(one, two);
        checkSame(two, again);
    }
}

TEST_CASE("handle fits and a held-out frame's fit have the same bits with 1 or 2 threads", "[determinism]") {
    const Decomposition d = decomposeWith(Method::DeformationGradient, 0);
    const Fits one = fitsWith(d, 1);
    const Fits two = fitsWith(d, 2);
    const Fits again = fitsWith(d, 2);
    REQUIRE(one.handles.fit.iterations > 0);
    REQUIRE(one.heldOut.fit.iterations > 0);
    checkSame(one, two);
    checkSame(two, again);
}

TEST_CASE("sparsedg decompose --threads 1 and 2 write the same datasets", "[determinism][cli]") {
    test::TempDir dir;
    const std::string input = test::sourcePath("resources/example");
    std::string output;
    for (const char* threads : {"1", "2"}) {
        const std::string file = dir.file(std::string("t") + threads + ".h5");
        INFO(output);
        REQUIRE(test::runCli("decompose '" + input + "' -K 8 -o '" + file + "' --threads " + threads, &output) == 0);
    }
    const auto one = datasetsOf(dir.file("t1.h5")), two = datasetsOf(dir.file("t2.h5"));
    REQUIRE(one.count("weights") == 1);
    REQUIRE(one.count("objective") == 1);
    CHECK(one.size() == two.size());
    for (const auto& [name, bytes] : one) {
        INFO(name);
        REQUIRE(two.count(name) == 1);
        CHECK(bytes == two.at(name));
    }
}
