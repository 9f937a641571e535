#include "marker_table.h"

#include <cmath>
#include <cstdio>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/io/marker_file.h"

namespace sdg::cli {

namespace {

struct Column {
    const char* name;
    MarkerSummary MarkerFit::*summary;
};
// In the order the table shows them: no data, the components from markers, every vertex given.
const Column kColumns[] = {{"rest", &MarkerFit::rest},
                           {"arap", &MarkerFit::arap},
                           {"weights", &MarkerFit::weights},
                           {"edit", &MarkerFit::edit},
                           {"fit", &MarkerFit::fit},
                           {"ik", &MarkerFit::ik},
                           {"floor", &MarkerFit::floor}};

std::string percent(double share) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", 100 * share);
    return buf;
}

}  // namespace

std::set<std::string> markerOptionNames() { return {"--markers", "--marker-file", "--marker-falloff", "--marker-frames"}; }

const char* markerOptionsHelp() {
    return "  --markers LIST           also pose test frames from N markers, for each N of the list (e.g.\n"
           "                           4,12): farthest-point samples over the rest mesh from vertex 0\n"
           "                           (Euclidean), given where the frame has them after its best rigid\n"
           "                           fit onto frame 0 (the reference placement of `fit --handles`).\n"
           "                           Under each row, per N, the median and worst over the frames of the\n"
           "                           rms vertex error after the pose's best rigid fit onto the frame, its\n"
           "                           worst vertex and the worst marker's distance, in % of the rest\n"
           "                           diagonal, for: rest (the rest pose), arap (as-rigid-as-possible from\n"
           "                           the rest, the markers as handles, 50 iterations: no data), weights\n"
           "                           (`fit --handles --falloff 0`), edit (mesh IK's weights, then the local edit of\n"
           "                           --marker-falloff: `fit --handles --falloff R`), fit (`fit --handles`:\n"
           "                           mesh IK's weights, a thin plate over the surface), ik (mesh IK's own\n"
           "                           pose) and floor (`fit --target`: every vertex given)\n"
           "  --marker-file FILE       the markers' vertices instead: one 0-based vertex per line (a\n"
           "                           handles file works too: its coordinates are not used)\n"
           "  --marker-falloff R       the edit column's falloff (default 0.2)\n"
           "  --marker-frames N        test frames posed, spread evenly (default 10; 0: all)\n"
           "                           The CSV gets columns markers, marker_frames and, for each of rest,\n"
           "                           arap, weights, edit, fit, ik, floor, NAME_rms, NAME_vertex, NAME_handle (medians)\n"
           "                           and the same with _worst (shares of the diagonal), in rows of their\n"
           "                           own after the row they belong to (the other columns empty)\n";
}

HeldOutMarkers parseMarkerOptions(const Arguments& args) {
    HeldOutMarkers m;
    const bool counts = args.has("--markers"), file = args.has("--marker-file");
    if (counts && file) throw ParameterError("give --markers N or --marker-file FILE, not both");
    if (!counts && !file) {
        for (const std::string& o : markerOptionNames())
            if (args.has(o)) throw ParameterError(o + " goes with --markers or --marker-file");
        return m;
    }
    if (counts) {
        m.counts = args.integers("--markers", {});
        if (m.counts.empty()) throw ParameterError("--markers expects a list of marker counts, e.g. 4,12");
        for (int n : m.counts)
            if (n < 1) throw ParameterError("--markers: a marker count must be at least 1, got " + std::to_string(n));
    }
    m.fit.falloff = args.number("--marker-falloff", kDragFalloff);
    if (!(m.fit.falloff > 0) || !std::isfinite(m.fit.falloff))
        throw ParameterError("--marker-falloff must be finite and > 0 (the weights column is the falloff 0)");
    m.frames = args.integer("--marker-frames", m.frames);
    if (m.frames < 0) throw ParameterError("--marker-frames must be 0 (all test frames) or more");
    return m;
}

void readMarkerVertices(const Arguments& args, int vertexCount, HeldOutMarkers& markers) {
    if (!args.has("--marker-file")) return;
    markers.vertices = readMarkerFile(args.text("--marker-file"), vertexCount);
}

std::string markerLegend(const HeldOutMarkers& markers) {
    char falloff[32];
    std::snprintf(falloff, sizeof falloff, "%g", markers.fit.falloff);
    std::string text = "then per marker set (" +
                       std::string(markers.vertices.empty() ? "farthest-point samples" : "the marker file's vertices") +
                       ", test frames laid rigidly onto frame 0): median (worst) over the frames, % of the rest diagonal,\n"
                       "  of the rms vertex error after the best rigid fit for rest, arap, weights (falloff 0), edit (falloff " +
                       falloff + "), fit (fit --handles: mesh IK's weights, a thin plate over the surface),\n"
                       "  ik (mesh IK's own pose) and floor (every vertex given);\n"
                       "  then the medians of the worst vertex and of the worst marker's distance\n";
    return text;
}

std::string markerLines(const EvaluationRow& row) {
    std::string out;
    char buf[160];
    for (const MarkerFit& f : row.markers) {
        std::snprintf(buf, sizeof buf, "  markers %3zu, %zu frames: rms", f.markers.size(), f.frames.size());
        out += buf;
        for (const Column& c : kColumns) {
            const MarkerSummary& s = f.*(c.summary);
            out += std::string(" ") + c.name + " " + percent(s.median.rms) + " (" + percent(s.worst.rms) + ")";
        }
        out += "\n      worst vertex";
        for (const Column& c : kColumns) out += std::string(" ") + c.name + " " + percent((f.*(c.summary)).median.worst);
        out += "; marker";
        for (const Column& c : kColumns)
            if (std::string(c.name) != "rest") out += std::string(" ") + c.name + " " + percent((f.*(c.summary)).median.handle);
        out += "\n";
    }
    return out;
}

std::string markerCsvHeader() {
    std::string h;
    for (const auto& [name, value] : markerColumns(MarkerFit{})) h += "," + name;
    return h;
}

std::string markerCsvBlanks() { return std::string(markerColumns(MarkerFit{}).size(), ','); }

std::string markerCsvRows(const EvaluationRow& row, int blanks) {
    std::string out;
    char buf[64];
    for (const MarkerFit& f : row.markers) {
        out += std::string(methodName(row.method)) + "," + std::to_string(row.components) + std::string(static_cast<size_t>(blanks), ',');
        for (const auto& [name, value] : markerColumns(f)) {
            std::snprintf(buf, sizeof buf, ",%.10g", value);
            out += buf;
        }
        out += "\n";
    }
    return out;
}

}  // namespace sdg::cli
