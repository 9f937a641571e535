#pragma once
// The decomposition settings, one widget per row of the settings table (decompose/settings_schema.h)
// in its group, persisted by the table's string forms; the Decompose button, the progress of the
// running decomposition with its Cancel button, and whether the current result is up to date.
#include <QDockWidget>
#include <vector>

#include "sparsedg/decompose/decomposition.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSettings;
class QSpinBox;

namespace sdg {
struct Setting;
}

namespace studio {

class JobProgressWidget;

class SettingsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit SettingsDock(QWidget* parent = nullptr);

    sdg::DecompositionSettings settings() const;
    void setSettings(const sdg::DecompositionSettings& settings);
    // QSettings keys "decomposition/<id>"; a value this version cannot read keeps the current one.
    void restore(const QSettings& store);
    void save(QSettings& store) const;

    void setDecomposeEnabled(bool enabled);
    void setStatus(const QString& text, bool warning);
    QString status() const;
    JobProgressWidget* progress() const { return progress_; }
    QPushButton* decomposeButton() const { return decompose_; }

    // For tests and scripted runs (every setting's widget is also found by objectName "<id>Box").
    QComboBox* methodBox() const;
    QSpinBox* componentsBox() const;
    QSpinBox* iterationsBox() const;

signals:
    void settingsChanged();
    void decomposeRequested();

private:
    // A setting shown in the dock and its widget (QSpinBox, QDoubleSpinBox, QCheckBox or QComboBox).
    struct Field {
        const sdg::Setting* setting;
        QWidget* widget;
    };
    QWidget* createWidget(const sdg::Setting& setting, QWidget* parent);
    void updateDependentWidgets();
    void readWidget(const Field& field, sdg::DecompositionSettings& settings) const;
    void showValue(const Field& field, const sdg::DecompositionSettings& settings);

    sdg::DecompositionSettings hidden_;  // the settings without a widget (kept from setSettings)
    std::vector<Field> fields_;
    QPushButton* paperMode_;
    QPushButton* decompose_;
    QLabel* status_;
    JobProgressWidget* progress_;
};

}  // namespace studio
