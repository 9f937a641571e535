#include "docks/timeline_dock.h"

#include "docks/axis_ticks.h"

#include <QChart>
#include <QChartView>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QSplitter>
#include <QTimer>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <functional>

namespace studio {

namespace {

// A chart view that reports clicks in view coordinates.
class ClickableChartView : public QChartView {
public:
    ClickableChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent) {
        setRenderHint(QPainter::Antialiasing);
        setRubberBand(QChartView::NoRubberBand);
    }
    std::function<void(const QPointF&)> onClick;

protected:
    void mousePressEvent(QMouseEvent* event) override {
        if (event->button() == Qt::LeftButton && onClick) onClick(event->position());
        QChartView::mousePressEvent(event);
    }
    void mouseMoveEvent(QMouseEvent* event) override {
        if ((event->buttons() & Qt::LeftButton) && onClick) onClick(event->position());
        QChartView::mouseMoveEvent(event);
    }
};

QLineSeries* makeMarker(QChart* chart) {
    auto* marker = new QLineSeries(chart);
    marker->setName(QObject::tr("current frame"));
    QPen pen(QColor(200, 40, 40));
    pen.setWidthF(1.5);
    pen.setStyle(Qt::DashLine);
    marker->setPen(pen);
    return marker;
}

// Integer ticks at a round interval (1, 2, 5, 10, 20, ...) so that labels are exact frame numbers.
void setFrameTicks(QValueAxis* axis, int frames) {
    const double span = std::max(1, frames - 1);
    double step = 1;
    for (double base = 1; step * 6 < span; base *= 10) {
        for (double m : {1.0, 2.0, 5.0}) {
            step = m * base;
            if (step * 6 >= span) break;
        }
    }
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0);
    axis->setTickInterval(step);
    axis->setRange(0, span);
}

void hideLegendEntry(QChart* chart, QLineSeries* series) {
    for (QLegendMarker* marker : chart->legend()->markers(series)) marker->setVisible(false);
}

// The name of the series that mark where a sequence begins.
QString boundaryName() { return QObject::tr("start of a sequence"); }

}  // namespace

TimelineDock::TimelineDock(QWidget* parent) : QDockWidget(tr("Timeline"), parent) {
    setObjectName(QStringLiteral("timelineDock"));

    weightsChart_ = new QChart;
    weightsChart_->setTitle(tr("Weights of the selected components"));
    weightsChart_->legend()->setAlignment(Qt::AlignRight);
    weightsChart_->setMargins(QMargins(4, 4, 4, 4));
    weightsX_ = new QValueAxis(weightsChart_);
    weightsX_->setTitleText(tr("frame"));
    weightsX_->setLabelFormat(QStringLiteral("%d"));
    weightsY_ = new QValueAxis(weightsChart_);
    weightsY_->setTitleText(tr("weight"));
    weightsChart_->addAxis(weightsX_, Qt::AlignBottom);
    weightsChart_->addAxis(weightsY_, Qt::AlignLeft);
    weightsMarker_ = makeMarker(weightsChart_);
    weightsChart_->addSeries(weightsMarker_);
    weightsMarker_->attachAxis(weightsX_);
    weightsMarker_->attachAxis(weightsY_);
    hideLegendEntry(weightsChart_, weightsMarker_);

    errorsChart_ = new QChart;
    errorsChart_->setTitle(tr("Reconstruction error per frame"));
    errorsChart_->legend()->setAlignment(Qt::AlignRight);
    errorsChart_->setMargins(QMargins(4, 4, 4, 4));
    errorsX_ = new QValueAxis(errorsChart_);
    errorsX_->setTitleText(tr("frame"));
    errorsX_->setLabelFormat(QStringLiteral("%d"));
    ermsY_ = new QValueAxis(errorsChart_);
    ermsY_->setTitleText(tr("E_rms"));
    stedY_ = new QValueAxis(errorsChart_);
    stedY_->setTitleText(tr("STED_s"));
    errorsChart_->addAxis(errorsX_, Qt::AlignBottom);
    errorsChart_->addAxis(ermsY_, Qt::AlignLeft);
    errorsChart_->addAxis(stedY_, Qt::AlignRight);
    errorsMarker_ = makeMarker(errorsChart_);
    errorsChart_->addSeries(errorsMarker_);
    errorsMarker_->attachAxis(errorsX_);
    errorsMarker_->attachAxis(ermsY_);
    hideLegendEntry(errorsChart_, errorsMarker_);

    auto* weightsView = new ClickableChartView(weightsChart_, this);
    auto* errorsView = new ClickableChartView(errorsChart_, this);
    weightsView->setObjectName(QStringLiteral("weightsChart"));
    errorsView->setObjectName(QStringLiteral("errorsChart"));
    weightsView_ = weightsView;
    errorsView_ = errorsView;
    weightsView->onClick = [this](const QPointF& p) {
        const int f = frameAt(weightsView_, p);
        if (f >= 0) emit frameRequested(f);
    };
    errorsView->onClick = [this](const QPointF& p) {
        const int f = frameAt(errorsView_, p);
        if (f >= 0) emit frameRequested(f);
    };

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(weightsView_);
    splitter->addWidget(errorsView_);
    setWidget(splitter);
    setMinimumHeight(180);
    editedRefresh_ = new QTimer(this);
    editedRefresh_->setSingleShot(true);
    editedRefresh_->setInterval(kEditedRefreshMs);
    connect(editedRefresh_, &QTimer::timeout, this, [this]() {
        moveEditedLines();
        moveMarkers();
    });
    rebuildWeights();
    rebuildErrors();
}

