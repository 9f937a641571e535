// The one frame-reproduction rule (pose/frame_reproduction.h), shared by PoseModel::frame, the
// studio and every animation export.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "sparsedg/io/animation_export.h"
#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/frame_reproduction.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

const MeshSequence& example() {
    static const MeshSequence s = loadSequenceFolder(test::sourcePath("resources/example"));
    return s;
}

Decomposition decomposeExample(bool align, Toggle globalMotion) {
    DecompositionSettings s;
    s.solver.components = 10;
    s.solver.iterations = 5;
    s.solver.tolerance = 0;
    s.align = align;
    s.globalMotion = globalMotion;
    return decompose(example(), s);
}

// Root mean square vertex distance (input units) over all frames.
double rms(const std::vector<Positions>& a, const std::vector<Positions>& b) {
    double sum = 0;
    size_t count = 0;
    for (size_t f = 0; f < a.size(); ++f) {
        sum += (a[f] - b[f]).rowwise().squaredNorm().sum();
        count += static_cast<size_t>(a[f].rows());
    }
    return std::sqrt(sum / static_cast<double>(count));
}

// The studio's way: with the sequence at hand (result_bundle.cpp).
std::vector<Positions> withSequence(const Decomposition& d) {
    const PreparedSequence prepared = prepareSequence(example(), d.settings);
    const PoseModel model(d);
    std::vector<Positions> frames;
    for (int f = 0; f < d.frameCount(); ++f)
        frames.push_back(frameToInput(d, f, reproduceFrameNormalised(model, f, &prepared.frames[static_cast<size_t>(f)])));
    return frames;
}

std::string bytesOfFolder(const std::string& folder) {
    std::string all;
    for (const std::string& file : listFrameFiles(folder)) all += fs::path(file).filename().string() + "\n" + test::readText(file);
    return all;
}

}  // namespace

TEST_CASE("frames with stored motions follow the input placement, with or without the sequence, bit for bit", "[frame_reproduction][slow]") {
    struct Case {
        const char* name;
        bool align;
        Toggle globalMotion;
    };
    for (const Case& c : {Case{"--align, global motion off", true, Toggle::Off}, Case{"global motion on", false, Toggle::On}}) {
        DYNAMIC_SECTION(c.name) {
            const Decomposition d = decomposeExample(c.align, c.globalMotion);
            REQUIRE(hasFrameMotions(d));
            REQUIRE(d.globalMotionApplied == (c.globalMotion == Toggle::On));
            const PoseModel model(d);
            const std::vector<Positions> frames = reproduceFrames(model);
            const std::vector<Positions> studio = withSequence(d);
            const PoseModel other(d);
            for (int f = 0; f < d.frameCount(); ++f) {
                CHECK(frames[static_cast<size_t>(f)] == studio[static_cast<size_t>(f)]);
                CHECK(reproduceFrame(other, f) == frames[static_cast<size_t>(f)]);
            }
            // In the input placement: close to the input frames, unlike the aligned placement.
            std::vector<Positions> aligned;
            for (int f = 0; f < d.frameCount(); ++f)
                aligned.push_back(d.normalization.toInput(model.poseNormalised(d.solution.weights.row(f).transpose(), &d.reference)));
            const double followed = rms(frames, example().frames), left = rms(aligned, example().frames);
            INFO("RMS to the input frames: " << followed << " reproduced, " << left << " in the aligned placement");
            CHECK(followed < 0.2 * left);

            // The CLI's export (no sequence) and the studio's (its bundle's frames) write the same bytes.
            test::TempDir dir;
            exportAnimation(dir.file("cli"), model);
            exportAnimation(dir.file("studio"), d.faces, d.surface, studio);
            REQUIRE(listFrameFiles(dir.file("cli")).size() == 40);
            CHECK(bytesOfFolder(dir.file("cli")) == bytesOfFolder(dir.file("studio")));
        }
    }
}

TEST_CASE("without motions a frame is placed at the centroid of the frame it reproduces when the sequence is known", "[frame_reproduction]") {
    const Decomposition d = decomposeExample(false, Toggle::Off);
    REQUIRE_FALSE(hasFrameMotions(d));
    const std::vector<Positions> studio = withSequence(d);
    const PoseModel model(d);
    const double diagonal = (example().frames[0].colwise().maxCoeff() - example().frames[0].colwise().minCoeff()).norm();
    for (int f = 0; f < d.frameCount(); f += 7) {
        const Eigen::RowVector3d offset = studio[static_cast<size_t>(f)].colwise().mean() - example().frames[static_cast<size_t>(f)].colwise().mean();
        CHECK(offset.norm() < 1e-9 * diagonal);
        // Without the sequence: the reference's centroid (deformation gradients carry no translation).
        const Eigen::RowVector3d atReference = reproduceFrame(model, f).colwise().mean() - example().frames[0].colwise().mean();
        CHECK(atReference.norm() < 1e-9 * diagonal);
    }
    CHECK_THROWS_AS(reproduceFrame(model, d.frameCount()), ParameterError);
}
