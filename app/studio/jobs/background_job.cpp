#include "jobs/background_job.h"

#include <QMetaObject>
#include <QThreadPool>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>

#include "sparsedg/core/errors.h"

namespace studio {

// What the worker and the GUI thread share. `owner` is cleared (on the GUI thread, under the
// mutex) when the job is destroyed or restarted; the worker posts only while it is set.
struct BackgroundJob::Shared {
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    BackgroundJob* owner = nullptr;
    // Worker-side throttling of progress reports.
    std::string lastStage;
    std::chrono::steady_clock::time_point lastPost{};
};

namespace {

using SharedPtr = std::shared_ptr<BackgroundJob::Shared>;

// Runs `call(job)` on the GUI thread if the job still owns this shared state by then.
template <typename Call>
void post(const SharedPtr& shared, Call call) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    if (!shared->owner) return;
    QMetaObject::invokeMethod(
        shared->owner,
        [shared, call]() {
            BackgroundJob* job = nullptr;
            {
                std::lock_guard<std::mutex> innerLock(shared->mutex);
                job = shared->owner;
            }
            if (job) call(*job);
        },
        Qt::QueuedConnection);
}

}  // namespace

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}
BackgroundJob::BackgroundJob(QThreadPool* pool, QObject* parent) : QObject(parent), pool_(pool) {}

BackgroundJob::~BackgroundJob() {
    if (shared_) {
        shared_->cancel = true;
        std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->owner = nullptr;
    }
}

bool BackgroundJob::cancelRequested() const { return shared_ && shared_->cancel; }

void BackgroundJob::cancel() {
    if (!running_ || !shared_) return;
    // The core stops at its next progress report, which can be a whole solver iteration away
    // (tens of seconds on large meshes). The job does not wait for it: it detaches from the
    // worker now, so nothing it computes is delivered, and reports the cancellation at once.
    shared_->cancel = true;
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->owner = nullptr;
    }
    running_ = false;
    const quint64 generation = ++generation_;
    QMetaObject::invokeMethod(
        this,
        [this, generation]() {
            if (generation != generation_) return;  // a new job started meanwhile
            emit cancelled();
            emit finished();
        },
        Qt::QueuedConnection);
}

void BackgroundJob::start(const QString& title, Work work) {
    if (shared_) {  // detach from a previous job (running or not)
        shared_->cancel = true;
        std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->owner = nullptr;
    }
    shared_ = std::make_shared<Shared>();
    shared_->owner = this;
    ++generation_;
    running_ = true;
    title_ = title;
    emit started(title);

    SharedPtr shared = shared_;
    // The finishing calls reset `running_` before anything else so that handlers may start again.
    auto finish = [](BackgroundJob& job, auto&& emitOutcome) {
        job.running_ = false;
        emitOutcome(job);
        emit job.finished();
    };
    (pool_ ? pool_ : QThreadPool::globalInstance())->start([shared, work = std::move(work), finish]() {
        sdg::ProgressCallback callback = [shared](const sdg::ProgressInfo& info) {
            if (shared->cancel) return false;
            if (info.pollOnly) return true;
            const auto now = std::chrono::steady_clock::now();
            const bool stageChanged = info.stage != shared->lastStage;
            const bool last = info.total > 0 && info.step >= info.total;
            if (stageChanged || last || now - shared->lastPost >= std::chrono::milliseconds(50)) {
                shared->lastStage = info.stage;
                shared->lastPost = now;
                const QString stage = QString::fromStdString(info.stage);
                const QString message = QString::fromStdString(info.message);
                const int step = info.step, total = info.total;
                const double objective = info.objective;
                post(shared, [=](BackgroundJob& job) { emit job.progress(stage, step, total, objective, message); });
            }
            return !shared->cancel;
        };
        try {
            Continuation continuation = work(callback);
            if (shared->cancel) {
                post(shared, [finish](BackgroundJob& job) { finish(job, [](BackgroundJob& j) { emit j.cancelled(); }); });
                return;
            }
            post(shared, [finish, continuation](BackgroundJob& job) {
                QString error;
                try {
                    if (continuation) continuation();
                } catch (const std::exception& e) {
                    error = QString::fromStdString(e.what());
                }
                if (error.isEmpty()) {
                    finish(job, [](BackgroundJob& j) { emit j.succeeded(); });
                } else {
                    finish(job, [error](BackgroundJob& j) { emit j.failed(error); });
                }
            });
        } catch (const sdg::Cancelled&) {
            post(shared, [finish](BackgroundJob& job) { finish(job, [](BackgroundJob& j) { emit j.cancelled(); }); });
        } catch (const std::exception& e) {
            const QString message = QString::fromStdString(e.what());
            post(shared, [finish, message](BackgroundJob& job) {
                finish(job, [message](BackgroundJob& j) { emit j.failed(message); });
            });
        } catch (...) {
            post(shared, [finish](BackgroundJob& job) {
                finish(job, [](BackgroundJob& j) { emit j.failed(QStringLiteral("unknown error")); });
            });
        }
    });
}

}  // namespace studio

namespace studio {

int BackgroundJob::activeWorkers() { return QThreadPool::globalInstance()->activeThreadCount(); }

}  // namespace studio
