#pragma once
// The held-out protocol (docs/method.md section 8, the paper's figure 13) for a list of K on both
// methods, in the background: a table that fills row by row and two plots, E_rms and STED
// against K, one curve per method.
#include <QWidget>
#include <memory>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/held_out_evaluation.h"
#include "sparsedg/core/mesh.h"

class QChart;
class QChartView;
class QLineEdit;
class QLineSeries;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QValueAxis;

namespace studio {

class BackgroundJob;
class JobProgressWidget;

class EvaluationWindow : public QWidget {
    Q_OBJECT
public:
    explicit EvaluationWindow(QWidget* parent = nullptr);
    ~EvaluationWindow() override;

    void setInput(std::shared_ptr<const sdg::MeshSequence> sequence, const QString& folder,
                  const sdg::DecompositionSettings& settings);
    void run();

    BackgroundJob* job() const { return job_; }
    QLineEdit* componentList() const { return ks_; }
    QSpinBox* trainEveryBox() const { return trainEvery_; }
    const std::vector<sdg::EvaluationRow>& rows() const { return rows_; }

signals:
    void errorReported(const QString& title, const QString& message);
    void rowAdded(int row);  // the table row of a method and K (per-sequence rows follow it)

private:
    struct Mailbox;
    void collectRows();
    void addRow(const sdg::EvaluationRow& row);
    void replot();

    BackgroundJob* job_;
    JobProgressWidget* progress_;
    std::shared_ptr<Mailbox> mailbox_;
    std::shared_ptr<const sdg::MeshSequence> sequence_;
    QString folder_;
    sdg::DecompositionSettings settings_;
    std::vector<sdg::EvaluationRow> rows_;
    QLineEdit* ks_;
    QSpinBox* trainEvery_;
    QPushButton* run_;
    QTableWidget* table_;
    QChart* ermsChart_;
    QChart* stedChart_;
};

// "5, 10 20" -> {5, 10, 20}; empty on a malformed list.
std::vector<int> parseComponentList(const QString& text);

}  // namespace studio
