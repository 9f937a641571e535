#include "window/evaluation_window.h"

#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "jobs/background_job.h"
#include "jobs/job_progress_widget.h"

namespace studio {

// Rows computed by the worker, collected by the GUI thread on each progress report.
struct EvaluationWindow::Mailbox {
    std::mutex mutex;
    std::vector<sdg::EvaluationRow> rows;
};

std::vector<int> parseComponentList(const QString& text) {
    std::vector<int> ks;
    const QStringList parts = text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
    for (const QString& part : parts) {
        bool ok = false;
        const int k = part.toInt(&ok);
        if (!ok || k < 1) return {};
        ks.push_back(k);
    }
    std::sort(ks.begin(), ks.end());
    ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
    return ks;
}

namespace {

QChart* makeChart(const QString& title, const QString& yTitle) {
    auto* chart = new QChart;
    chart->setTitle(title);
    auto* x = new QValueAxis(chart);
    x->setTitleText(QObject::tr("K (components)"));
    x->setLabelFormat(QStringLiteral("%d"));
    auto* y = new QValueAxis(chart);
    y->setTitleText(yTitle);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    chart->legend()->setAlignment(Qt::AlignBottom);
    return chart;
}

// The error columns (E_rms, KG, STED, STED_s, STED_t) of a row of the set or of one sequence.
template <typename Errors>
QStringList errorCells(const Errors& e) {
    return {QString::number(e.erms, 'f', 4), QString::number(e.kg, 'f', 3), QString::number(e.sted, 'g', 4),
            QString::number(e.stedSpatial, 'g', 4), QString::number(e.stedTemporal, 'g', 4)};
}

}  // namespace

EvaluationWindow::EvaluationWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
    setObjectName(QStringLiteral("evaluationWindow"));
    setWindowTitle(tr("Evaluate - SparseDG Studio"));
    resize(1100, 700);
    job_ = new BackgroundJob(this);
    progress_ = new JobProgressWidget(this);
    progress_->follow(job_);
    mailbox_ = std::make_shared<Mailbox>();

    ks_ = new QLineEdit(QStringLiteral("5, 10, 20"), this);
    ks_->setObjectName(QStringLiteral("componentList"));
    ks_->setToolTip(tr("The numbers of components K to evaluate, separated by commas"));
    trainEvery_ = new QSpinBox(this);
    trainEvery_->setObjectName(QStringLiteral("trainEveryBox"));
    trainEvery_->setRange(2, 1000);
    trainEvery_->setValue(10);
    trainEvery_->setToolTip(tr("Frames 0, n, 2n, ... train; the others are held out and fitted"));
    run_ = new QPushButton(tr("Run"), this);
    run_->setObjectName(QStringLiteral("runEvaluationButton"));

    auto* form = new QFormLayout;
    form->addRow(tr("K"), ks_);
    form->addRow(tr("Train on every n-th frame, n ="), trainEvery_);
    auto* top = new QHBoxLayout;
    top->addLayout(form, 1);
    top->addWidget(run_);

    const QStringList columns = {tr("Method"), tr("K"),       tr("E_rms"),      tr("KG"),     tr("STED"), tr("STED_s"),
                                 tr("STED_t"), tr("Support"), tr("Support 1%"), tr("Moving"), tr("Dead"), tr("Seconds")};
    table_ = new QTableWidget(0, static_cast<int>(columns.size()), this);
    table_->setObjectName(QStringLiteral("evaluationTable"));
    table_->setHorizontalHeaderLabels(columns);
    // Locality of the training decomposition (sparsedg/evaluation/locality.h).
    table_->horizontalHeaderItem(8)->setToolTip(tr("Mean share of elements where a component reaches 1 % of its peak"));
    table_->horizontalHeaderItem(9)->setToolTip(
        tr("Mean share of vertices that a component alone at weight 1 moves by more than 1 % of the diagonal (live components)"));
    table_->horizontalHeaderItem(10)->setToolTip(tr("Components that move no vertex by 1 % of the diagonal"));
    table_->horizontalHeaderItem(11)->setToolTip(tr("Wall time of the decomposition"));
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);  // 12 columns fit the window
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);

    ermsChart_ = makeChart(tr("E_rms of the held-out frames"), tr("E_rms"));
    stedChart_ = makeChart(tr("STED of the held-out frames"), tr("STED"));
    auto* ermsView = new QChartView(ermsChart_, this);
    auto* stedView = new QChartView(stedChart_, this);
    ermsView->setRenderHint(QPainter::Antialiasing);
    stedView->setRenderHint(QPainter::Antialiasing);
    auto* charts = new QSplitter(Qt::Horizontal, this);
    charts->addWidget(ermsView);
    charts->addWidget(stedView);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(charts);
    split->addWidget(table_);
    charts->setMinimumHeight(320);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    split->setSizes({430, 200});

    auto* note = new QLabel(tr("Errors on data centred and scaled so that the longest side of the bounding box is 1; each "
                               "reproduced frame is placed at the centroid of the frame it reproduces. "
                               "For sets of poses rather than sequences, STED_t has no meaning."),
                            this);
    note->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(split, 1);
    layout->addWidget(note);
    layout->addWidget(progress_);

    connect(run_, &QPushButton::clicked, this, &EvaluationWindow::run);
    connect(job_, &BackgroundJob::progress, this, &EvaluationWindow::collectRows);
    connect(job_, &BackgroundJob::finished, this, [this]() {
        collectRows();
        run_->setEnabled(true);
    });
    connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
        emit errorReported(tr("Evaluation failed"), tr("The evaluation of %1 failed:\n%2").arg(QDir::toNativeSeparators(folder_), message));
    });
}

