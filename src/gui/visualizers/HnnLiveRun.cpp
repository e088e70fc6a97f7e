#include "gui/visualizers/HnnLiveRun.h"

void HnnAgentRecorder::record(long step, int position, int goal) {
    const std::lock_guard<std::mutex> guard(lock_);
    ring_[next_] = position;
    next_ = (next_ + 1) % HnnAgentTrack::length;
    if (count_ < HnnAgentTrack::length) ++count_;
    goal_ = goal;
    step_ = step;
}

HnnAgentTrack HnnAgentRecorder::snapshot() const {
    const std::lock_guard<std::mutex> guard(lock_);
    HnnAgentTrack track;
    track.path.reserve(count_);
    const int first = (next_ - count_ + HnnAgentTrack::length) % HnnAgentTrack::length;
    for (int i = 0; i < count_; ++i) track.path.append(ring_[(first + i) % HnnAgentTrack::length]);
    track.goal = goal_;
    track.step = step_;
    return track;
}

HnnLiveRun& HnnLiveRun::hub() {
    static HnnLiveRun instance;
    return instance;
}
