#pragma once

#include "factorgraph/hnn/HnnNetwork.h"
#include "trainers/hnn/HnnLearningRules.h"

#include <vector>

class PortableRandom;

// The learning settings of a whole HNN in its two phases (§4.6). Index m of
// `positionMaps` / `destinationMaps` is the map V(m-1) / W(m-1); index h of
// `instructorRates` is eta(h) of F(h). Networks with more levels than these
// lists use their last entry.
struct HnnLearningSettings {
    struct MapPhases {
        double statistics;  // alpha = beta of eqs. 4.10-4.11 (both phases)
        double decay[2];    // gamma in phases 1 and 2
        double increment[2];
    };
    std::vector<MapPhases> positionMaps, destinationMaps;
    std::vector<double> instructorRates;
    double actionInstructorRate = 0.05;
    // The training step at which phase 2 starts (§4.6 leaves it open).
    long phaseTwoStart = 35000;

    // The values of §4.6: V(-1)/W(-1) gamma 0.01/0.1, epsilon 0.006 then
    // 0.0002; levels 0 and 1 gamma 0.88/0.95 then 0.4/0.6, epsilon 0.0015
    // then 0.0001, alpha = beta 0.002 / 0.001; eta(0) = 1.5e-4,
    // eta(1) = 3e-3. V(-1)/W(-1)'s statistics rate is not given: 0.005.
    static HnnLearningSettings dissertation();

    const MapPhases& positionMap(int h) const;
    const MapPhases& destinationMap(int h) const;
    double instructorRate(int h) const;
};

// Trains one HnnNetwork online: for every executed action, the position
// before it goes to P(0), the position after it to D(0) and the action to
// A (§4.5.1); after all messages are updated each node's rule adjusts its
// parameters.
class HnnLearner {
public:
    HnnLearner(const HnnNetwork& network, HnnLearningSettings settings);

    // One training sample; lastMessages() is the pass it learned from.
    void learn(HnnNetwork& network, int position, int action, int nextPosition, PortableRandom& random);

    long steps() const { return steps_; }
    int phase() const { return steps_ < settings_.phaseTwoStart ? 1 : 2; }
    const HnnLearningSettings& settings() const { return settings_; }
    const HnnNetwork::Messages& lastMessages() const { return messages_; }
    const ClusterRule& positionRule(int h) const { return positionRules_[static_cast<std::size_t>(h + 1)]; }

private:
    HnnLearningSettings settings_;
    std::vector<ClusterRule> positionRules_, destinationRules_;
    std::vector<InstructorRule> instructorRules_;
    ActionInstructorRule actionRule_;
    HnnNetwork::Messages messages_;
    std::vector<double> inputCode_;
    long steps_ = 0;
};
