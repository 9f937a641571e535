// The marker measure on the held-out split (see the header).
#include "sparsedg/pipeline/held_out_markers.h"

#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

std::vector<int> spreadTestFrames(const std::vector<int>& test, int count) {
    const size_t T = test.size();
    if (count <= 0 || static_cast<size_t>(count) >= T) return test;
    std::vector<int> out;
    for (size_t i = 0; i < static_cast<size_t>(count); ++i) out.push_back(test[(2 * i + 1) * T / (2 * static_cast<size_t>(count))]);
    return out;
}

void validate(const HeldOutMarkers& m) {
    if (!m.counts.empty() && !m.vertices.empty()) throw ParameterError("give marker counts or marker vertices, not both");
    if (!m.enabled()) throw ParameterError("no markers: give marker counts or marker vertices");
    for (int n : m.counts)
        if (n < 1) throw ParameterError("a marker count must be at least 1, got " + std::to_string(n));
    if (m.frames < 0) throw ParameterError("the number of marker frames must be 0 (all test frames) or more");
    if (!(m.fit.falloff > 0)) throw ParameterError("the markers' falloff must be > 0 (the weights alone are measured too)");
}

std::vector<MarkerFit> measureHeldOutMarkers(const PoseModel& model, const MeshSequence& sequence,
                                             const std::vector<int>& test, const HeldOutMarkers& markers) {
    validate(markers);
    const std::vector<int> frames = spreadTestFrames(test, markers.frames);
    std::vector<Positions> unseen;
    for (int f : frames) unseen.push_back(sequence.frames.at(static_cast<size_t>(f)));
    const MarkerMeasure measure(model, unseen, frames, markers.fit);
    std::vector<MarkerFit> out;
    if (!markers.vertices.empty()) {
        out.push_back(measure.measure(markers.vertices));
        return out;
    }
    for (int n : markers.counts) out.push_back(measure.measure(farthestPointMarkers(measure.rest(), n)));
    return out;
}

std::vector<std::pair<std::string, double>> markerColumns(const MarkerFit& fit) {
    std::vector<std::pair<std::string, double>> out = {{"markers", static_cast<double>(fit.markers.size())},
                                                       {"marker_frames", static_cast<double>(fit.frames.size())}};
    const std::pair<const char*, const MarkerSummary*> poses[] = {
        {"rest", &fit.rest}, {"arap", &fit.arap}, {"weights", &fit.weights}, {"edit", &fit.edit}, {"fit", &fit.fit}, {"ik", &fit.ik},
        {"floor", &fit.floor}};
    for (const bool worst : {false, true})
        for (const auto& [name, summary] : poses) {
            const PoseError& e = worst ? summary->worst : summary->median;
            const std::string suffix = worst ? "_worst" : "";
            out.emplace_back(std::string(name) + "_rms" + suffix, e.rms);
            out.emplace_back(std::string(name) + "_vertex" + suffix, e.worst);
            out.emplace_back(std::string(name) + "_handle" + suffix, e.handle);
        }
    return out;
}

}  // namespace sdg
