#pragma once

#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/visualizers/NavigationDrawing.h"

#include <vector>

class HnnTrainer;
class QLabel;
class QSpinBox;

// The soft regions of Fig. 4.6: what each state of one level of the
// trainer's HNN responds to. For every world position the one-hot position
// vector is passed up through V(-1) .. V(level-1) of the compiled network
// (HnnGraphBinding::compile); a state's activation at each position, divided
// by its largest, is the grey level of that position in the state's panel
// (black = strongest). A MazeWorld gets one small maze per state, any other
// world one small graph (NavigationLayout) per state.
//
// The level is chosen in the spin box (at first the top level). The view
// follows the graph's maps: after training, or any edit of a V table, it
// recomputes.
class HnnSoftRegionsVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    HnnSoftRegionsVisualizer(HnnTrainer* trainer, EditorContext* context, QWidget* parentWidget);

    void serializableChanged(FWSerializable* serializable) override;

    QSpinBox* levelBox() const { return level_; }
    int panelCount() const { return static_cast<int>(activation_.size()); }
    // The displayed activation (in [0, 1]) of `state` at `position`.
    double shownActivation(int state, int position) const;
    int levelCount() const { return levels_; }
    QString statusText() const;
    QWidget* panels() const;

private:
    class Panels;
    void recompute();
    HnnTrainer* trainer() const;

    QLabel* title_;
    QSpinBox* level_;
    QLabel* status_;
    Panels* panels_;
    int levels_ = 0;
    bool levelChosen_ = false;  // the user picked a level: keep it
    std::vector<std::vector<double>> activation_;  // [state][position], normalised per state
    NavigationLayout layout_;
    Maze maze_;
    bool isMaze_ = false;
};
