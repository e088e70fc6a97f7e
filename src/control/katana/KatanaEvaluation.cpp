#include "control/katana/KatanaEvaluation.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

REGISTER_SERIALIZABLE(KatanaEvaluation, FWConnectorClass)

namespace {
// Calls without an observation after which the device counts as gone (2 s).
constexpr int silentCallsTolerated = 50;
// How long the arm may take to reach its home pose before the first target.
constexpr double homingSeconds = 20;

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// One control call with the dead-device rule of every run.
void stepChecked(KatanaBaseModel& arm, int& silentCalls, int target) {
    arm.step();
    silentCalls = arm.lastStepObserved() ? 0 : silentCalls + 1;
    if (silentCalls > silentCallsTolerated || !arm.isOperational())
        throw FWError("the evaluation stopped at target " + std::to_string(target + 1) + ": " +
                          arm.status().toStdString(),
                      arm.errorLocation());
}
}  // namespace

KatanaEvaluation::KatanaEvaluation(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

void KatanaEvaluation::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("KatanaEvaluation")) == ARCHIVE_OK) {
        int targets = targetCount_, patience = patienceDecisions_;
        bool fixed = fixedInterval_;
        qint64 seed = targetSeed_;
        double move = moveSeconds_, perTarget = secondsPerTarget_, tolerance = toleranceMillimetres_;
        double progress = progressMillimetres_;
        archive.synchronize(QStringLiteral("targetCount"), targets, FWParameterOptions::range(1, maximumTargetCount));
        archive.synchronize(QStringLiteral("targetSeed"), seed);
        archive.synchronize(QStringLiteral("moveSeconds"), move, FWParameterOptions::range(0.01, 60));
        archive.synchronize(QStringLiteral("secondsPerTarget"), perTarget, FWParameterOptions::range(0.1, 3600));
        archive.synchronize(QStringLiteral("toleranceMillimetres"), tolerance, FWParameterOptions::range(0, 1000));
        archive.synchronize(QStringLiteral("progressMillimetres"), progress, FWParameterOptions::range(0, 1000));
        archive.synchronize(QStringLiteral("patienceDecisions"), patience, FWParameterOptions::range(1, 1000));
        archive.synchronize(QStringLiteral("fixedInterval"), fixed);
        archive.closeSection();
        if (archive.isLoading()) {
            setTargetCount(targets);
            setTargetSeed(seed);
            setMoveSeconds(move);
            setSecondsPerTarget(perTarget);
            setToleranceMillimetres(tolerance);
            setProgressMillimetres(progress);
            setPatienceDecisions(patience);
            setFixedInterval(fixed);
        }
    }
}

void KatanaEvaluation::setTargetCount(int targets) {
    FWParameterCheck::inRange(*this, "targetCount", "the number of targets", targets, 1, maximumTargetCount);
    FWParameterCheck::assign(*this, targetCount_, targets);
}
void KatanaEvaluation::setTargetSeed(qint64 seed) { FWParameterCheck::assign(*this, targetSeed_, seed); }
void KatanaEvaluation::setMoveSeconds(double seconds) {
    FWParameterCheck::inRange(*this, "moveSeconds", "the move time", seconds, 0.01, 60);
    FWParameterCheck::assign(*this, moveSeconds_, seconds);
}
void KatanaEvaluation::setSecondsPerTarget(double seconds) {
    FWParameterCheck::inRange(*this, "secondsPerTarget", "the time per target", seconds, 0.1, 3600);
    FWParameterCheck::assign(*this, secondsPerTarget_, seconds);
}
void KatanaEvaluation::setToleranceMillimetres(double millimetres) {
    FWParameterCheck::inRange(*this, "toleranceMillimetres", "the tolerance", millimetres, 0, 1000);
    FWParameterCheck::assign(*this, toleranceMillimetres_, millimetres);
}
void KatanaEvaluation::setProgressMillimetres(double millimetres) {
    FWParameterCheck::inRange(*this, "progressMillimetres", "the least progress", millimetres, 0, 1000);
    FWParameterCheck::assign(*this, progressMillimetres_, millimetres);
}
void KatanaEvaluation::setPatienceDecisions(int decisions) {
    FWParameterCheck::inRange(*this, "patienceDecisions", "the patience", decisions, 1, 1000);
    FWParameterCheck::assign(*this, patienceDecisions_, decisions);
}

void KatanaEvaluation::setFixedInterval(bool on) { FWParameterCheck::assign(*this, fixedInterval_, on); }

std::vector<katana::Point> KatanaEvaluation::targets(const KatanaBaseModel& arm) const {
    std::mt19937_64 random(static_cast<std::uint64_t>(targetSeed_));
    std::vector<katana::Point> points;
    points.reserve(static_cast<std::size_t>(targetCount_));
    for (int k = 0; k < targetCount_; ++k) points.push_back(katana::tipPosition(arm.randomSafePose(random)));
    return points;
}

