#pragma once
// Decides what a VtkViewWidget shows: the original sequence, its reconstruction, one component
// (at its weight) or the edited pose (all components at the user's weights, with the local edits
// on top: sdg::LocalEditor), at the current
// frame; in the last two, coloured by the selected component's magnitude. Mesh positions are updated in
// place; the pipeline is built once per connectivity.
#include <Eigen/Core>
#include <QHash>
#include <QImage>
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QThreadPool>
#include <memory>

#include "document/result_bundle.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/core/edited_pose.h"

namespace studio {

class VtkViewWidget;

enum class ViewMode { Original, Reconstruction, Component, EditedPose };
constexpr int kViewModeCount = 4;
QString viewModeLabel(ViewMode mode);  // "Original", ...
QString viewModeKey(ViewMode mode);    // "original", "reconstruction", "component", "edited-pose"

class SceneController : public QObject {
    Q_OBJECT
public:
    explicit SceneController(VtkViewWidget* view, QObject* parent = nullptr);
    ~SceneController() override;

    void setSequence(std::shared_ptr<const sdg::MeshSequence> sequence);
    void setResult(std::shared_ptr<const ResultBundle> result);
    // The edited pose (its weights also give the component view's weight). Nothing is redrawn when
    // it is the pose shown already.
    void setPose(const sdg::EditedPose& pose);
    void setWeights(const Eigen::VectorXd& weights) { setPose(sdg::EditedPose{weights, {}}); }
    // Positions of `pose` computed elsewhere (the Drag tool's worker: `settled` for
    // LocalEditor::pose, else previewPose), used instead of computing them again when the view
    // next shows that very pose (a settled pose serves while interacting too).
    void offerPositions(const sdg::EditedPose& pose, const sdg::Positions& positions, bool settled);
    void setMode(ViewMode mode);
    void setFrame(int frame);
    void setSelectedComponent(int component);  // -1: none
    // Colours on a log scale over VtkViewWidget::kLogDecades decades below the component's peak
    // (small magnitudes, a component's leaks, become visible) instead of linearly.
    void setLogColours(bool on);
    bool logColours() const { return logColours_; }
    // "Show what moved": the edited pose coloured by each vertex's distance from the rest pose
    // (share of the rest's bounding-box diagonal), so that a leak is visible at a glance.
    void setShowMotion(bool on);
    bool showMotion() const { return showMotion_; }
    // The input's material groups (usemtl, a scene's materials) as colours, one per group, in
    // every view but the component's; nothing when the input has none.
    void setShowMaterials(bool on);
    bool showMaterials() const { return showMaterials_; }
    bool hasMaterials() const;
    // The input's texture images (each material's map_Kd, OBJ's vt) on the mesh, shown when no
    // colouring is (the colourings take precedence); hasTexture(): some triangle has an image
    // that could be read. The images are read in a worker when the input changes (then
    // texturesChanged); one that cannot be read is reported by textureProblem (naming the
    // file) and its triangles stay untextured.
    void setShowTexture(bool on);
    bool showTexture() const { return showTexture_; }
    bool hasTexture() const { return !textureImages_.isEmpty(); }
    // What the mesh's colours show: one colouring at a time, by precedence Motion (Show what
    // moved, in the edited pose) > Materials (Colour by Material) > Magnitude (the selected
    // component's, in the component view and the edited pose); the caption names it.
    enum class Colouring { None, Motion, Materials, Magnitude };
    Colouring colouring() const { return coloured_ ? shownColouring_ : Colouring::None; }
    // The largest distance from the rest shown by the motion colours (share of the diagonal).
    double shownMotionPeak() const { return motionPeak_; }
    // While a slider or a handle is dragged, edited poses come from the plain solve
    // (LocalEditor::previewPose, fast enough to follow); when the interaction ends the settled pose
    // (LocalEditor::pose) replaces it.
    void setInteracting(bool on);
    bool interacting() const { return interacting_; }

    ViewMode mode() const { return mode_; }
    int frame() const { return frame_; }
    int frameCount() const;
    int selectedComponent() const { return component_; }
    bool isAvailable(ViewMode mode) const;
    VtkViewWidget* view() const { return view_; }
    // Time of the last pose evaluation (PoseModel::pose), milliseconds.
    double lastPoseMilliseconds() const { return lastPoseMs_; }
    // The positions shown now (input units).
    const sdg::Positions& shownPositions() const { return shown_; }

signals:
    void availabilityChanged();
    void modeChanged(ViewMode mode);
    void frameChanged(int frame);
    void shownChanged();  // shownPositions() changed (or the view was cleared)
    void textureProblem(const QString& message);
    void texturesChanged();  // hasTexture() may have changed

private:
    void refresh(bool geometryOnly);
    void chooseAvailableMode();
    void showColours();
    void showMotionColours();
    void showMaterialColours();
    Colouring currentColouring(Eigen::Index triangles) const;
    void loadTextures();  // starts reading the current surface's images (texturesRead takes them)
    void texturesRead(int generation, const QHash<QString, QImage>& images, const QStringList& unreadable);
    void updateFitBounds();  // the view's camera fits every frame of the sequence and the result
    const sdg::Surface* surface() const;
    // The pose as the view shows it: the preview while interacting, else settled.
    sdg::Positions editedPose(const sdg::EditedPose& pose) const;
    bool posesUsed() const { return mode_ == ViewMode::Component || mode_ == ViewMode::EditedPose; }

    VtkViewWidget* view_;
    std::shared_ptr<const sdg::MeshSequence> sequence_;
    std::shared_ptr<const ResultBundle> result_;
    sdg::EditedPose pose_;
    struct Offered {
        sdg::EditedPose pose;
        sdg::Positions positions;
        bool settled = false;
    };
    Offered offered_;  // empty pose.weights: none
    ViewMode mode_ = ViewMode::Original;
    int frame_ = 0;
    int component_ = -1;
    double lastPoseMs_ = 0;
    bool coloured_ = false;  // the view shows the selected component's magnitude
    bool logColours_ = false;
    bool showMotion_ = false;
    bool showMaterials_ = false;
    bool showTexture_ = true;
    QList<QImage> textureImages_;
    Eigen::VectorXi triangleImage_;  // per triangle, its image in textureImages_, -1: none
    bool texturesSent_ = false;      // the view has them for the current mesh
    const sdg::Surface* texturedSurface_ = nullptr;
    QHash<QString, QImage> imageCache_;  // by path: the same images serve a sequence and its result (as the view takes them)
    QStringList materialImages_;         // per material, its map_Kd's path ("" none)
    int textureGeneration_ = 0;          // which loadTextures a worker's images answer
    QThreadPool texturePool_;
    Colouring shownColouring_ = Colouring::None;
    double motionPeak_ = 0;
    sdg::Positions rest_;  // the edited pose at weights 0 without edits, for the motion colours
    double restDiagonal_ = 0;
    bool interacting_ = false;
    sdg::Positions shown_;
};

}  // namespace studio
