#pragma once
// The decomposition parameters (method, K, d_min, d_max, lambda, iterations, rigid alignment),
// the Decompose button, the progress of the running decomposition with its Cancel button, and
// whether the current result is up to date.
#include <QDockWidget>

#include "sparsedg/model/decomposition.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSettings;
class QSpinBox;

namespace studio {

class JobProgressWidget;

class SettingsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit SettingsDock(QWidget* parent = nullptr);

    sdg::DecompositionSettings settings() const;
    void setSettings(const sdg::DecompositionSettings& settings);
    void restore(const QSettings& store);
    void save(QSettings& store) const;

    void setDecomposeEnabled(bool enabled);
    void setStatus(const QString& text, bool warning);
    QString status() const;
    JobProgressWidget* progress() const { return progress_; }
    QPushButton* decomposeButton() const { return decompose_; }

    // For tests and scripted runs.
    QComboBox* methodBox() const { return method_; }
    QSpinBox* componentsBox() const { return components_; }
    QSpinBox* iterationsBox() const { return iterations_; }

signals:
    void settingsChanged();
    void decomposeRequested();

private:
    sdg::DecompositionSettings hidden_;  // the fields without a widget (kept from setSettings)
    QComboBox* method_;
    QSpinBox* components_;
    QDoubleSpinBox* dMin_;
    QDoubleSpinBox* dMax_;
    QDoubleSpinBox* lambda_;
    QSpinBox* iterations_;
    QCheckBox* align_;
    // Beyond the paper (METHOD.md section 9, README "Better components").
    QComboBox* globalMotion_;
    QComboBox* rotationLifting_;
    QComboBox* stretch_;
    QComboBox* lambdaScaling_;
    QDoubleSpinBox* tolerance_;
    QSpinBox* threads_;
    QPushButton* paperMode_;
    QPushButton* decompose_;
    QLabel* status_;
    JobProgressWidget* progress_;
};

}  // namespace studio
