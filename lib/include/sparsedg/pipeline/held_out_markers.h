#pragma once
// Posing held-out frames from markers (`sparsedg evaluate --markers`): the marker measure
// (evaluation/marker_fit.h) on the test frames of the held-out split, for each training
// decomposition, with farthest-point markers of several counts or the vertices of a marker file.
#include <string>
#include <utility>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/evaluation/marker_fit.h"

namespace sdg {

class PoseModel;

struct HeldOutMarkers {
    std::vector<int> counts;    // farthest-point markers of each count (evaluation/marker_fit.h)
    std::vector<int> vertices;  // or these vertices (a marker file); counts must then be empty
    // Test frames measured: this many spread evenly over the test frames (0: all of them).
    int frames = 10;
    MarkerFitSettings fit;
    bool enabled() const { return !counts.empty() || !vertices.empty(); }
};

// `count` of the ascending `test` frames, evenly spread: test[floor((i + 1/2) T / count)] for
// i = 0 .. count - 1 (all of them when count is 0 or at least T).
std::vector<int> spreadTestFrames(const std::vector<int>& test, int count);

// Throws ParameterError for both or neither of counts and vertices, a count below 1 or a
// negative frame count (checked before anything is decomposed).
void validate(const HeldOutMarkers& markers);

// One MarkerFit per marker set (each count in order, or the vertices), on the spread test
// frames of `sequence` (input units): what EvaluationRow::markers holds.
std::vector<MarkerFit> measureHeldOutMarkers(const PoseModel& model, const MeshSequence& sequence,
                                             const std::vector<int>& test, const HeldOutMarkers& markers);

// A marker fit's named values, in the order of evaluate's CSV columns: markers (the count),
// marker_frames, then for the medians and then the worsts (suffix _worst) of rest, arap,
// weights, fit (the local edit) and floor: NAME_rms, NAME_vertex (the worst vertex), NAME_handle
// (the worst marker), shares of the diagonal. The Python module's dicts use the same names.
std::vector<std::pair<std::string, double>> markerColumns(const MarkerFit& fit);

}  // namespace sdg