int TimelineDock::frameAt(QChartView* view, const QPointF& position) const {
    if (frames_ <= 0) return -1;
    QChart* chart = view->chart();
    const QPointF scenePoint = view->mapToScene(position.toPoint());
    const QPointF chartPoint = chart->mapFromScene(scenePoint);
    if (!chart->plotArea().contains(chartPoint)) return -1;
    QLineSeries* marker = chart == weightsChart_ ? weightsMarker_ : errorsMarker_;
    const QPointF value = chart->mapToValue(chartPoint, marker);
    return std::clamp(static_cast<int>(std::lround(value.x())), 0, frames_ - 1);
}

void TimelineDock::setResult(std::shared_ptr<const ResultBundle> result) {
    result_ = std::move(result);
    if (result_) frames_ = result_->frameCount();
    const int components = result_ ? result_->componentCount() : 0;
    components_.erase(std::remove_if(components_.begin(), components_.end(), [components](int k) { return k >= components; }),
                      components_.end());
    rebuildWeights();
    rebuildErrors();
}

void TimelineDock::setSelectedComponents(const QList<int>& components) {
    if (components == components_) return;
    components_ = components;
    rebuildWeights();
}

void TimelineDock::setFrameCount(int frames) {
    if (frames == frames_) return;
    frames_ = frames;
    rebuildWeights();
    rebuildErrors();
}

void TimelineDock::setSequenceBoundaries(const QList<int>& firstFrames) {
    if (firstFrames == boundaries_) return;
    boundaries_ = firstFrames;
    rebuildWeights();
    rebuildErrors();
}

int TimelineDock::boundaryLineCount(QChart* chart) const {
    int count = 0;
    for (QAbstractSeries* series : chart->series()) count += series->name() == boundaryName();
    return count;
}

void TimelineDock::addBoundaryLines(QChart* chart, QValueAxis* x, QValueAxis* y) {
    for (int frame : boundaries_) {
        auto* line = new QLineSeries(chart);
        line->setName(boundaryName());
        QPen pen(QColor(120, 120, 120));
        pen.setWidthF(1.0);
        line->setPen(pen);
        line->replace(QList<QPointF>{{static_cast<double>(frame), y->min()}, {static_cast<double>(frame), y->max()}});
        chart->addSeries(line);
        line->attachAxis(x);
        line->attachAxis(y);
        hideLegendEntry(chart, line);
    }
}

void TimelineDock::setCurrentFrame(int frame) {
    current_ = frame;
    moveMarkers();
}

void TimelineDock::rebuildWeights() {
    editedLines_.clear();
    for (QAbstractSeries* series : weightsChart_->series()) {
        if (series != weightsMarker_) {
            weightsChart_->removeSeries(series);
            delete series;
        }
    }
    setFrameTicks(weightsX_, frames_);
    double low = 0.0, high = 1.0;
    if (result_) {
        const Eigen::MatrixXd& W = result_->decomposition->solution.weights;
        // At most 12 curves: more are unreadable.
        const int shown = std::min<int>(static_cast<int>(components_.size()), 12);
        for (int i = 0; i < shown; ++i) {
            const int k = components_[i];
            auto* series = new QLineSeries(weightsChart_);
            series->setName(tr("component %1").arg(k));
            QList<QPointF> points;
            points.reserve(static_cast<int>(W.rows()));
            for (Eigen::Index f = 0; f < W.rows(); ++f) {
                points.append(QPointF(static_cast<double>(f), W(f, k)));
                low = std::min(low, W(f, k));
                high = std::max(high, W(f, k));
            }
            series->replace(points);
            weightsChart_->addSeries(series);
            series->attachAxis(weightsX_);
            series->attachAxis(weightsY_);
            auto* edited = new QLineSeries(weightsChart_);
            edited->setName(tr("component %1, edited pose").arg(k));
            QPen pen(series->color());
            pen.setStyle(Qt::DashLine);
            pen.setWidthF(1.5);
            edited->setPen(pen);
            weightsChart_->addSeries(edited);
            edited->attachAxis(weightsX_);
            edited->attachAxis(weightsY_);
            hideLegendEntry(weightsChart_, edited);
            editedLines_.append(edited);
        }
    }
    trainedLow_ = low;
    trainedHigh_ = high;
    setRoundTicks(weightsY_, low, high);
    addBoundaryLines(weightsChart_, weightsX_, weightsY_);
    weightsChart_->setTitle(components_.isEmpty() ? tr("Weights (select components in the list)")
                                                  : tr("Weights of the selected components (dashed: edited pose)"));
    moveEditedLines();
    moveMarkers();
}

