#include "control/hnn/HnnExplorer.h"

#include "datasources/worlds/PortableRandom.h"

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }
}

HnnExplorer::HnnExplorer(const NavigationGraph& world, Settings settings, int start)
    : world_(world),
      settings_(settings),
      position_(start),
      randomLeft_(settings.randomActions),
      visits_(sz(world.positions), 0),
      weights_(sz(world.positions), 0.0) {
    visits_[sz(start)] = 1;
}

int HnnExplorer::chooseAction(const HnnNetwork& network, PortableRandom& random) {
    if (goal_ < 0) return random.below(world_.actions);
    network.propagate(position_, goal_, messages_);
    return random.proportional(messages_.a, world_.actions);
}

void HnnExplorer::moved(int next, PortableRandom& random) {
    position_ = next;
    ++visits_[sz(next)];
    if (goal_ >= 0) {
        ++goalSteps_;
        if (position_ == goal_ || goalSteps_ >= settings_.stepsPerGoal) {
            goal_ = -1;
            randomLeft_ = settings_.randomActions;
        }
        return;
    }
    if (--randomLeft_ <= 0) pickGoal(random);
}

void HnnExplorer::pickGoal(PortableRandom& random) {
    for (int i = 0; i < world_.positions; ++i)
        weights_[sz(i)] = (visits_[sz(i)] > 0 && i != position_) ? 1.0 / static_cast<double>(visits_[sz(i)]) : 0.0;
    double total = 0;
    for (const double w : weights_) total += w;
    if (!(total > 0)) {  // nothing else visited yet: keep walking at random
        randomLeft_ = settings_.randomActions;
        return;
    }
    goal_ = random.proportional(weights_, world_.positions);
    goalSteps_ = 0;
}
