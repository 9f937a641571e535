#pragma once
// The list of components (ComponentModel in a table) and the weight editor of the current
// component: a slider and a spin box that edit the Document's weights while dragging (the spin
// box when a typed value is entered), plus "Reset pose" (the rest pose: weights 0, no local edits),
// "Clear local edits" (the Drag tool's, the weights stay) and "Weights from frame"; a toggle for
// colours on a log scale (small magnitudes visible).
#include <QDockWidget>
#include <QList>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableView;

namespace studio {

class ComponentModel;
class Document;

class ComponentDock : public QDockWidget {
    Q_OBJECT
public:
    ComponentDock(Document* document, ComponentModel* model, QWidget* parent = nullptr);

    int currentComponent() const;  // -1: none
    QList<int> selectedComponents() const;
    void selectComponent(int component);

    QTableView* table() const { return table_; }
    QSlider* weightSlider() const { return slider_; }
    QDoubleSpinBox* weightSpin() const { return spin_; }
    QPushButton* resetButton() const { return reset_; }
    QPushButton* clearLocalEditsButton() const { return clearEdits_; }
    void setClearLocalEditsEnabled(bool enabled);
    QPushButton* fromFrameButton() const { return fromFrame_; }
    QCheckBox* logColoursBox() const { return logColours_; }
    QCheckBox* showMotionBox() const { return showMotion_; }
    // Slider units per weight unit.
    static constexpr int kSliderScale = 100;

signals:
    void currentComponentChanged(int component);
    void selectionChanged(const QList<int>& components);
    void weightsFromFrameRequested();
    void resetWeightsRequested();  // the rest pose
    void clearLocalEditsRequested();
    void logColoursToggled(bool on);
    void showMotionToggled(bool on);

private:
    void onCurrentChanged();
    void showWeight();

    Document* document_;
    ComponentModel* model_;
    QTableView* table_;
    QLabel* current_;
    QSlider* slider_;
    QDoubleSpinBox* spin_;
    QPushButton* reset_;
    QPushButton* clearEdits_;
    QPushButton* fromFrame_;
    QCheckBox* logColours_;
    QCheckBox* showMotion_;
};

}  // namespace studio
