// `sparsedg info INPUT`'s noise floor lines (issue 31): how much the input jitters from frame to
// frame against how much it moves, and whether that looks like a capture.
#include <cstdio>

#include "commands.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/noise_floor.h"

namespace sdg::cli {

void printNoiseSummary(const MeshSequence& sequence) {
    if (sequence.frameCount() < 3) {
        std::printf("  noise floor   - (fewer than 3 frames)\n");
        return;
    }
    // What decompose would see with its defaults: normalised, each frame's rigid motion removed
    // when it moves (deformation gradients' global motion Auto).
    const DecompositionSettings settings;
    const PreparedSequence prepared = prepareSequence(sequence, settings);
    const NoiseFloor v = vertexNoiseFloor(prepared);
    const Eigen::RowVector3d low = sequence.frames[0].colwise().minCoeff(), high = sequence.frames[0].colwise().maxCoeff();
    const double diagonal = (high - low).norm();
    std::printf("  noise floor   vertices: jitter %.3g (median, input units; %.3f%% of the diagonal), motion %.3g\n"
                "                (medians; noise/motion %.3f); %.1f%% of the vertices move less than %g times their jitter\n",
                v.medianNoise, diagonal > 0 ? 100 * v.medianNoise / diagonal : 0.0, v.medianMotion, v.medianRatio,
                100 * v.noisyShare, kNoisyMotion);
    const NoiseFloor f = featureNoiseFloor(prepared, settings);
    std::printf("                deformation gradients: jitter %.3g, motion %.3g (medians; noise/motion %.3f);\n"
                "                %.1f%% of the triangles move less than %g times their jitter\n",
                f.medianNoise, f.medianMotion, f.medianRatio, 100 * f.noisyShare, kNoisyMotion);
    // The verdict reads the vertices: their jitter is what a capture adds, while the features'
    // also grow with coarse sampling in time and with small triangles.
    std::printf("                %s\n", looksLikeCapture(v)
                                          ? "noisy, as captures can be: vertex jitter above 1% of the motion, so the 1% locality\n"
                                            "                measures count noise; evaluate's sup_nf and mov_nf count above the noise floor"
                                          : "clean: vertex jitter below 1% of the motion");
}

}  // namespace sdg::cli
