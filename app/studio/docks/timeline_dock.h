#pragma once
// Plots over frames (Qt Charts): the weights of the selected components, and the per-frame
// reconstruction error (E_rms and STED_s), with the current frame marked, for a training set of
// several sequences where each begins, and each plotted component's weight in the edited pose as a
// dashed level line. Clicking a plot asks for that frame.
#include <Eigen/Core>
#include <QDockWidget>
#include <QList>
#include <memory>

#include "document/result_bundle.h"

class QChart;
class QTimer;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace studio {

class TimelineDock : public QDockWidget {
    Q_OBJECT
public:
    explicit TimelineDock(QWidget* parent = nullptr);

    void setResult(std::shared_ptr<const ResultBundle> result);
    void setSelectedComponents(const QList<int>& components);
    void setFrameCount(int frames);
    void setCurrentFrame(int frame);
    // First frames of the sequences after the first (empty: one sequence): grey lines on both plots.
    void setSequenceBoundaries(const QList<int>& firstFrames);
    const QList<int>& sequenceBoundaries() const { return boundaries_; }
    // The boundary lines drawn on `chart` (for tests).
    int boundaryLineCount(QChart* chart) const;
    // The edited pose's weights (K entries), drawn as level lines of the plotted components, at
    // most every kEditedRefreshMs: a slider drag or a handle drag does not repaint the chart per tick.
    void setEditedWeights(const Eigen::VectorXd& weights);
    static constexpr int kEditedRefreshMs = 100;

    QChartView* weightsView() const { return weightsView_; }
    QChartView* errorsView() const { return errorsView_; }
    int plottedComponentCount() const { return static_cast<int>(components_.size()); }
    // The level of component k's edited-weight line; NaN when k is not plotted.
    double editedWeightLine(int component) const;
    // The frame a click at `position` (view coordinates) on either chart would choose.
    int frameAt(QChartView* view, const QPointF& position) const;

signals:
    void frameRequested(int frame);

private:
    void rebuildWeights();
    void rebuildErrors();
    void moveMarkers();
    void addBoundaryLines(QChart* chart, QValueAxis* x, QValueAxis* y);
    void moveEditedLines();

    std::shared_ptr<const ResultBundle> result_;
    QList<int> components_;
    QList<int> boundaries_;
    int frames_ = 0;
    int current_ = 0;
    QChartView* weightsView_;
    QChartView* errorsView_;
    QChart* weightsChart_;
    QChart* errorsChart_;
    QValueAxis* weightsX_;
    QValueAxis* weightsY_;
    QValueAxis* errorsX_;
    QValueAxis* ermsY_;
    QValueAxis* stedY_;
    QLineSeries* weightsMarker_;
    QLineSeries* errorsMarker_;
    Eigen::VectorXd edited_;
    QList<QLineSeries*> editedLines_;  // one per plotted component, in components_' order
    QTimer* editedRefresh_;
    double trainedLow_ = 0, trainedHigh_ = 1;  // the range of the plotted per-frame weights
};

}  // namespace studio
