#pragma once
// Runs one piece of core work on QThreadPool::globalInstance() without blocking the GUI thread.
// The work gets an sdg::ProgressCallback: its reports reach the GUI thread as queued calls (at most
// every 50 ms, plus every change of stage), and it returns false once cancel() was called, so the
// core throws sdg::Cancelled. The work returns a continuation that runs on the GUI thread only if
// the job succeeded and was not cancelled: that is where results are handed over, so a cancelled
// or failed job never touches what the application shows. Cancel does not wait for the core: the
// job detaches at once and the worker ends at the core's next progress report.
#include <QObject>

class QThreadPool;
#include <QString>
#include <functional>
#include <memory>

#include "sparsedg/core/progress.h"

namespace studio {

class BackgroundJob : public QObject {
    Q_OBJECT
public:
    using Continuation = std::function<void()>;
    using Work = std::function<Continuation(const sdg::ProgressCallback& progress)>;

    explicit BackgroundJob(QObject* parent = nullptr);
    // On `pool` instead of the global one (it must outlive the job's workers; a pool of its own
    // keeps detached workers from queueing the next job behind them).
    BackgroundJob(QThreadPool* pool, QObject* parent);
    // Cancels a running job and detaches from it: its results are dropped.
    ~BackgroundJob() override;

    // Starts `work`. A job still running is cancelled and detached first (its outcome is dropped).
    void start(const QString& title, Work work);
    // Stops the running job: the work is asked to stop at its next progress report and is
    // detached at once (its outcome is dropped); cancelled() follows from the event loop.
    void cancel();
    // Workers still running on the pool (detached ones included).
    static int activeWorkers();
    bool isRunning() const { return running_; }
    bool cancelRequested() const;
    QString title() const { return title_; }

signals:
    void started(const QString& title);
    void progress(const QString& stage, int step, int total, double objective, const QString& message);
    void succeeded();
    void cancelled();
    void failed(const QString& message);
    void finished();  // after succeeded, cancelled or failed

public:
    struct Shared;  // the state shared with the worker (defined in the .cpp)

private:
    std::shared_ptr<Shared> shared_;
    QThreadPool* pool_ = nullptr;  // null: QThreadPool::globalInstance()
    bool running_ = false;
    quint64 generation_ = 0;
    QString title_;
};

}  // namespace studio
