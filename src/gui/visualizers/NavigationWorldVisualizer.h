#pragma once

#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/visualizers/HnnLiveRun.h"
#include "gui/visualizers/NavigationDrawing.h"

#include <QPoint>

class NavigationWorld;
class QLabel;

// A navigation world of Chapter 4 (Fig. 4.1): a MazeWorld as its cells and
// walls, any other world (GraphWorld) as a graph laid out in layers by
// distance from position 0 (NavigationLayout), self-edges as small loops.
// While a training run on this world publishes its agent (HnnLiveRun), the
// view shows the agent (green), the goal it pursues (red ring) and the
// last positions it visited, fading with age.
//
// In a maze a click on the side between two cells opens or closes that
// wall, one undo step (ToggleWallCommand); a closing that would cut the
// maze in two is refused and its message shown under the drawing.
class NavigationWorldVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    NavigationWorldVisualizer(NavigationWorld* world, EditorContext* context, QWidget* parentWidget);

    void serializableChanged(FWSerializable* serializable) override;

    /// @name What is drawn (tests)
    /// @{
    QWidget* drawing() const;
    bool isMaze() const;
    // Where the side between two neighbouring maze cells is drawn, in the
    // drawing's coordinates (a click there toggles the wall).
    QPoint wallPoint(int position, int neighbour) const;
    // Where a position is drawn, in the drawing's coordinates.
    QPoint positionPoint(int position) const;
    const NavigationLayout& layout() const { return layout_; }
    const HnnAgentTrack& shownTrack() const { return track_; }
    QString statusText() const;
    /// @}

    // Toggles a maze wall through the undo stack; false (with the message
    // shown) when it is refused.
    bool toggleWall(int position, int neighbour);

private:
    class Drawing;
    void rebuild();
    void agentMoved(const NavigationWorld* world, const HnnAgentTrack& track);
    void showStatus(const QString& text, bool error);
    NavigationWorld* world() const;

    QLabel* title_;
    Drawing* drawing_;
    QLabel* status_;
    NavigationLayout layout_;
    HnnAgentTrack track_;
    int lastGoal_ = -1;
};
