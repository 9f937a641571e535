#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "commands.h"
#include "marker_table.h"
#include "sparsedg/fit/local_editor.h"
#include "progress_printer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/pipeline/held_out_evaluation.h"
#include "sparsedg/pipeline/lambda_choice.h"
#include "sparsedg/io/atomic_file.h"
#include "sparsedg/io/training_set.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg::cli {

namespace {

// A CSV field as RFC 4180 writes it: in double quotes, inner quotes doubled, when it holds a
// comma, a quote or a line break (a sequence named after its folder may).
std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + '"';
}

const char* kHelp =
    "usage: sparsedg evaluate INPUT [INPUT...] [options]\n"
    "\n"
    "The paper's held-out experiment (section 4.4): trains on frames 0, n, 2n, ..., fits the other\n"
    "frames by least squares and reports, per method and K, E_rms (x1000, normalised units), KG,\n"
    "STED (with STED_s and STED_t), the mean support (share of mesh elements a component touches),\n"
    "the decomposition time and the lambda used (with --lambda auto: the one chosen, and how).\n"
    "Alignment and normalisation are computed on the whole sequence.\n"
    "Several inputs with one connectivity are one set (as in decompose): every n-th frame of each\n"
    "sequence trains, counted from its first frame; each sequence's errors follow the row, STED_t\n"
    "within it (its first frame's diameter, its own window); the row's STED_s and STED_t are the\n"
    "frame-weighted means, its E_rms and KG are over all test frames.\n"
    "Locality of the training decomposition: support_1pct, the mean share of elements at >= 1% of\n"
    "a component's peak; moving, the mean share of vertices that a component alone at weight 1\n"
    "(the studio's edited pose) moves by more than 1% of the rest mesh's diagonal, over the live\n"
    "components; dead, the components that move no vertex that far.\n"
    "The same two above the data's noise floor (sup_nf, mov_nf; CSV support_1pct_above_noise and\n"
    "moving_share_above_noise): an element counts where the component is at least its noise floor as\n"
    "well, a vertex where it moves farther than its own jitter as well (the robust frame-to-frame\n"
    "jitter of every frame, evaluation/noise_floor.h); equal to the 1% figures on clean data, lower\n"
    "where a broad component is within the data's noise.\n"
    "\n"
    "  --train-every N          n (default 10)\n"
    "  -K, --components LIST    component counts (default 5,10,20,50)\n"
    "  --method LIST            dg, vertex or both (default dg,vertex)\n"
    "  --fit vertex|features    how a held-out frame's weights are fitted: least squares in the\n"
    "                           solver's feature space (the paper's; the default with --paper), or\n"
    "                           that fit refined in vertex space, where the errors are measured\n"
    "                           (default: vertex)\n"
    "  --fit-pull P             the vertex fit's pull towards the feature-space weights w_f: it\n"
    "                           minimises |x(w) - frame|^2 + P (tr(J^T J) / K) |w - w_f|^2, J the\n"
    "                           Jacobian of the centred positions at w_f, so P is a share of the\n"
    "                           data term's mean curvature per weight, the same for any vertex\n"
    "                           count, unit, component scale and K (0: no pull; default 0)\n"
    "  --drags N                also measure N one-vertex drags of each training decomposition's\n"
    "                           rest pose (seeded: random vertices and directions, 5% of the\n"
    "                           diagonal, fitted as `fit --handles` fits, the settled pose): the\n"
    "                           medians of far_def, the share of edges farther than 0.3 diagonal\n"
    "                           from the handle whose length changes by > 1% or dihedral angle by\n"
    "                           > 2 degrees; far_mov, the share of vertices that far moving > 1% of\n"
    "                           the diagonal (a limb carried along counts here, not in far_def);\n"
    "                           h_err, the handle's distance to its target (% of the diagonal);\n"
    "                           w_chg, the weights that changed by > 0.05 (default 0: none)\n"
    "  --drag-seed S            the drags' random seed (default 1)\n"
    "  --drag-stillness S       the drags' stillness weight (fit --stillness; default 10)\n"
    "  --drag-falloff R|auto    how far the drags reach (fit --falloff): R a share of the diagonal\n"
    "                           (default 0.2), auto each dragged vertex's reach in the data (as far\n"
    "                           as what the components that move it move; 0.2 where none does), 0\n"
    "                           the weights alone; each drag's vertex and reach are printed after its row\n"
    "  --csv FILE               also write the table as CSV (written atomically); with --drags the\n"
    "                           columns drag_far_deformed, drag_far_moved, drag_handle_error (share\n"
    "                           of the diagonal), drag_weights_changed and drag_by_components (the\n"
    "                           share of the handle's way the components made) follow 'lambda'\n"
    "  --noise-report           after each row, the noise floors and, per component, where its\n"
    "                           support_1pct lies: below the noise floor, on slivers (quality < 0.3),\n"
    "                           on elements the data barely moves (still), on elements that move\n"
    "  --sted-report            after each row, where STED_s comes from: on the training frames as their\n"
    "                           own weights reproduce them (and their E_rms), per test frame, per\n"
    "                           component (the mean STED_s per vertex on the vertices it alone moves\n"
    "                           by 1% of the diagonal, the share of the total there) and by how many\n"
    "                           components move a vertex\n"
    "  --rigidity-report        after each row, per component, how much of its motion at weight 1\n"
    "                           (the moving share's pose) is rigid: the share of the triangles it\n"
    "                           moves within 5%% of rigid (stretch |s - 1|), the share of its moving\n"
    "                           vertices' squared displacement one rigid motion per near-rigid part\n"
    "                           explains and one rigid motion of all of them explains, the vertices\n"
    "                           still moving beyond that one; its core (the fewest elements that\n"
    "                           carry 90%% of its squared features) and its moving share cut to it\n"
    "  --support-above-noise    experiment (issue 31): set each component to zero on the elements\n"
    "                           where it is below the data's noise floor before the held-out fit\n"
    "  -q, --quiet              no progress output\n";

