#include "window/window_status.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "document/document.h"
#include "document/result_bundle.h"
#include "sparsedg/pipeline/lambda_choice.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/decompose/decomposition.h"

namespace studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("MainWindow", text); }
QString displayName(const QString& path) { return QDir::toNativeSeparators(path); }

QString sequenceName(const std::vector<sdg::SequenceRange>& ranges, int frame) {
    return QString::fromStdString(ranges[static_cast<size_t>(sdg::sequenceOfFrame(ranges, frame))].name);
}

}  // namespace

WindowStatus describeWindowStatus(const Document& document, int frame, RunState run) {
    WindowStatus s;
    s.title = tr("SparseDG Studio");
    if (document.hasSequence()) {
        const sdg::MeshSequence& m = *document.sequence();
        s.title = QStringLiteral("%1 - %2").arg(QFileInfo(document.sequenceFolder()).fileName(), s.title);
        s.statusLine = tr("%1: %2 frames, %3 vertices, %4 triangles")
                           .arg(displayName(document.sequenceFolder()))
                           .arg(m.frameCount())
                           .arg(m.vertexCount())
                           .arg(m.triangleCount());
        if (!m.sequences.empty()) {
            // A training set: how many sequences, and the one the current frame belongs to.
            const sdg::SequenceRange& r = m.sequences[static_cast<size_t>(sdg::sequenceOfFrame(m.sequences, frame))];
            s.statusLine = tr("%1 sequences: %2 frames, %3 vertices, %4 triangles; frame %5 is frame %6 of %7")
                               .arg(m.sequences.size())
                               .arg(m.frameCount())
                               .arg(m.vertexCount())
                               .arg(m.triangleCount())
                               .arg(frame)
                               .arg(frame - r.firstFrame)
                               .arg(QString::fromStdString(r.name));
        }
    } else if (document.hasResult()) {
        s.title = QStringLiteral("%1 - %2").arg(QFileInfo(document.resultPath()).fileName(), s.title);
        s.statusLine = tr("%1 (its frames are not open)").arg(displayName(document.resultPath()));
        const std::vector<sdg::SequenceRange>& ranges = document.result()->decomposition->sequences;
        if (!ranges.empty()) s.statusLine += tr("; frame %1 is in %2").arg(frame).arg(sequenceName(ranges, frame));
    } else {
        s.statusLine = tr("Open a sequence folder (Ctrl+O) or drop one on the window");
    }
    if (document.isUnsaved()) s.title = QStringLiteral("*") + s.title;

    // While a run is going, or after one that gave nothing, the line says so first.
    QString runText;
    if (run == RunState::Running)
        runText = document.hasResult() ? tr("Decomposing... (the result below is kept until it finishes; Cancel: Ctrl+.)")
                                       : tr("Decomposing... (the result appears when it finishes; Cancel: Ctrl+.)");
    else if (run == RunState::Cancelled)
        runText = document.hasResult() ? tr("Decomposition cancelled; the previous result is kept.")
                                       : tr("Decomposition cancelled: no result. Press Decompose (Ctrl+Return) to run it again.");
    else if (run == RunState::Failed)
        runText = document.hasResult() ? tr("Decomposition failed; the previous result is kept.")
                                       : tr("Decomposition failed: no result (the error is in the status bar).");
    if (!document.hasSequence() && !document.hasResult()) {
        s.resultLine = tr("No sequence open.");
    } else if (!document.hasResult()) {
        s.resultLine = runText.isEmpty() ? tr("No result yet: press Decompose (Ctrl+Return).") : runText;
    } else {
        const sdg::Decomposition& d = *document.result()->decomposition;
        QString summary = tr("%1, K = %2, %3 iterations")
                              .arg(d.method() == sdg::Method::Vertex ? tr("vertex SPLOCS") : tr("deformation gradients"))
                              .arg(d.componentCount())
                              .arg(d.solution.iterationsRun);
        if (!d.lambdaChoice.empty())
            summary += QStringLiteral("; ") + QString::fromStdString(sdg::lambdaChoiceText(d.lambdaChoice, false));
        // Whether the training frames jitter like a capture (issue 31): the locality figures then count noise.
        if (d.noiseLevel.measured()) summary += QStringLiteral("; ") + QString::fromStdString(sdg::noiseLevelText(d.noiseLevel, true));
        s.resultOutOfDate = document.isOutOfDate();
        s.resultLine = s.resultOutOfDate
            ? tr("Out of date: the parameters differ from those of the result (%1). Decompose again to update it.").arg(summary)
            : (run == RunState::Finished ? tr("Decomposition finished: result up to date (%1).")
                                         : tr("Result up to date (%1).")).arg(summary);
        if (!runText.isEmpty()) s.resultLine = runText + QLatin1Char(' ') + s.resultLine;
    }
    return s;
}

}  // namespace studio
