#pragma once

#include "control/katana/KatanaPolicy.h"
#include "framework/FWConnectorClass.h"

#include <QJsonObject>

#include <atomic>
#include <functional>
#include <vector>

class KatanaBaseModel;

// The reaching test of §3.7.4: `targetCount` Cartesian targets (200), each
// the tip of a configuration drawn uniformly from the joint ranges and
// accepted by the collision filter (so every target is reachable without a
// collision), seeded, the same for every policy. The arm starts at its home
// pose and goes from target to target, as in Figs. 3.22/3.23; per target the
// policy decides, the arm moves linearly towards the decision for
// `moveSeconds` (300 ms), and so on, until
//  - the tip is within `toleranceMillimetres` of the target ("reached"), or
//  - the tip came no nearer than `progressMillimetres` in the last
//    `patienceDecisions` decisions ("no progress"), or
//  - `secondsPerTarget` (10 s, the interval of Fig. 3.22) have passed.
// A trial is "stopped early" when it ended without reaching the target
// while the collision filter was shortening the arm's moves. With
// `fixedInterval` (the default) the arm then holds still until the
// interval is over, so that every target gets `secondsPerTarget` and the
// traces of two policies line up in time, as in Fig. 3.22.
class KatanaEvaluation : public FWConnectorClass {
public:
    struct Sample {
        double seconds, distance;  // since the trial began; tip to target (mm)
    };
    struct Trial {
        katana::Point target;
        katana::JointAngles finalAngles{};
        katana::Point finalTip;
        double errorMillimetres = 0;
        double seconds = 0;  // until the trial ended (reached, no progress, time up)
        bool reached = false;
        bool stoppedEarly = false;
        int decisions = 0;
        int filterStops = 0;  // decisions whose move the filter shortened
        std::vector<Sample> trace;
    };
    struct Result {
        std::vector<Trial> trials;
        bool completed = true;
        double wallSeconds = 0;
        double decisionSeconds = 0;  // wall time spent in decide()
        int decisions = 0;
    };
    using Progress = std::function<void(int target, int targets)>;

    explicit KatanaEvaluation(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("KatanaEvaluation"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Parameters (setters throw FWError naming the parameter)
    /// @{
    int targetCount() const { return targetCount_; }  // [1, maximumTargetCount]
    void setTargetCount(int targets);
    qint64 targetSeed() const { return targetSeed_; }
    void setTargetSeed(qint64 seed);
    double moveSeconds() const { return moveSeconds_; }  // [0.01, 60]
    void setMoveSeconds(double seconds);
    double secondsPerTarget() const { return secondsPerTarget_; }  // [0.1, 3600]
    void setSecondsPerTarget(double seconds);
    double toleranceMillimetres() const { return toleranceMillimetres_; }  // [0, 1000]
    void setToleranceMillimetres(double millimetres);
    double progressMillimetres() const { return progressMillimetres_; }  // [0, 1000]
    void setProgressMillimetres(double millimetres);
    int patienceDecisions() const { return patienceDecisions_; }  // [1, 1000]
    void setPatienceDecisions(int decisions);
    bool fixedInterval() const { return fixedInterval_; }
    void setFixedInterval(bool on);
    /// @}

    static constexpr int maximumTargetCount = 1000000;

    // The targets: the same for every run with the same seed and arm filter.
    std::vector<katana::Point> targets(const KatanaBaseModel& arm) const;

    // Runs `policy` on `arm` over every target; recording is paused. A
    // device that stops answering throws FWError naming the target; a set
    // cancel flag ends the run (completed = false) after the current trial.
    Result run(KatanaBaseModel& arm, KatanaPolicy& policy, const Progress& progress = {},
               const std::atomic<bool>* cancel = nullptr) const;

    // mean_final_error_mm, median_final_error_mm, fraction_stopped_early,
    // fraction_reached, fraction_within_one_bin (|Δx| <= bin width of X and
    // so on; bins = the arm's X, Y, Z variables), mean_seconds_to_stop,
    // decision_ms.
    static QJsonObject metrics(const Result& result, const KatanaBaseModel& arm);

private:
    Trial runTrial(KatanaBaseModel& arm, KatanaPolicy& policy, const katana::Point& target, Result& result) const;

    int targetCount_ = 200;
    qint64 targetSeed_ = 1;
    double moveSeconds_ = 0.3;
    double secondsPerTarget_ = 10;
    double toleranceMillimetres_ = 5;
    double progressMillimetres_ = 1;
    int patienceDecisions_ = 5;
    bool fixedInterval_ = true;
};
