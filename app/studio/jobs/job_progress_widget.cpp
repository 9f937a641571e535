#include "jobs/job_progress_widget.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "jobs/background_job.h"

namespace studio {

QString describeProgress(const QString& stage, int step, int total, double objective, const QString& message) {
    QString text;
    if (stage == QLatin1String("iteration")) {
        text = QObject::tr("Iteration %1").arg(step);
        if (total > 0) text += QStringLiteral(" / %1").arg(total);
        text += QObject::tr(", objective %1").arg(objective, 0, 'g', 6);
        if (!message.isEmpty()) text += QStringLiteral(" (%1)").arg(message);  // e.g. which lambda is tried
        return text;
    }
    static const std::pair<const char*, const char*> names[] = {
        {"loading", QT_TRANSLATE_NOOP("studio", "Loading frames")},
        {"preprocess", QT_TRANSLATE_NOOP("studio", "Pre-processing")},
        {"geodesics", QT_TRANSLATE_NOOP("studio", "Geodesic distances")},
        {"features", QT_TRANSLATE_NOOP("studio", "Deformation gradients")},
        {"init", QT_TRANSLATE_NOOP("studio", "Initialising components")},
        {"lambda", QT_TRANSLATE_NOOP("studio", "Choosing lambda by validation")},
        {"analysis", QT_TRANSLATE_NOOP("studio", "Reproducing frames")},
    };
    text = stage;
    for (const auto& [key, name] : names) {
        if (stage == QLatin1String(key)) text = QObject::tr(name);
    }
    if (text.isEmpty()) text = QObject::tr("Working");
    if (total > 0) text += QStringLiteral(" %1 / %2").arg(step).arg(total);
    if (!message.isEmpty() && stage != QLatin1String("analysis")) text += QStringLiteral(" (%1)").arg(message);
    return text;
}

JobProgressWidget::JobProgressWidget(QWidget* parent, Layout layout) : QWidget(parent) {
    label_ = new QLabel(this);
    label_->setObjectName(QStringLiteral("progressLabel"));
    label_->setWordWrap(layout == Layout::Rows);
    bar_ = new QProgressBar(this);
    bar_->setObjectName(QStringLiteral("progressBar"));
    bar_->setTextVisible(true);
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("cancelButton"));
    if (layout == Layout::Row) {
        // The text takes what the bar leaves; nothing wraps.
        label_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        label_->setMinimumWidth(120);
        bar_->setMaximumHeight(label_->fontMetrics().height() + 6);
        cancel_->setMaximumHeight(label_->fontMetrics().height() + 6);
        auto* row = new QHBoxLayout(this);
        row->setContentsMargins(0, 0, 0, 0);
        row->addWidget(label_, 1);
        row->addWidget(bar_, 1);
        row->addWidget(cancel_);
    } else {
        auto* row = new QHBoxLayout;
        row->setContentsMargins(0, 0, 0, 0);
        row->addWidget(bar_, 1);
        row->addWidget(cancel_);
        auto* rows = new QVBoxLayout(this);
        rows->setContentsMargins(0, 0, 0, 0);
        rows->addWidget(label_);
        rows->addLayout(row);
    }
    connect(cancel_, &QPushButton::clicked, this, [this]() {
        if (current_) current_->cancel();
        label_->setText(tr("Cancelling..."));
    });
    setVisible(false);
}

QString JobProgressWidget::text() const { return label_->text(); }

void JobProgressWidget::follow(BackgroundJob* job) {
    connect(job, &BackgroundJob::started, this, [this, job](const QString& title) {
        current_ = job;
        label_->setText(title);
        bar_->setRange(0, 0);  // busy until the first report
        setVisible(true);
    });
    connect(job, &BackgroundJob::progress, this, [this, job](const QString& stage, int step, int total, double objective, const QString& message) {
        if (current_ == job) onProgress(stage, step, total, objective, message);
    });
    connect(job, &BackgroundJob::finished, this, [this, job]() {
        if (current_ != job) return;
        current_ = nullptr;
        setVisible(false);
    });
}

void JobProgressWidget::onProgress(const QString& stage, int step, int total, double objective, const QString& message) {
    label_->setText(describeProgress(stage, step, total, objective, message));
    if (total > 0) {
        bar_->setRange(0, total);
        bar_->setValue(std::min(step, total));
    } else {
        bar_->setRange(0, 0);
    }
}

}  // namespace studio
