#pragma once
// The sequences of a training set (SequenceRange in core/mesh.h): where each starts, which one a
// frame belongs to, and what is left of them in a subset of the frames.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// `ranges`, or one unnamed range of all `frameCount` frames when there are none (one sequence).
std::vector<SequenceRange> sequenceRangesOrWhole(const std::vector<SequenceRange>& ranges, int frameCount);
// The first frame of every sequence ({0} for one sequence).
std::vector<int> sequenceStarts(const std::vector<SequenceRange>& ranges);
// Index of the range that holds `frame` (0 when there are none).
int sequenceOfFrame(const std::vector<SequenceRange>& ranges, int frame);
// The ranges of the subset `frames` (ascending indices of the set): each range keeps its name
// and origin, counts the frames of the subset within it, and is dropped when none is left.
std::vector<SequenceRange> selectRanges(const std::vector<SequenceRange>& ranges, const std::vector<int>& frames);
// What is wrong with `ranges` for a set of `frameCount` frames: empty if they follow each other
// from frame 0 without gaps, each with at least one frame, and cover every frame (or are none).
std::string rangeInconsistency(const std::vector<SequenceRange>& ranges, int frameCount);

}  // namespace sdg