EvaluationWindow::~EvaluationWindow() { job_->cancel(); }

void EvaluationWindow::setInput(std::shared_ptr<const sdg::MeshSequence> sequence, const QString& folder,
                                const sdg::DecompositionSettings& settings) {
    sequence_ = std::move(sequence);
    folder_ = folder;
    settings_ = settings;
    setWindowTitle(tr("Evaluate on %1 - SparseDG Studio").arg(QFileInfo(folder).fileName()));
}

void EvaluationWindow::run() {
    if (!sequence_) return;
    const std::vector<int> ks = parseComponentList(ks_->text());
    if (ks.empty()) {
        emit errorReported(tr("Evaluation"), tr("\"%1\" is not a list of positive numbers of components.").arg(ks_->text()));
        return;
    }
    rows_.clear();
    table_->setRowCount(0);
    replot();
    sdg::EvaluationSettings evaluation;
    evaluation.trainEvery = trainEvery_->value();
    evaluation.componentCounts = ks;
    evaluation.base = settings_;
    mailbox_ = std::make_shared<Mailbox>();
    std::shared_ptr<Mailbox> mailbox = mailbox_;
    std::shared_ptr<const sdg::MeshSequence> input = sequence_;
    run_->setEnabled(false);
    job_->start(tr("Evaluating K = %1 on both methods").arg(ks_->text()),
                [input, evaluation, mailbox](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
                    sdg::evaluateHeldOut(*input, evaluation, progress, [mailbox](const sdg::EvaluationRow& row) {
                        std::lock_guard<std::mutex> lock(mailbox->mutex);
                        mailbox->rows.push_back(row);
                    });
                    return {};  // the rows are collected on `finished`
                });
}

void EvaluationWindow::collectRows() {
    std::vector<sdg::EvaluationRow> fresh;
    {
        std::lock_guard<std::mutex> lock(mailbox_->mutex);
        fresh.swap(mailbox_->rows);
    }
    for (const sdg::EvaluationRow& row : fresh) addRow(row);
    if (!fresh.empty()) replot();
}

void EvaluationWindow::addRow(const sdg::EvaluationRow& row) {
    rows_.push_back(row);
    const int r = table_->rowCount();
    table_->insertRow(r);
    const QStringList cells = QStringList{
        row.method == sdg::Method::Vertex ? tr("vertex SPLOCS") : tr("deformation gradients"),
        QString::number(row.components),
    } + errorCells(row) + QStringList{
        QStringLiteral("%1 %").arg(100.0 * row.support, 0, 'f', 1),
        QStringLiteral("%1 %").arg(100.0 * row.support1pct, 0, 'f', 1),
        std::isnan(row.movingShare) ? tr("all dead") : QStringLiteral("%1 %").arg(100.0 * row.movingShare, 0, 'f', 1),
        QString::number(row.dead),
        // Three significant digits: small decompositions take milliseconds (one decimal showed 0.0).
        row.seconds < 100 ? QString::number(row.seconds, 'g', 3) : QString::number(row.seconds, 'f', 0),
    };
    for (int c = 0; c < cells.size(); ++c) table_->setItem(r, c, new QTableWidgetItem(cells[c]));
    // Several sequences: the row's errors are over the set (STED_s, STED_t frame-weighted); each
    // sequence's own follow it, indented and grey, in the error columns.
    for (const sdg::SequenceErrors& e : row.sequences) {
        const int s = table_->rowCount();
        table_->insertRow(s);
        const QString name = QString::fromStdString(e.name);
        const QStringList sequenceCells = QStringList{
            QStringLiteral("    %1 (%2 test frames)").arg(name).arg(e.frames),
            QString::number(row.components),
        } + errorCells(e);
        for (int c = 0; c < table_->columnCount(); ++c) {
            auto* item = new QTableWidgetItem(c < sequenceCells.size() ? sequenceCells[c] : QString());
            item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
            item->setToolTip(tr("Sequence %1 alone: its held-out frames, STED_t within it").arg(name));
            table_->setItem(s, c, item);
        }
    }
    emit rowAdded(r);
}

void EvaluationWindow::replot() {
    for (QChart* chart : {ermsChart_, stedChart_}) {
        chart->removeAllSeries();
        auto* x = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
        auto* y = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
        double kMax = 1, vMax = 0;
        for (sdg::Method method : {sdg::Method::DeformationGradient, sdg::Method::Vertex}) {
            auto* line = new QLineSeries(chart);
            line->setName(method == sdg::Method::Vertex ? tr("vertex SPLOCS") : tr("deformation gradients"));
            line->setPointsVisible(true);
            std::vector<std::pair<int, double>> points;
            for (const sdg::EvaluationRow& row : rows_) {
                if (row.method != method) continue;
                points.emplace_back(row.components, chart == ermsChart_ ? row.erms : row.sted);
            }
            std::sort(points.begin(), points.end());
            for (const auto& [k, v] : points) {
                line->append(k, v);
                kMax = std::max(kMax, static_cast<double>(k));
                vMax = std::max(vMax, v);
            }
            chart->addSeries(line);
            line->attachAxis(x);
            line->attachAxis(y);
        }
        x->setRange(0, kMax * 1.05);
        x->applyNiceNumbers();  // ticks at round K values, so that the labels are exact
        y->setRange(0, vMax > 0 ? vMax * 1.1 : 1.0);
        y->applyNiceNumbers();
    }
}

}  // namespace studio
