#include "docks/component_dock.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>
#include <set>

#include "docks/component_model.h"
#include "docks/wheel_guard.h"
#include "document/document.h"
#include "document/weight_range.h"

namespace studio {

ComponentDock::ComponentDock(Document* document, ComponentModel* model, QWidget* parent)
    : QDockWidget(tr("Components"), parent), document_(document), model_(model) {
    setObjectName(QStringLiteral("componentDock"));
    auto* body = new QWidget(this);

    table_ = new QTableView(body);
    table_->setObjectName(QStringLiteral("componentTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->verticalHeader()->setVisible(false);
    table_->verticalHeader()->setDefaultSectionSize(22);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(ComponentModel::WeightColumn, QHeaderView::Stretch);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setMinimumWidth(430);
    table_->setAlternatingRowColors(true);

    current_ = new QLabel(tr("No component selected"), body);
    slider_ = new QSlider(Qt::Horizontal, body);
    slider_->setObjectName(QStringLiteral("weightSlider"));
    slider_->setRange(static_cast<int>(kMinWeight * kSliderScale),
                      static_cast<int>(kMaxWeight * kSliderScale));
    slider_->setTickPosition(QSlider::TicksBelow);
    slider_->setTickInterval(kSliderScale / 2);
    spin_ = new QDoubleSpinBox(body);
    spin_->setObjectName(QStringLiteral("weightSpin"));
    spin_->setRange(kMinWeight, kMaxWeight);
    spin_->setDecimals(2);
    spin_->setSingleStep(0.05);
    spin_->setKeyboardTracking(false);  // a typed value is one edit (one undo step), not one per key
    reset_ = new QPushButton(tr("Reset pose"), body);
    reset_->setObjectName(QStringLiteral("resetWeightsButton"));
    reset_->setToolTip(tr("All weights to 0 and no local edits: the rest pose (frame 0)"));
    clearEdits_ = new QPushButton(tr("Clear local edits"), body);
    clearEdits_->setObjectName(QStringLiteral("clearLocalEditsButton"));
    clearEdits_->setToolTip(tr("Remove the Drag tool's local edits; the weights stay"));
    clearEdits_->setEnabled(false);
    fromFrame_ = new QPushButton(tr("Weights from frame"), body);
    fromFrame_->setObjectName(QStringLiteral("weightsFromFrameButton"));
    fromFrame_->setToolTip(tr("Set every weight to its value in the current frame"));

    logColours_ = new QCheckBox(tr("Show small magnitudes (log colours, 3 decades)"), body);
    logColours_->setObjectName(QStringLiteral("logColoursBox"));
    logColours_->setToolTip(tr("Colour the selected component's magnitude on a logarithmic scale from 1/1000 of its peak "
                               "(yellow) through 1 % (red) to the peak (blue), so that small magnitudes outside its "
                               "main region show; below 1/1000, grey"));

    auto* weightRow = new QHBoxLayout;
    weightRow->addWidget(slider_, 1);
    weightRow->addWidget(spin_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(reset_);
    buttons->addWidget(clearEdits_);
    buttons->addWidget(fromFrame_);
    auto* layout = new QVBoxLayout(body);
    layout->addWidget(table_, 1);
    layout->addWidget(logColours_);
    showMotion_ = new QCheckBox(tr("Show what moved (edited pose coloured by distance from the rest)"), body);
    showMotion_->setObjectName(QStringLiteral("showMotionBox"));
    showMotion_->setToolTip(tr("Colour the edited pose by how far each vertex moved from the rest pose (share of the "
                               "bounding-box diagonal): what a slider or a drag moved, leaks included"));
    layout->addWidget(showMotion_);
    layout->addWidget(current_);
    layout->addLayout(weightRow);
    layout->addLayout(buttons);
    setWidget(body);

    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &ComponentDock::onCurrentChanged);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this]() { emit selectionChanged(selectedComponents()); });
    connect(model_, &QAbstractItemModel::modelReset, this, [this]() {
        onCurrentChanged();
        emit selectionChanged(selectedComponents());
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int value) {
        const int k = currentComponent();
        if (k >= 0) document_->setWeight(k, static_cast<double>(value) / kSliderScale);
    });
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        const int k = currentComponent();
        if (k >= 0) document_->setWeight(k, value);
    });
    connect(document_, &Document::weightsChanged, this, [this](int k) {
        if (k < 0 || k == currentComponent()) showWeight();
    });
    connect(reset_, &QPushButton::clicked, this, &ComponentDock::resetWeightsRequested);
    connect(clearEdits_, &QPushButton::clicked, this, &ComponentDock::clearLocalEditsRequested);
    connect(fromFrame_, &QPushButton::clicked, this, &ComponentDock::weightsFromFrameRequested);
    connect(logColours_, &QCheckBox::toggled, this, &ComponentDock::logColoursToggled);
    connect(showMotion_, &QCheckBox::toggled, this, &ComponentDock::showMotionToggled);
    WheelGuard::install(this);
    onCurrentChanged();
}

int ComponentDock::currentComponent() const {
    const QModelIndex index = table_->selectionModel()->currentIndex();
    return index.isValid() ? index.row() : -1;
}

QList<int> ComponentDock::selectedComponents() const {
    std::set<int> rows;
    for (const QModelIndex& index : table_->selectionModel()->selectedRows()) rows.insert(index.row());
    return QList<int>(rows.begin(), rows.end());
}

void ComponentDock::selectComponent(int component) {
    if (component < 0 || component >= model_->rowCount()) {
        table_->selectionModel()->clear();
        return;
    }
    const QModelIndex index = model_->index(component, 0);
    table_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    table_->scrollTo(index);
}

void ComponentDock::onCurrentChanged() {
    const int k = currentComponent();
    const bool enabled = k >= 0;
    slider_->setEnabled(enabled);
    spin_->setEnabled(enabled);
    current_->setText(enabled ? tr("Weight of component %1").arg(k) : tr("Select a component to edit its weight"));
    const bool hasResult = document_->hasResult();
    reset_->setEnabled(hasResult);
    fromFrame_->setEnabled(hasResult);
    showWeight();
    emit currentComponentChanged(k);
}

void ComponentDock::showWeight() {
    const int k = currentComponent();
    const double w = k >= 0 && k < document_->weights().size() ? document_->weights()[k] : 0.0;
    const QSignalBlocker blockSlider(slider_), blockSpin(spin_);
    // Keep the slider where it is while it is being dragged to the same (rounded) value.
    const int sliderValue = static_cast<int>(std::lround(w * kSliderScale));
    if (slider_->value() != sliderValue) slider_->setValue(sliderValue);
    spin_->setValue(w);
}

void ComponentDock::setClearLocalEditsEnabled(bool enabled) { clearEdits_->setEnabled(enabled); }

}  // namespace studio