// The noise floors of a row's data and where each component's support_1pct lies.
void printNoiseReport(const EvaluationRow& r) {
    const NoiseFloor& f = r.featureNoise;
    const NoiseFloor& v = r.vertexNoise;
    std::printf("  noise floor: features median %.4g (motion %.4g, noise/motion %.3f, %.1f%% of elements move < %g floors); "
                "vertices median %.4g input units (motion %.4g, noise/motion %.3f, %.1f%%)%s\n",
                f.medianNoise, f.medianMotion, f.medianRatio, 100 * f.noisyShare, kNoisyMotion, v.medianNoise, v.medianMotion,
                v.medianRatio, 100 * v.noisyShare, looksLikeCapture(v) ? ": noisy, as captures can be" : "");
    const NoiseLocality& n = r.aboveNoise;
    std::printf("  %4s %8s %8s %8s %8s %8s %8s   support_1pct of each component: share below noise, on slivers, still, moving\n",
                "k", "sup_nf", "mov_nf", "below", "sliver", "still", "moving");
    for (size_t k = 0; k < n.support1pct.size(); ++k)
        std::printf("  %4zu %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%%\n", k, 100 * n.support1pct[k], 100 * n.movingShare[k],
                    100 * n.belowNoise[k], 100 * n.onSlivers[k], 100 * n.onStill[k], 100 * n.onMoving[k]);
    std::printf("  %4s %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%%\n", "mean", 100 * n.meanSupport1pct, 100 * n.meanMovingShare,
                100 * n.meanBelowNoise, 100 * n.meanOnSlivers, 100 * n.meanOnStill, 100 * n.meanOnMoving);
}

void printBreakdownLine(const char* name, const std::vector<int>& frames, const StedBreakdown& b) {
    std::printf("  STED_s per %s frame:", name);
    for (size_t i = 0; i < b.perFrame.size(); ++i)
        std::printf("%s %d:%.4f", i % 8 == 0 ? "\n   " : "", frames[i], b.perFrame[i]);
    std::printf("\n");
}

// Where a row's STED_s comes from: frames, components, overlaps (EvaluationSettings::stedReport).
void printStedReport(const EvaluationRow& r) {
    const StedBreakdown& t = r.stedTest;
    std::printf("  STED_s: test frames %.6f, training frames %.6f (training E_rms %.4f)\n", r.stedSpatial,
                r.stedTraining.perVertex.size() ? r.stedTraining.perVertex.mean() : 0.0, r.trainingErms);
    printBreakdownLine("test", r.testFrames, t);
    printBreakdownLine("training", r.trainFrames, r.stedTraining);
    std::printf("  %4s %8s %9s %8s %9s %8s   per component: its moving vertices, mean STED_s there and share of the total (test, training)\n",
                "k", "moving", "test", "share", "training", "share");
    for (size_t k = 0; k < t.componentMean.size(); ++k)
        std::printf("  %4zu %7.1f%% %9.5f %7.1f%% %9.5f %7.1f%%\n", k, 100 * t.componentMoving[k], t.componentMean[k],
                    100 * t.componentShare[k], r.stedTraining.componentMean[k], 100 * r.stedTraining.componentShare[k]);
    std::printf("  by the components moving a vertex:");
    for (size_t c = 0; c < t.overlapVertices.size(); ++c)
        std::printf(" %zu%s: %.1f%% of vertices, STED_s %.5f;", c, c + 1 == t.overlapVertices.size() ? "+" : "",
                    100 * t.overlapVertices[c], t.overlapMean[c]);
    std::printf("\n");
}

