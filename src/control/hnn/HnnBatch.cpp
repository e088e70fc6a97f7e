#include "control/hnn/HnnBatch.h"

#include "framework/FWError.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }

QJsonValue number(double x) { return std::isfinite(x) ? QJsonValue(x) : QJsonValue(QJsonValue::Null); }
double numberFrom(const QJsonValue& v) {
    if (v.isNull()) return std::nan("");
    return v.toDouble();
}
// JSON has no infinity: an unreached pair's penalty is written as the
// string "inf".
QJsonValue penalty(double x) {
    if (std::isinf(x)) return QStringLiteral("inf");
    return number(x);
}
double penaltyFrom(const QJsonValue& v) {
    if (v.isString() && v.toString() == QStringLiteral("inf")) return HUGE_VAL;
    return numberFrom(v);
}
QJsonArray penalties(const std::vector<double>& values) {
    QJsonArray a;
    for (const double x : values) a.append(penalty(x));
    return a;
}
std::vector<double> penaltiesFrom(const QJsonValue& v) {
    std::vector<double> out;
    for (const QJsonValue& x : v.toArray()) out.push_back(penaltyFrom(x));
    return out;
}

std::uint64_t splitMix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}
}  // namespace

QJsonObject HnnWorldSummary::toJson() const {
    QJsonObject o;
    o[QStringLiteral("world")] = world;
    o[QStringLiteral("converged")] = converged;
    o[QStringLiteral("mean_penalty")] = penalty(meanPenalty);
    o[QStringLiteral("group_penalty")] = penalties(groupPenalty);
    QJsonArray s, groups;
    for (const long step : steps) s.append(static_cast<double>(step));
    for (const std::vector<double>& g : curveGroups) groups.append(penalties(g));
    o[QStringLiteral("steps")] = s;
    o[QStringLiteral("curve_mean")] = penalties(curveMean);
    o[QStringLiteral("curve_groups")] = groups;
    return o;
}

HnnWorldSummary HnnWorldSummary::fromJson(const QJsonObject& json, const std::string& where) {
    for (const char* key : {"world", "converged", "mean_penalty", "group_penalty", "steps", "curve_mean",
                            "curve_groups"})
        if (!json.contains(QLatin1String(key)))
            throw FWError(where + ": a world's entry lacks the key '" + key + "'");
    HnnWorldSummary s;
    s.world = json.value(QStringLiteral("world")).toInt(-1);
    if (s.world < 0) throw FWError(where + ": 'world' must be an index >= 0");
    s.converged = json.value(QStringLiteral("converged")).toBool();
    s.meanPenalty = penaltyFrom(json.value(QStringLiteral("mean_penalty")));
    s.groupPenalty = penaltiesFrom(json.value(QStringLiteral("group_penalty")));
    for (const QJsonValue& v : json.value(QStringLiteral("steps")).toArray())
        s.steps.push_back(static_cast<long>(v.toDouble()));
    s.curveMean = penaltiesFrom(json.value(QStringLiteral("curve_mean")));
    for (const QJsonValue& v : json.value(QStringLiteral("curve_groups")).toArray())
        s.curveGroups.push_back(penaltiesFrom(v));
    if (s.groupPenalty.size() != distanceGroups().size() || s.curveMean.size() != s.steps.size() ||
        s.curveGroups.size() != s.steps.size())
        throw FWError(where + ": world " + std::to_string(s.world) +
                      ": the lengths of its penalty lists do not agree");
    return s;
}

HnnWorldSummary summarise(int world, const HnnRunResult& result) {
    HnnWorldSummary s;
    s.world = world;
    s.converged = result.converged;
    s.meanPenalty = result.final.mean;
    s.groupPenalty = result.final.groupMean;
    s.steps = result.evaluationSteps;
    s.curveMean = result.meanPenalty;
    s.curveGroups = result.groupPenalty;
    return s;
}

