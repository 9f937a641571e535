// The sequences of a training set, core/sequence_ranges.h.
#include "sparsedg/core/sequence_ranges.h"

namespace sdg {

std::vector<SequenceRange> sequenceRangesOrWhole(const std::vector<SequenceRange>& ranges, int frameCount) {
    if (!ranges.empty()) return ranges;
    SequenceRange whole;
    whole.frameCount = frameCount;
    return {whole};
}

std::vector<int> sequenceStarts(const std::vector<SequenceRange>& ranges) {
    std::vector<int> starts;
    for (const SequenceRange& r : ranges) starts.push_back(r.firstFrame);
    if (starts.empty()) starts.push_back(0);
    return starts;
}

int sequenceOfFrame(const std::vector<SequenceRange>& ranges, int frame) {
    for (size_t s = 0; s < ranges.size(); ++s)
        if (frame >= ranges[s].firstFrame && frame < ranges[s].firstFrame + ranges[s].frameCount) return static_cast<int>(s);
    return 0;
}

std::vector<SequenceRange> selectRanges(const std::vector<SequenceRange>& ranges, const std::vector<int>& frames) {
    std::vector<SequenceRange> selected;
    int first = 0;
    for (const SequenceRange& r : ranges) {
        SequenceRange kept = r;
        kept.firstFrame = first;
        kept.frameCount = 0;
        for (int f : frames)
            if (f >= r.firstFrame && f < r.firstFrame + r.frameCount) ++kept.frameCount;
        if (kept.frameCount == 0) continue;
        first += kept.frameCount;
        selected.push_back(kept);
    }
    return selected;
}

std::string rangeInconsistency(const std::vector<SequenceRange>& ranges, int frameCount) {
    int next = 0;
    for (size_t s = 0; s < ranges.size(); ++s) {
        const SequenceRange& r = ranges[s];
        const std::string which = "sequence " + std::to_string(s) + " (" + r.name + ")";
        if (r.firstFrame != next)
            return which + " starts at frame " + std::to_string(r.firstFrame) + ", expected " + std::to_string(next);
        if (r.frameCount < 1) return which + " has " + std::to_string(r.frameCount) + " frames";
        next += r.frameCount;
    }
    if (!ranges.empty() && next != frameCount)
        return "the sequences hold " + std::to_string(next) + " frames, the set has " + std::to_string(frameCount);
    return {};
}

}  // namespace sdg
