#pragma once
// File > Fit to Markers...: the edited pose from a handles file (the `sparsedg fit --handles`
// format, io/handles_file.h), as `sparsedg fit --handles FILE` fits it: mesh IK's weights and a
// thin plate by default (fit/handle_plate.h), or the weights alone with a rigid motion of the
// whole pose (`--rigid`, for markers in a placement of their own). The file is read and fitted on
// the thread pool (a BackgroundJob: progress, cancel); a cancelled or failed fit changes nothing.
// The result becomes the edited pose in one undo step, and the file's vertices become the Drag
// tool's handles with their targets, so that further drags keep them.
//
// How the edited pose holds the default fit's pose: mesh IK gives the weights, and what their
// blend does not reach is carried over the surface (the handles land exactly). The edited pose
// (sdg::EditedPose) gets the weights, and the carry becomes one local edit on top of them with no
// weight change, its offsets solved so that every handle lands on its target
// (sdg::LocalEditor::fit with the weights held, radius sdg::kWholeSurfaceFalloff: the local
// edit's own bounded thin plate over the whole surface, as the default fit's). The vertices
// match that pose at the handles exactly and away from them within what the default fit's rigid
// lay of the blend and its rotation rounds move them (fitToMarkersLandsTheHandles measures it);
// the pose is stored wherever edited poses are (result file, session, pose library) without a
// new format.
// With `--rigid` the pose is the weights; the handles' targets are taken back by the fitted
// motion into the reference placement (where the edited pose and the drags live).
#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

#include "editing/pinned_handle.h"
#include "sparsedg/core/edited_pose.h"

class QAction;
class QWidget;

namespace studio {

class BackgroundJob;
class Document;
class EditHistory;

struct MarkerFitChoice {
    QString path;        // the handles file
    bool rigid = false;  // `--rigid`: the weights alone and a rigid motion of the whole pose
};

// What the worker gives back (the GUI thread applies it).
struct MarkerFitOutcome {
    sdg::EditedPose pose;
    std::vector<PinnedHandle> handles;  // the file's, targets in the reference placement
    double worstHandleShare = 0;        // the fit's worst handle distance / the rest diagonal
    QString method;
};

class MarkerFit : public QObject {
    Q_OBJECT
public:
    // Asks for the file and the method; nullopt when the user cancels. `start`: a folder to begin in.
    using Chooser = std::function<std::optional<MarkerFitChoice>(QWidget* parent, const QString& start)>;

    MarkerFit(Document* document, EditHistory* history, QWidget* dialogParent);

    QAction* action() const { return action_; }
    BackgroundJob* job() const { return job_; }
    // Replaces the dialog (tests).
    void setChooser(Chooser chooser) { chooser_ = std::move(chooser); }
    void updateEnabled();
    // Asks (the chooser), then fits.
    void chooseAndFit();
    // Fits `choice` on the pool; the pose changes when it is done.
    void fit(const MarkerFitChoice& choice);
    const MarkerFitOutcome& lastOutcome() const { return last_; }

    // The default chooser: a dialog with the file (and Browse...) and the method.
    static std::optional<MarkerFitChoice> askWithDialog(QWidget* parent, const QString& start);

signals:
    void fitted(const QString& summary);  // applied: what the status bar says
    void errorReported(const QString& title, const QString& message);

private:
    void apply(const MarkerFitOutcome& outcome);

    Document* document_;
    EditHistory* history_;
    QWidget* parent_;
    QAction* action_;
    BackgroundJob* job_;
    Chooser chooser_;
    QString lastFolder_;
    MarkerFitOutcome last_;
};

}  // namespace studio