// Per component, how much of its motion is rigid (EvaluationSettings::rigidityReport).
void printRigidityReport(const EvaluationRow& r) {
    const ComponentRigidity& g = r.rigidity;
    std::printf("  %4s %8s %8s %8s %8s %8s %8s %8s %8s   per component: moving, support_1pct; near-rigid triangles, squared "
                "displacement explained by rigid parts / one rigid motion, moving beyond it; core elements, core moving\n",
                "k", "moving", "sup_1pct", "n_rigid", "parts", "one", "beyond", "core", "core_mov");
    const auto line = [](const char* k, double moving, double support, double nearRigid, double parts, double one,
                         double beyond, double core, double coreMoving) {
        std::printf("  %4s %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%% %7.1f%%\n", k, 100 * moving, 100 * support,
                    100 * nearRigid, 100 * parts, 100 * one, 100 * beyond, 100 * core, 100 * coreMoving);
    };
    for (size_t k = 0; k < g.coreMoving.size(); ++k)
        line(std::to_string(k).c_str(), g.movingShare[k], g.support1pct[k], g.nearRigidTriangles[k],
             g.partsExplained[k], g.oneRigidExplained[k], g.movingBeyondRigid[k], g.coreElements[k], g.coreMoving[k]);
    line("mean", r.movingShare, r.support1pct, g.meanNearRigidTriangles, g.meanPartsExplained, g.meanOneRigidExplained,
         g.meanMovingBeyondRigid, g.meanCoreElements, g.meanCoreMoving);
}

// K and the method are lists here; the command reads them itself.
const std::set<std::string> kListOptions = {"--method", "--components"};

}  // namespace

