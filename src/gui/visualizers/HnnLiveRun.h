#pragma once

#include <QObject>
#include <QVector>

#include <mutex>
#include <vector>

class NavigationWorld;

// What a running HNN training shows of its agent: the last positions it
// visited (oldest first, the current one last) and the goal the exploration
// controller pursues (-1 during its random actions).
struct HnnAgentTrack {
    static constexpr int length = 50;
    QVector<int> path;
    int goal = -1;
    long step = 0;
};

// The worker side of a live run: the training thread records every step
// here (a lock and a few stores), the GUI thread takes a copy when the
// job's throttled progress signal arrives.
class HnnAgentRecorder {
public:
    void record(long step, int position, int goal);
    HnnAgentTrack snapshot() const;

private:
    mutable std::mutex lock_;
    int ring_[HnnAgentTrack::length] = {};
    int count_ = 0;  // positions recorded, at most length
    int next_ = 0;   // where the next one goes
    int goal_ = -1;
    long step_ = 0;
};

// Where the trainer dock publishes its agent and the world views of the
// same world listen (GUI thread only). Views key on the world object, so a
// run on a copy of the setup is shown on the world it was copied from.
class HnnLiveRun : public QObject {
    Q_OBJECT
public:
    static HnnLiveRun& hub();

    void publish(const NavigationWorld* world, const HnnAgentTrack& track) { emit agentMoved(world, track); }

signals:
    void agentMoved(const NavigationWorld* world, const HnnAgentTrack& track);
};
