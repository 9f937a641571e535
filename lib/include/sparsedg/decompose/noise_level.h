#pragma once
// The noise level of the frames a decomposition was trained on (issue 31): the median vertex
// jitter and motion of the vertex noise floor (evaluation/noise_floor.h, vertexNoiseFloor) and
// whether that looks like a capture (looksLikeCapture). A plain record, kept with the
// decomposition and in its result file (group /noise_level), so that `sparsedg info` and Python
// can say whether the data was noisy, where the 1% locality measures count noise.
#include <cmath>
#include <string>

namespace sdg {

struct NoiseLevel {
    double medianNoise = NAN;   // median vertex jitter, input units
    double medianMotion = NAN;  // median vertex motion (RMS deviation from its mean), input units
    double medianRatio = NAN;   // median over vertices of jitter / motion
    bool noisy = false;         // looksLikeCapture: medianRatio above 1%

    // False for a result written before the level was kept, or trained on fewer than 3 frames.
    bool measured() const { return std::isfinite(medianRatio); }
};

// What the level says, in words: the figures and the verdict (`sparsedg info`), or brief, the verdict
// and the ratio (the studio's result line). Unmeasured levels say so.
std::string noiseLevelText(const NoiseLevel& level, bool brief = false);

}  // namespace sdg
