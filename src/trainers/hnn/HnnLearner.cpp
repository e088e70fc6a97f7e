#include "trainers/hnn/HnnLearner.h"

#include <algorithm>

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }

template <class T>
const T& entryOrLast(const std::vector<T>& list, int index) {
    return list[std::min(sz(index), list.size() - 1)];
}
}  // namespace

HnnLearningSettings HnnLearningSettings::dissertation() {
    HnnLearningSettings s;
    s.positionMaps = {{0.005, {0.01, 0.01}, {0.006, 0.0002}},
                      {0.002, {0.88, 0.4}, {0.0015, 0.0001}},
                      {0.001, {0.95, 0.6}, {0.0015, 0.0001}}};
    s.destinationMaps = s.positionMaps;
    s.destinationMaps[0].decay[0] = s.destinationMaps[0].decay[1] = 0.1;
    s.instructorRates = {1.5e-4, 3e-3};
    return s;
}

const HnnLearningSettings::MapPhases& HnnLearningSettings::positionMap(int h) const {
    return entryOrLast(positionMaps, h + 1);
}
const HnnLearningSettings::MapPhases& HnnLearningSettings::destinationMap(int h) const {
    return entryOrLast(destinationMaps, h + 1);
}
double HnnLearningSettings::instructorRate(int h) const { return entryOrLast(instructorRates, h); }

HnnLearner::HnnLearner(const HnnNetwork& network, HnnLearningSettings settings) : settings_(std::move(settings)) {
    for (int h = -1; h + 1 < network.levelCount(); ++h) {
        positionRules_.emplace_back(network.positionMap(h).inputs, network.positionMap(h).outputs);
        destinationRules_.emplace_back(network.destinationMap(h).inputs, network.destinationMap(h).outputs);
    }
    for (int h = 0; h + 1 < network.levelCount(); ++h)
        instructorRules_.emplace_back(h, network.states(h), network.states(h + 1));
}

void HnnLearner::learn(HnnNetwork& network, int position, int action, int nextPosition, PortableRandom& random) {
    network.propagate(position, nextPosition, messages_, false);
    const int p = phase() - 1;
    const int levels = network.levelCount();

    inputCode_.assign(sz(network.shape().positions), 0.0);
    inputCode_[sz(position)] = 1.0;
    auto rates = [p](const HnnLearningSettings::MapPhases& m) {
        return ClusterRule::Rates{m.statistics, m.decay[p], m.increment[p]};
    };
    positionRules_[0].learn(network.positionMap(-1), inputCode_, messages_.p[0], rates(settings_.positionMap(-1)),
                            random);
    inputCode_[sz(position)] = 0.0;
    inputCode_[sz(nextPosition)] = 1.0;
    destinationRules_[0].learn(network.destinationMap(-1), inputCode_, messages_.d[0],
                               rates(settings_.destinationMap(-1)), random);
    for (int h = 0; h + 1 < levels; ++h) {
        positionRules_[sz(h + 1)].learn(network.positionMap(h), messages_.p[sz(h)], messages_.p[sz(h + 1)],
                                        rates(settings_.positionMap(h)), random);
        destinationRules_[sz(h + 1)].learn(network.destinationMap(h), messages_.d[sz(h)], messages_.d[sz(h + 1)],
                                           rates(settings_.destinationMap(h)), random);
        instructorRules_[sz(h)].learn(network.instructor(h), messages_.p[sz(h)], messages_.d[sz(h)],
                                      messages_.s[sz(h + 1)], settings_.instructorRate(h),
                                      network.relativeCutoff());
    }
    actionRule_.learn(network.actionInstructor(), network.states(0), network.shape().actions, messages_.p[0],
                      messages_.s[0], action, settings_.actionInstructorRate);
    ++steps_;
}
