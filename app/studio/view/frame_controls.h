#pragma once
// The bar under the 3D view: what it shows (view-mode box), the Drag tool's button, play / pause
// and the frame scrubber with its label. It follows the scene (mode, availability, frame) and
// asks the window for changes through its signals; playback steps the scene's frame itself.
#include <QList>
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QTimer;
class QToolButton;

namespace studio {

class SceneController;
class SequenceSlider;
enum class ViewMode;

class FrameControls : public QWidget {
    Q_OBJECT
public:
    explicit FrameControls(QWidget* parent = nullptr);

    void setScene(SceneController* scene) { scene_ = scene; }
    void setDragAction(QAction* action);

    QComboBox* modeBox() const { return modeBox_; }
    SequenceSlider* slider() const { return slider_; }
    bool isPlaying() const;
    // Starts (when there are frames to play) or stops playback; the button shows which.
    void setPlaying(bool playing);

    // Which view modes can be chosen (the box's items) and which is current.
    void showModes(const QList<bool>& available, ViewMode current);
    // The scrubber's range and value, its label, and where each sequence of a set begins.
    void showFrames(int frameCount, int frame, bool framed, const QList<int>& sequenceStarts);

signals:
    void viewModeRequested(studio::ViewMode mode);
    void frameRequested(int frame);
    void playingRequested(bool playing);

private:
    SceneController* scene_ = nullptr;
    QComboBox* modeBox_;
    QToolButton* dragButton_;
    QToolButton* playButton_;
    SequenceSlider* slider_;
    QLabel* label_;
    QTimer* playTimer_;
};

}  // namespace studio
