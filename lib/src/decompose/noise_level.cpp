// The noise level's words, one text for `sparsedg info` and the studio's result line.
#include "sparsedg/decompose/noise_level.h"

#include <cstdio>

namespace sdg {

std::string noiseLevelText(const NoiseLevel& level, bool brief) {
    if (!level.measured()) return brief ? "noise level not measured" : "not measured (a result written before it was kept)";
    char buf[256];
    const char* verdict = level.noisy ? "noisy, as captures can be; the 1% locality measures count noise" : "clean";
    if (brief)
        std::snprintf(buf, sizeof buf, "training frames %s (noise/motion %.3f)", level.noisy ? "noisy as captures can be" : "clean",
                      level.medianRatio);
    else
        std::snprintf(buf, sizeof buf, "training frames' vertex jitter %.3g, motion %.3g (medians, input units; noise/motion %.3f): %s",
                      level.medianNoise, level.medianMotion, level.medianRatio, verdict);
    return buf;
}

}  // namespace sdg