int runEvaluate(int argc, char** argv) {
    auto flags = settingsFlags();
    flags.insert({"--help", "--quiet", "--noise-report", "--support-above-noise", "--sted-report", "--rigidity-report"});
    auto options = settingsOptions();
    options.insert({"--train-every", "--csv", "--fit", "--fit-pull", "--drags", "--drag-seed", "--drag-stillness", "--drag-falloff"});
    for (const std::string& o : importOptionNames()) options.insert(o);
    for (const std::string& o : markerOptionNames()) options.insert(o);
    auto aliases = settingsAliases();
    aliases.insert({{"-h", "--help"}, {"-q", "--quiet"}});
    const Arguments args(argc, argv, 2, flags, options, aliases);
    if (args.has("--help")) {
        std::fputs(kHelp, stdout);
        std::fputs(markerOptionsHelp(), stdout);
        std::fputs(importOptionsHelp(), stdout);
        std::fputs(settingsHelp(kListOptions).c_str(), stdout);
        return 0;
    }
    if (args.positional().empty()) throw ParameterError("expected an input FOLDER or animation file (see --help)");
    EvaluationSettings settings;
    settings.trainEvery = args.integer("--train-every", settings.trainEvery);
    settings.componentCounts = args.integers("--components", settings.componentCounts);
    settings.methods.clear();
    for (const std::string& m : args.list("--method", {"dg", "vertex"}))
        settings.methods.push_back(parseEnum<Method>(m, "--method"));
    std::set<std::string> handled = kListOptions;
    for (const std::string& o : importOptionNames()) handled.insert(o);
    settings.base = parseSettings(args, handled);  // K and method are set per row
    // The paper fits in feature space; an explicit --fit wins.
    if (args.has("--paper") || args.has("--compat")) settings.fit = HeldOutFit::Features;
    if (args.has("--fit")) settings.fit = parseHeldOutFit(args.text("--fit"));
    settings.fitPull = args.number("--fit-pull", kDefaultFitPull);
    checkFitPull(settings.fitPull);
    settings.supportAboveNoise = args.has("--support-above-noise");
    settings.stedReport = args.has("--sted-report");
    settings.rigidityReport = args.has("--rigidity-report");
    settings.drags = args.integer("--drags", 0);
    if (settings.drags < 0) throw ParameterError("--drags must be 0 (none) or more");
    const int seed = args.integer("--drag-seed", 1);
    if (seed < 0) throw ParameterError("--drag-seed must be >= 0");
    settings.dragSeed = static_cast<unsigned>(seed);
    settings.dragStillness = args.number("--drag-stillness", kHandleStillness);
    if (!(settings.dragStillness >= 0) || !std::isfinite(settings.dragStillness))
        throw ParameterError("--drag-stillness must be finite and >= 0");
    settings.dragFalloff = args.text("--drag-falloff") == "auto" ? kDataFalloff : args.number("--drag-falloff", kDragFalloff);
    if (!(settings.dragFalloff >= 0 || settings.dragFalloff == kDataFalloff) || !std::isfinite(settings.dragFalloff))
        throw ParameterError("--drag-falloff must be auto or finite and >= 0");
    const bool drags = settings.drags > 0;
    settings.markers = parseMarkerOptions(args);
    const DecompositionSettings& base = settings.base;
    for (int K : settings.componentCounts) {
        SplocsParams check = base.solver;
        check.components = K;
        validate(check, 1 << 30);  // element count is checked per method later
    }

    ProgressPrinter printer(args.has("--quiet"));
    const MeshSequence sequence = loadTrainingSet(args.positional(), printer.callback(), parseImportOptions(args));
    printer.finishLine();
    readMarkerVertices(args, sequence.vertexCount(), settings.markers);
    const bool markers = settings.markers.enabled();
    const HeldOutSplit split = heldOutSplit(sequence.sequences, sequence.frameCount(), settings.trainEvery);
    const int trainCount = static_cast<int>(split.train.size()), testCount = static_cast<int>(split.test.size());
    const bool several = !sequence.sequences.empty();
    std::printf("%s: %d frames (%d train: frames 0, n, 2n, ... %sfor n = %d; %d test), %d vertices, %d triangles%s\n",
                several ? (std::to_string(sequence.sequences.size()) + " sequences").c_str() : args.positional()[0].c_str(),
                sequence.frameCount(), trainCount, several ? "of each sequence " : "", settings.trainEvery,
                sequence.frameCount() - trainCount, sequence.vertexCount(), sequence.triangleCount(),
                base.align ? ", rigidly aligned" : "");
    for (const SequenceRange& r : sequence.sequences)
        std::printf("  %s: frames %d..%d (%d) from %s\n", r.name.c_str(), r.firstFrame, r.firstFrame + r.frameCount - 1,
                    r.frameCount, r.origin.c_str());
    // With every frame in training there is nothing held out: the errors are training errors.
    char pull[96] = "";
    if (settings.fit == HeldOutFit::Vertex && settings.fitPull > 0)
        std::snprintf(pull, sizeof pull, ", pulled towards the feature-space weights (--fit-pull %g)", settings.fitPull);
    std::printf("errors on the %s frames, normalised units (longest bounding-box side = 1); weights fitted in %s space%s\n",
                trainCount == sequence.frameCount() ? "training" : "test",
                settings.fit == HeldOutFit::Vertex ? "vertex" : "feature", pull);
    std::printf("%-7s %4s %9s %9s %9s %9s %9s %8s %8s %8s %4s %8s %6s %7s %7s", "method", "K", "E_rms", "KG", "STED", "STED_s",
                "STED_t", "support", "sup_1pct", "moving", "dead", "seconds", "lambda", "sup_nf", "mov_nf");
    std::printf(drags ? " %8s %8s %7s %5s %7s\n" : "\n", "far_def", "far_mov", "h_err", "w_chg", "by_comp");
    if (several) std::printf("  then per sequence: name, E_rms, KG, STED, STED_s, STED_t on its test frames\n");
    if (markers) std::fputs(markerLegend(settings.markers).c_str(), stdout);
    std::fflush(stdout);
    std::ostringstream csv;
    // Several sequences: two more columns, "all" for the row over the set, then one row per sequence.
    csv << "method,K,E_rms,KG,STED,STED_s,STED_t,support,support_1pct,moving_share,dead,seconds,lambda,"
           "support_1pct_above_noise,moving_share_above_noise"
        << (drags ? ",drag_far_deformed,drag_far_moved,drag_handle_error,drag_weights_changed,drag_by_components" : "")
        << (several ? ",sequence,test_frames" : "") << (markers ? markerCsvHeader() : "") << "\n";
    // The marker rows leave the columns between K and theirs empty (E_rms .. lambda, the two above
    // the noise floor, the drags', the sequences').
    const int markerBlanks = 13 + (drags ? 5 : 0) + (several ? 2 : 0);
    const auto rows = evaluateHeldOut(sequence, settings, printer.callback(), [&](const EvaluationRow& r) {
        printer.finishLine();
        std::printf("%-7s %4d %9.4f %9.4f %9.6f %9.6f %9.4f %7.1f%% %7.1f%% %7.1f%% %4d %8.2f %6g", methodName(r.method),
                    r.components, r.erms, r.kg, r.sted, r.stedSpatial, r.stedTemporal, 100 * r.support, 100 * r.support1pct,
                    100 * r.movingShare, r.dead, r.seconds, r.lambda);
        std::printf(" %6.1f%% %6.1f%%", 100 * r.aboveNoise.meanSupport1pct, 100 * r.aboveNoise.meanMovingShare);
        if (drags)
            std::printf(" %7.1f%% %7.1f%% %6.2f%% %5.1f %6.1f%%", 100 * r.dragFarDeformed, 100 * r.dragFarMoved,
                        100 * r.dragHandleError, r.dragWeightsChanged, 100 * r.dragByComponents);
        std::printf("\n");
        if (drags) {
            std::printf("  drags (vertex: reach, far_def, h_err):");
            for (const DragOutcome& o : r.dragOutcomes)
                std::printf(" %d: %.3g, %.1f%%, %.2f%%;", o.vertex, o.falloff, 100 * o.farDeformedShare, 100 * o.handleError);
            std::printf("\n");
        }
        if (!r.lambdaChoice.empty()) std::printf("  %s\n", lambdaChoiceText(r.lambdaChoice).c_str());
        if (args.has("--noise-report")) printNoiseReport(r);
        if (settings.stedReport) printStedReport(r);
        if (settings.rigidityReport) printRigidityReport(r);
        std::fflush(stdout);
        char line[512];
        std::snprintf(line, sizeof line, "%s,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%.4f,%.10g,%.10g,%.10g\n",
                      methodName(r.method), r.components, r.erms, r.kg, r.sted, r.stedSpatial, r.stedTemporal, r.support,
                      r.support1pct, r.movingShare, r.dead, r.seconds, r.lambda, r.aboveNoise.meanSupport1pct,
                      r.aboveNoise.meanMovingShare);
        std::string text = line;
        if (drags) {
            text.pop_back();
            std::snprintf(line, sizeof line, ",%.10g,%.10g,%.10g,%.10g,%.10g\n", r.dragFarDeformed, r.dragFarMoved,
                          r.dragHandleError, r.dragWeightsChanged, r.dragByComponents);
            text += line;
        }
        if (several) {
            text.pop_back();  // the newline
            text += ",all," + std::to_string(testCount) + "\n";
        }
        if (markers) {
            text.pop_back();
            text += markerCsvBlanks() + "\n";
        }
        csv << text;
        for (const SequenceErrors& e : r.sequences) {
            std::printf("  %-10s %9.4f %9.4f %9.6f %9.6f %9.4f  (%d test frames)\n", e.name.c_str(), e.erms, e.kg, e.sted,
                        e.stedSpatial, e.stedTemporal, e.frames);
            std::snprintf(line, sizeof line, "%s,%d,%.10g,%.10g,%.10g,%.10g,%.10g,,,,,,,,,", methodName(r.method), r.components,
                          e.erms, e.kg, e.sted, e.stedSpatial, e.stedTemporal);
            csv << line << (drags ? ",,,,," : "") << csvField(e.name) << ',' << e.frames << (markers ? markerCsvBlanks() : "") << '\n';
        }
        if (markers) {
            std::fputs(markerLines(r).c_str(), stdout);
            csv << markerCsvRows(r, markerBlanks);
        }
        std::fflush(stdout);
    });
    if (args.has("--csv")) {
        writeFileAtomically(args.text("--csv"), csv.str());
        std::printf("wrote %s\n", args.text("--csv").c_str());
    }
    return rows.empty() ? 1 : 0;
}

}  // namespace sdg::cli
