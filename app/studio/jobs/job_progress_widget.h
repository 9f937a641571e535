#pragma once
// A progress bar with a text ("Iteration 3 / 10, objective 1234.5") and a Cancel button that
// follows one BackgroundJob: visible while it runs, hidden afterwards.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace studio {

class BackgroundJob;

class JobProgressWidget : public QWidget {
    Q_OBJECT
public:
    // Rows: the text above the bar and Cancel (a dock's); Row: all three on one line, the text
    // elided to its room (a status bar's, which stays one line high).
    enum class Layout { Rows, Row };
    explicit JobProgressWidget(QWidget* parent = nullptr, Layout layout = Layout::Rows);
    // Follows `job` (several jobs may be followed one after the other or together).
    void follow(BackgroundJob* job);
    QPushButton* cancelButton() const { return cancel_; }
    QString text() const;

private:
    void onProgress(const QString& stage, int step, int total, double objective, const QString& message);

    QLabel* label_;
    QProgressBar* bar_;
    QPushButton* cancel_;
    BackgroundJob* current_ = nullptr;
};

// "Iteration 3 / 10, objective 1234.5" and the like, for a progress report of the core.
QString describeProgress(const QString& stage, int step, int total, double objective, const QString& message);

}  // namespace studio
