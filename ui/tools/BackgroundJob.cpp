#include "tools/BackgroundJob.h"

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

namespace sa::ui {

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
    stopAndWait();
}

bool BackgroundJob::start(Work work) {
    if (running()) return false;
    stop_ = std::make_shared<StopToken>();  // a token is set once: one per work
    done_->store(0);
    watcher_ = new QFutureWatcher<void>(this);
    connect(watcher_, &QFutureWatcher<void>::finished, this, [this, w = watcher_] {
        if (w != watcher_) return;  // a work stopped and waited for
        watcher_ = nullptr;
        w->deleteLater();
        emit finished();
    });
    // The work holds what it reads: the job may be stopped and started again meanwhile.
    future_ = QtConcurrent::run([this, work = std::move(work), stop = stop_, done = done_] {
        work(*stop, [this, &done](std::size_t n) {
            done->store(n);
            reportProgress();
        });
    });
    watcher_->setFuture(future_);
    return true;
}

void BackgroundJob::reportProgress() {
    if (progressPending_.exchange(true)) return;  // one report on its way is enough
    QMetaObject::invokeMethod(
        this,
        [this] {
            progressPending_ = false;
            emit progressed();
        },
        Qt::QueuedConnection);
}

void BackgroundJob::requestStop() {
    if (stop_) stop_->request();
}

void BackgroundJob::stopAndWait() {
    requestStop();
    future_.waitForFinished();
    if (watcher_ != nullptr) {
        watcher_->disconnect(this);
        watcher_->deleteLater();
        watcher_ = nullptr;
    }
}

}  // namespace sa::ui
