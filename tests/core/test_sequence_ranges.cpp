// The sequences of a training set (core/sequence_ranges.h): starts, membership, subsets, consistency.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "sparsedg/core/sequence_ranges.h"

using namespace sdg;

namespace {

// Three sequences of 4, 3 and 5 frames: frames 0-3, 4-6, 7-11.
std::vector<SequenceRange> threeSequences() {
    return {{"walk", "walk/", 0, 4}, {"run", "run.fbx", 4, 3}, {"jump", "jump/", 7, 5}};
}

}  // namespace

TEST_CASE("one sequence: the whole set, starting at frame 0", "[sequence_ranges]") {
    const std::vector<SequenceRange> whole = sequenceRangesOrWhole({}, 9);
    REQUIRE(whole.size() == 1);
    CHECK(whole[0].firstFrame == 0);
    CHECK(whole[0].frameCount == 9);
    CHECK(rangeInconsistency(whole, 9).empty());
    CHECK(sequenceStarts({}) == std::vector<int>{0});
    CHECK(sequenceOfFrame({}, 5) == 0);
    CHECK(selectRanges({}, {0, 2}).empty());  // none stay none
    CHECK(rangeInconsistency({}, 9).empty());
}

TEST_CASE("several sequences: their starts, and the sequence of every frame", "[sequence_ranges]") {
    const std::vector<SequenceRange> r = threeSequences();
    CHECK(sequenceRangesOrWhole(r, 12).size() == 3);
    CHECK(sequenceStarts(r) == std::vector<int>{0, 4, 7});
    CHECK(rangeInconsistency(r, 12).empty());
    // Every frame belongs to the range whose [first, first + count) holds it.
    for (int f = 0; f < 12; ++f) {
        const int s = sequenceOfFrame(r, f);
        INFO("frame " << f);
        CHECK(f >= r[s].firstFrame);
        CHECK(f < r[s].firstFrame + r[s].frameCount);
    }
    CHECK(sequenceOfFrame(r, 3) == 0);
    CHECK(sequenceOfFrame(r, 4) == 1);
    CHECK(sequenceOfFrame(r, 11) == 2);
}

TEST_CASE("a subset's ranges count its frames per sequence, follow each other and drop empty ones", "[sequence_ranges]") {
    const std::vector<SequenceRange> r = threeSequences();
    const std::vector<int> frames = {0, 2, 3, 8, 9, 11};  // none of "run"
    const std::vector<SequenceRange> s = selectRanges(r, frames);
    REQUIRE(s.size() == 2);
    CHECK(s[0].name == "walk");
    CHECK(s[0].origin == "walk/");
    CHECK(s[0].firstFrame == 0);
    CHECK(s[0].frameCount == 3);
    CHECK(s[1].name == "jump");
    CHECK(s[1].origin == "jump/");
    CHECK(s[1].firstFrame == 3);
    CHECK(s[1].frameCount == 3);
    CHECK(rangeInconsistency(s, static_cast<int>(frames.size())).empty());
    // The subset's frame i is in the range of the set's frame frames[i].
    for (size_t i = 0; i < frames.size(); ++i)
        CHECK(s[sequenceOfFrame(s, static_cast<int>(i))].name == r[sequenceOfFrame(r, frames[i])].name);
}

TEST_CASE("inconsistent ranges: gaps, overlaps, empty sequences and a wrong total are named", "[sequence_ranges]") {
    std::vector<SequenceRange> r = threeSequences();
    CHECK_THAT(rangeInconsistency(r, 13), Catch::Contains("hold 12 frames, the set has 13"));
    r[1].firstFrame = 5;  // a gap after "walk"
    CHECK_THAT(rangeInconsistency(r, 12), Catch::Contains("sequence 1 (run) starts at frame 5, expected 4"));
    r = threeSequences();
    r[0].firstFrame = 1;
    CHECK_THAT(rangeInconsistency(r, 12), Catch::Contains("sequence 0 (walk) starts at frame 1, expected 0"));
    r = threeSequences();
    r[2].firstFrame = 6;  // overlaps "run"
    CHECK_THAT(rangeInconsistency(r, 12), Catch::Contains("sequence 2 (jump) starts at frame 6, expected 7"));
    r = {{"a", "a", 0, 0}, {"b", "b", 0, 3}};
    CHECK_THAT(rangeInconsistency(r, 3), Catch::Contains("sequence 0 (a) has 0 frames"));
}