KatanaEvaluation::Trial KatanaEvaluation::runTrial(KatanaBaseModel& arm, KatanaPolicy& policy,
                                                   const katana::Point& target, Result& result) const {
    Trial trial;
    trial.target = target;
    const int targetIndex = static_cast<int>(result.trials.size());
    const double start = arm.elapsedSeconds();
    const int callsPerMove = std::max(1, static_cast<int>(std::lround(moveSeconds_ / arm.stepSeconds())));
    int silentCalls = 0;
    double best = katana::distance(arm.tipPosition(), target);
    int decisionsWithoutProgress = 0;
    bool filterBlocking = false;
    trial.trace.push_back({0, best});
    for (;;) {
        const double distance = katana::distance(arm.tipPosition(), target);
        if (distance <= toleranceMillimetres_) {
            trial.reached = true;
            break;
        }
        if (arm.elapsedSeconds() - start >= secondsPerTarget_) break;
        const auto before = std::chrono::steady_clock::now();
        const katana::JointAngles decision = policy.decide(target, arm.jointAngles());
        result.decisionSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
        ++result.decisions;
        ++trial.decisions;
        filterBlocking = !arm.moveTo(decision);
        if (filterBlocking) ++trial.filterStops;
        for (int call = 0; call < callsPerMove; ++call) {
            stepChecked(arm, silentCalls, targetIndex);
            trial.trace.push_back({arm.elapsedSeconds() - start, katana::distance(arm.tipPosition(), target)});
        }
        const double now = katana::distance(arm.tipPosition(), target);
        if (now < best - progressMillimetres_) {
            best = now;
            decisionsWithoutProgress = 0;
        } else if (++decisionsWithoutProgress >= patienceDecisions_) {
            break;
        }
    }
    arm.stop();
    trial.finalAngles = arm.jointAngles();
    trial.finalTip = arm.tipPosition();
    trial.errorMillimetres = katana::distance(trial.finalTip, target);
    trial.seconds = arm.elapsedSeconds() - start;
    trial.stoppedEarly = !trial.reached && filterBlocking;
    // Hold still for the rest of the interval (the trace goes on).
    while (fixedInterval_ && arm.elapsedSeconds() - start + arm.stepSeconds() / 2 < secondsPerTarget_) {
        stepChecked(arm, silentCalls, targetIndex);
        trial.trace.push_back({arm.elapsedSeconds() - start, katana::distance(arm.tipPosition(), target)});
    }
    return trial;
}

KatanaEvaluation::Result KatanaEvaluation::run(KatanaBaseModel& arm, KatanaPolicy& policy, const Progress& progress,
                                               const std::atomic<bool>* cancel) const {
    const auto wallStart = std::chrono::steady_clock::now();
    if (!arm.isOperational())
        throw FWError("cannot evaluate: " + arm.status().toStdString(), arm.errorLocation());
    const bool wasRecording = arm.isRecording();
    arm.setRecording(false);
    Result result;
    try {
        // Home first: every policy starts from the same pose.
        arm.moveTo(katana::homePose());
        int silentCalls = 0;
        const double homingStart = arm.elapsedSeconds();
        while (arm.isMoving() && arm.elapsedSeconds() - homingStart < homingSeconds)
            stepChecked(arm, silentCalls, 0);
        const std::vector<katana::Point> points = targets(arm);
        for (std::size_t k = 0; k < points.size(); ++k) {
            if (cancel && cancel->load()) {
                result.completed = false;
                break;
            }
            result.trials.push_back(runTrial(arm, policy, points[k], result));
            if (progress) progress(static_cast<int>(k) + 1, static_cast<int>(points.size()));
        }
    } catch (...) {
        arm.setRecording(wasRecording);
        throw;
    }
    arm.setRecording(wasRecording);
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    return result;
}

QJsonObject KatanaEvaluation::metrics(const Result& result, const KatanaBaseModel& arm) {
    std::vector<double> errors;
    double seconds = 0;
    int stopped = 0, reached = 0, withinBin = 0;
    const DataVariable* bins[3] = {arm.variable(QStringLiteral("X")), arm.variable(QStringLiteral("Y")),
                                   arm.variable(QStringLiteral("Z"))};
    for (const Trial& t : result.trials) {
        errors.push_back(t.errorMillimetres);
        seconds += t.seconds;
        stopped += t.stoppedEarly;
        reached += t.reached;
        const double d[3] = {t.finalTip.x - t.target.x, t.finalTip.y - t.target.y, t.finalTip.z - t.target.z};
        bool inside = true;
        for (int k = 0; k < 3; ++k) inside = inside && bins[k] && std::abs(d[k]) <= bins[k]->width();
        withinBin += inside;
    }
    const double n = std::max<std::size_t>(1, result.trials.size());
    double mean = 0;
    for (double e : errors) mean += e;
    QJsonObject m;
    m[QStringLiteral("targets")] = static_cast<int>(result.trials.size());
    m[QStringLiteral("mean_final_error_mm")] = mean / n;
    m[QStringLiteral("median_final_error_mm")] = median(errors);
    m[QStringLiteral("fraction_stopped_early")] = stopped / n;
    m[QStringLiteral("fraction_reached")] = reached / n;
    m[QStringLiteral("fraction_within_one_bin")] = withinBin / n;
    m[QStringLiteral("mean_seconds_to_stop")] = seconds / n;
    m[QStringLiteral("decision_ms")] = result.decisions ? 1000 * result.decisionSeconds / result.decisions : 0.0;
    QJsonArray width;
    for (const DataVariable* v : bins) width.append(v ? v->width() : 0.0);
    m[QStringLiteral("bin_width_mm")] = width;
    m[QStringLiteral("completed")] = result.completed;
    return m;
}