QJsonObject hnnBatchMetrics(const std::vector<HnnWorldSummary>& worlds, long trainingSteps, double seconds) {
    const std::vector<DistanceGroup>& groups = distanceGroups();
    // In world order, so that sums (and so the figures to the last bit) do
    // not depend on the order in which shards or threads delivered them.
    std::vector<const HnnWorldSummary*> converged;
    for (const HnnWorldSummary& w : worlds)
        if (w.converged) converged.push_back(&w);
    std::sort(converged.begin(), converged.end(),
              [](const HnnWorldSummary* a, const HnnWorldSummary* b) { return a->world < b->world; });

    // Means over the converged runs; a group no run has is left out.
    auto meanOf = [&](auto value) {
        double sum = 0;
        long count = 0;
        for (const HnnWorldSummary* w : converged) {
            const double x = value(*w);
            if (std::isnan(x)) continue;
            sum += x;
            ++count;
        }
        return count > 0 ? sum / static_cast<double>(count) : std::nan("");
    };
    QJsonObject metrics;
    metrics[QStringLiteral("final_penalty")] = number(meanOf([](const HnnWorldSummary& w) { return w.meanPenalty; }));
    QJsonObject byDistance;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const double x = meanOf([g](const HnnWorldSummary& w) { return w.groupPenalty[g]; });
        if (!std::isnan(x)) byDistance[QLatin1String(groups[g].key)] = x;
    }
    metrics[QStringLiteral("final_penalty_by_distance")] = byDistance;
    // Beside the mean, which one nearly trapped run can dominate: the median run.
    std::vector<double> runMeans;
    for (const HnnWorldSummary* w : converged) runMeans.push_back(w->meanPenalty);
    std::sort(runMeans.begin(), runMeans.end());
    metrics[QStringLiteral("median_penalty")] =
        runMeans.empty() ? QJsonValue(QJsonValue::Null)
                         : QJsonValue(runMeans.size() % 2 ? runMeans[runMeans.size() / 2]
                                                          : 0.5 * (runMeans[runMeans.size() / 2 - 1] + runMeans[runMeans.size() / 2]));
    metrics[QStringLiteral("runs")] = static_cast<int>(worlds.size());
    metrics[QStringLiteral("runs_converged")] = static_cast<int>(converged.size());

    // Curves: every converged run has the same evaluation steps. The mean
    // (penalty_curves) as in Figs. 4.8/4.9, and the median over the runs
    // (penalty_curves_median), which one nearly trapped run cannot move.
    QJsonObject curves, medianCurves;
    auto medianOf = [&](auto value) {
        std::vector<double> xs;
        for (const HnnWorldSummary* w : converged) {
            const double x = value(*w);
            if (!std::isnan(x)) xs.push_back(x);
        }
        if (xs.empty()) return std::nan("");
        std::sort(xs.begin(), xs.end());
        const std::size_t m = xs.size() / 2;
        return xs.size() % 2 ? xs[m] : 0.5 * (xs[m - 1] + xs[m]);
    };
    if (!converged.empty()) {
        const std::vector<long>& steps = converged.front()->steps;
        QJsonArray stepArray, all, allMedian;
        for (std::size_t e = 0; e < steps.size(); ++e) {
            stepArray.append(static_cast<double>(steps[e]));
            const auto at = [e](const HnnWorldSummary& w) {
                return e < w.curveMean.size() ? w.curveMean[e] : std::nan("");
            };
            all.append(number(meanOf(at)));
            allMedian.append(number(medianOf(at)));
        }
        curves[QStringLiteral("steps")] = stepArray;
        curves[QStringLiteral("all")] = all;
        medianCurves[QStringLiteral("steps")] = stepArray;
        medianCurves[QStringLiteral("all")] = allMedian;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            QJsonArray curve, medianCurve;
            bool any = false;
            for (std::size_t e = 0; e < steps.size(); ++e) {
                const auto at = [e, g](const HnnWorldSummary& w) {
                    return e < w.curveGroups.size() ? w.curveGroups[e][g] : std::nan("");
                };
                const double x = meanOf(at);
                any = any || !std::isnan(x);
                curve.append(number(x));
                medianCurve.append(number(medianOf(at)));
            }
            if (any) {
                curves[QLatin1String(groups[g].key)] = curve;
                medianCurves[QLatin1String(groups[g].key)] = medianCurve;
            }
        }
    }
    metrics[QStringLiteral("penalty_curves")] = curves;
    metrics[QStringLiteral("penalty_curves_median")] = medianCurves;
    metrics[QStringLiteral("training_steps")] = static_cast<double>(trainingSteps);
    metrics[QStringLiteral("seconds")] = seconds;
    return metrics;
}

std::uint64_t hnnRunSeed(std::uint64_t experimentSeed, int index) {
    return splitMix(splitMix(experimentSeed) ^ static_cast<std::uint64_t>(index));
}

std::vector<HnnWorldSummary> runHnnBatch(const HnnBatchJob& job) {
    const int total = static_cast<int>(job.worlds.size());
    int threads = job.threads > 0 ? job.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::max(1, std::min(threads, total));

    std::vector<HnnWorldSummary> summaries(sz(total));
    std::atomic<int> nextSlot{0}, done{0};
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex errorLock, progressLock;
    auto stopped = [&] { return failed.load() || (job.cancel && job.cancel->load()); };

    auto work = [&] {
        for (int slot = nextSlot++; slot < total && !stopped(); slot = nextSlot++) {
            try {
                const int index = job.worlds[sz(slot)];
                const NavigationGraph world = job.world(index);
                const HnnRunResult result = runHnnWorld(world, job.settings, hnnRunSeed(job.seed, index), job.cancel);
                if (result.cancelled) return;
                if (job.finished) job.finished(index, world, result);
                summaries[sz(slot)] = summarise(index, result);
                const int finished = ++done;
                if (job.progress) {
                    const std::lock_guard<std::mutex> guard(progressLock);
                    job.progress(finished, total);
                }
            } catch (...) {
                const std::lock_guard<std::mutex> guard(errorLock);
                if (!firstError) firstError = std::current_exception();
                failed = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();  // the calling thread works too
    for (std::thread& t : pool) t.join();
    if (firstError) std::rethrow_exception(firstError);
    if (job.cancel && job.cancel->load()) return {};
    std::sort(summaries.begin(), summaries.end(),
              [](const HnnWorldSummary& a, const HnnWorldSummary& b) { return a.world < b.world; });
    return summaries;
}
