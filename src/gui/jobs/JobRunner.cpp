#include "gui/jobs/JobRunner.h"

#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "gui/app/EditorContext.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPointer>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <chrono>

namespace {
long long nowMs() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
}  // namespace

JobRunner::JobRunner(EditorContext* context, QObject* parent)
    : QObject(parent),
      context_(context),
      cancel_(std::make_shared<std::atomic<bool>>(false)),
      lastProgressMs_(std::make_shared<std::atomic<long long>>(0)) {
    connect(&watcher_, &QFutureWatcherBase::finished, this, &JobRunner::stepEnded);
}

JobRunner::~JobRunner() {
    cancel_->store(true);
    watcher_.waitForFinished();
    if (running_)
        for (qint64 id : marked_) context_->setBusy(id, false);  // marked_ is empty without a context
}

std::shared_ptr<FWRoot> JobRunner::copySetup(FWSerializable* member, const QString& label) {
    auto* root = member ? dynamic_cast<FWRoot*>(member->root()) : nullptr;
    if (!root) throw FWError("'" + (member ? member->name().toStdString() : std::string()) + "' is not part of a setup");
    std::unique_ptr<FWRoot> copy = FWSetupFile::fromXml(FWSetupFile::toXml(*root), label);
    FWSetupFile::dataFromBytes(*copy, FWSetupFile::toData(*root), label);
    return std::shared_ptr<FWRoot>(std::move(copy));
}

bool JobRunner::start(Job job) {
    if (running_) {
        if (context_) context_->showStatus(tr("%1: another run is still going").arg(job.title));
        return false;
    }
    // A step cancelled with DropResult may still be finishing: it stops at
    // its next check of the flag.
    watcher_.waitForFinished();
    job_ = std::move(job);
    // Busy marks are a set, not counters: mark (and later free) only what
    // no other job has marked already.
    marked_.clear();
    for (qint64 id : job_.busy) {
        FWSerializable* o = context_ ? context_->findById(id) : nullptr;
        if (o && !context_->isBusy(o)) {
            context_->setBusy(id, true);
            marked_.push_back(id);
        }
    }
    running_ = true;
    ++serial_;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    progressIntervalMs_ = std::max(1, job_.progressIntervalMs);
    emit started(job_.title);
    runStep();
    return true;
}

void JobRunner::runStep() {
    const Step step = job_.step;
    std::shared_ptr<std::atomic<bool>> cancel = cancel_;
    watcher_.setFuture(QtConcurrent::run([step, cancel]() {
        Outcome outcome;
        try {
            outcome.delivery = step(*cancel);
        } catch (const FWError& e) {
            outcome.error = QString::fromStdString(e.what());
            outcome.failure = std::make_shared<FWError>(e);
        } catch (const std::exception& e) {
            outcome.error = QString::fromLocal8Bit(e.what());
        }
        return outcome;
    }));
}

void JobRunner::reportProgress(int done, double value) {
    const long long now = nowMs();
    if (now - lastProgressMs_->load(std::memory_order_relaxed) < progressIntervalMs_.load(std::memory_order_relaxed))
        return;
    lastProgressMs_->store(now, std::memory_order_relaxed);
    const unsigned serial = serial_.load();
    QPointer<JobRunner> self(this);
    QMetaObject::invokeMethod(
        this,
        [self, serial, done, value] {
            if (self && self->running_ && self->serial_ == serial && !self->cancelRequested())
                emit self->progress(done, value);
        },
        Qt::QueuedConnection);
}

void JobRunner::cancel() {
    if (!running_) return;
    cancel_->store(true, std::memory_order_relaxed);
    if (job_.cancel == Cancel::DropResult) end(false, tr("%1 cancelled").arg(job_.title));
}

void JobRunner::waitForStep() {
    watcher_.waitForFinished();
    stepEnded();
}

bool JobRunner::waitUntilIdle(int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (running_ && clock.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (running_) QThread::msleep(1);
    }
    return !running_;
}

void JobRunner::stepEnded() {
    // The future, not the watcher: the watcher learns of the end only when
    // its event arrives (waitForStep comes first).
    const QFuture<Outcome> future = watcher_.future();
    if (!running_ || !future.isFinished() || future.isCanceled() || future.resultCount() == 0) return;
    const Outcome outcome = future.result();
    watcher_.setFuture(QFuture<Outcome>());  // delivered once, whoever asks
    if (!outcome.error.isEmpty()) {
        end(false, outcome.failure && context_ ? context_->errorText(*outcome.failure) : outcome.error);
        return;
    }
    try {
        if (outcome.delivery) outcome.delivery();
    } catch (const FWError& e) {
        end(false, context_ ? context_->errorText(e) : QString::fromStdString(e.what()));
        return;
    }
    if (!running_) return;  // the delivery ended the job
    if (!cancelRequested() && job_.another && job_.another()) {
        runStep();
        return;
    }
    end(true, QString());
}

void JobRunner::end(bool ok, const QString& message) {
    running_ = false;
    for (qint64 id : marked_) context_->setBusy(id, false);
    marked_.clear();
    emit finished(ok, message);
}