void TimelineDock::setEditedWeights(const Eigen::VectorXd& weights) {
    edited_ = weights;
    if (editedLines_.isEmpty()) return;  // nothing plotted: rebuildWeights draws them
    if (!editedRefresh_->isActive()) editedRefresh_->start();
}

void TimelineDock::moveEditedLines() {
    double low = trainedLow_, high = trainedHigh_;
    const double last = std::max(1, frames_ - 1);
    for (int i = 0; i < editedLines_.size(); ++i) {
        const int k = components_[i];
        const bool known = k < edited_.size();
        editedLines_[i]->setVisible(known);
        if (!known) continue;
        const double w = edited_[k];
        editedLines_[i]->replace(QList<QPointF>{{0.0, w}, {last, w}});
        low = std::min(low, w);
        high = std::max(high, w);
    }
    const RoundTicks ticks = roundTicks(low, high);
    if (ticks.low != weightsY_->min() || ticks.high != weightsY_->max()) setRoundTicks(weightsY_, low, high);
}

double TimelineDock::editedWeightLine(int component) const {
    const int i = static_cast<int>(components_.indexOf(component));
    if (i < 0 || i >= editedLines_.size() || !editedLines_[i]->isVisible() || editedLines_[i]->count() == 0)
        return std::nan("");
    return editedLines_[i]->at(0).y();
}

void TimelineDock::rebuildErrors() {
    for (QAbstractSeries* series : errorsChart_->series()) {
        if (series != errorsMarker_) {
            errorsChart_->removeSeries(series);
            delete series;
        }
    }
    setFrameTicks(errorsX_, frames_);
    double ermsMax = 1.0, stedMax = 1.0;
    if (result_ && result_->hasErrors()) {
        auto* erms = new QLineSeries(errorsChart_);
        erms->setName(tr("E_rms"));
        auto* sted = new QLineSeries(errorsChart_);
        sted->setName(tr("STED_s"));
        QList<QPointF> ermsPoints, stedPoints;
        ermsMax = stedMax = 0.0;
        for (size_t f = 0; f < result_->ermsPerFrame.size(); ++f) {
            ermsPoints.append(QPointF(static_cast<double>(f), result_->ermsPerFrame[f]));
            ermsMax = std::max(ermsMax, result_->ermsPerFrame[f]);
        }
        for (size_t f = 0; f < result_->stedSpatialPerFrame.size(); ++f) {
            stedPoints.append(QPointF(static_cast<double>(f), result_->stedSpatialPerFrame[f]));
            stedMax = std::max(stedMax, result_->stedSpatialPerFrame[f]);
        }
        erms->replace(ermsPoints);
        sted->replace(stedPoints);
        errorsChart_->addSeries(erms);
        erms->attachAxis(errorsX_);
        erms->attachAxis(ermsY_);
        errorsChart_->addSeries(sted);
        sted->attachAxis(errorsX_);
        sted->attachAxis(stedY_);
        if (!(ermsMax > 0)) ermsMax = 1.0;
        if (!(stedMax > 0)) stedMax = 1.0;
        errorsChart_->setTitle(tr("Reconstruction error per frame (normalised data)"));
    } else {
        errorsChart_->setTitle(result_ ? tr("Reconstruction error (open the result's sequence to see it)")
                                       : tr("Reconstruction error per frame"));
    }
    setRoundTicks(ermsY_, 0, ermsMax);
    setRoundTicks(stedY_, 0, stedMax);
    addBoundaryLines(errorsChart_, errorsX_, ermsY_);
    moveMarkers();
}

void TimelineDock::moveMarkers() {
    const double x = std::clamp(current_, 0, std::max(0, frames_ - 1));
    weightsMarker_->replace(QList<QPointF>{{x, weightsY_->min()}, {x, weightsY_->max()}});
    errorsMarker_->replace(QList<QPointF>{{x, ermsY_->min()}, {x, ermsY_->max()}});
}

}  // namespace studio
