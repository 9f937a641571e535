#pragma once
// Both methods on the same sequence, side by side in two views with one shared camera (the
// paper's figures 7, 11 and 12): the original, the reconstructions, or component k of each
// method at a chosen weight, coloured by its magnitude. The two decompositions run one after the
// other on the thread pool with the main window's parameters (only the method differs).
#include <QWidget>
#include <memory>

#include "document/result_bundle.h"
#include "sparsedg/decompose/decomposition.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace studio {

class BackgroundJob;
class JobProgressWidget;
class SceneController;
class VtkViewWidget;

class CompareWindow : public QWidget {
    Q_OBJECT
public:
    explicit CompareWindow(QWidget* parent = nullptr);
    ~CompareWindow() override;

    void start(std::shared_ptr<const sdg::MeshSequence> sequence, const QString& folder,
               const sdg::DecompositionSettings& settings);
    BackgroundJob* job() const { return job_; }
    VtkViewWidget* view(int side) const { return views_[side]; }
    SceneController* scene(int side) const { return scenes_[side]; }
    std::shared_ptr<const ResultBundle> result(int side) const { return results_[side]; }
    QComboBox* modeBox() const { return mode_; }
    QSpinBox* componentBox(int side) const { return components_[side]; }

signals:
    void errorReported(const QString& title, const QString& message);
    void resultsReady();

private:
    void applyControls();
    void showResults();

    BackgroundJob* job_;
    JobProgressWidget* progress_;
    std::shared_ptr<const sdg::MeshSequence> sequence_;
    QString folder_;
    std::shared_ptr<const ResultBundle> results_[2];
    VtkViewWidget* views_[2];
    SceneController* scenes_[2];
    QLabel* titles_[2];
    QSpinBox* components_[2];
    QComboBox* mode_;
    QSlider* frame_;
    QDoubleSpinBox* weight_;
};

}  // namespace studio
