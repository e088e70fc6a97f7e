#pragma once

#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"

#include <QTimer>

#include <memory>
#include <vector>

class ControlLoop;
class PendulumBaseModel;
class PendulumController;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;

// What a pendulum shows (§3.2.1, Fig. 2.4): the blade at its current
// angle, the target angle (dashed), the motor command as an arrow along the
// circle, and the status line of the device (a serial pendulum's
// connection state). Registered for PendulumBaseModel, so both the
// simulated and the serial pendulum get it.
//
// A pendulum on a device (the serial one) also gets Connect / Disconnect;
// "Run controller" connects it on demand.
//
// The dissertation's loop (§2.3, §3.2) from here: "Explore" records N data
// points with the exploration function of §3.2.2 (or until "Stop
// exploring"), live, with a progress bar, as one undoable step; then the
// trainer dock trains, "Run controller" controls, and the experiment view
// evaluates. "Recording" is the pendulum's recording switch (whether a
// controlled run appends to the trace), as an undoable edit.
//
// "Run controller" starts a ControlLoop (src/control) on its own thread:
// every data step the PendulumController of this pendulum chooses a command
// for the current observation and the target the user sets with the slider
// or by clicking on the drawing; the command is applied and the pendulum
// steps. The view only displays the loop: about 30 times a second it shows
// the loop's state and passes the loop's deferred change notifications on
// to the other views, never waiting for a step. Meanwhile the pendulum, the
// controller and its graph are busy. An FWError stops the loop and is shown
// here and in the status bar; the recorded trace stays as it is. While it
// runs the button reads "Stop controller"; afterwards the values the
// controller set on the graph's variables are cleared. Exploration runs on
// the same kind of loop (paced by the data step on a device, as fast as it
// goes in a simulation).
class PendulumVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    static constexpr int controlIntervalMs = 50;

    PendulumVisualizer(PendulumBaseModel* pendulum, QWidget* parentWidget);
    ~PendulumVisualizer() override;

    void serializableChanged(FWSerializable* serializable) override;

    double targetDegrees() const { return target_; }
    void setTargetDegrees(double degrees);
    // The angle and command drawn now (tests).
    double shownAngle() const { return angle_; }
    double shownMotorCommand() const { return motor_; }
    QString shownText() const;
    QString shownStatus() const;
    QString lastError() const { return errorLabel_->message(); }

    bool isControllerRunning() const;
    bool isExploring() const;
    // Starts exploring `points` data points (-1: the number in the spin box)
    // or stops; false (with an error shown) when it cannot start.
    bool setExploring(bool on, int points = -1);
    // The recording switch, as an undoable edit.
    void setRecording(bool on);
    // Starts or stops the closed loop; false (with an error shown) when the
    // setup has no PendulumController for this pendulum. Stopping returns at
    // once: the loop ends after its step (isControllerRunning() turns false
    // and the objects are freed at the next display tick).
    bool setControllerRunning(bool on);
    // Connects or disconnects a pendulum on a device (Connect button); true
    // when it is in that state afterwards, else the error is shown. No-op
    // for a simulated pendulum.
    bool setDeviceConnected(bool on);
    // One control step now on the GUI thread (the loop not running; tests).
    void controlStep();
    // Steps the running (or last) loop has done.
    long long loopSteps() const;
    // The controller that "Run controller" uses (its pendulum is this one,
    // or the only controller of the setup when none names a pendulum).
    PendulumController* findController() const;

private:
    class Drawing;
    void refresh();
    void showError(const QString& message);
    // The display tick while the loop runs: state, deferred notifications, errors.
    void showLoop();
    // Ends the loop (joining its thread), passes its last notifications on
    // and frees what it used.
    void finishLoop();
    void releaseBusy();
    // Marks the objects the loop uses busy.
    void markBusy(const std::vector<FWSerializable*>& used);
    // After an exploration: its points as one undo step.
    void pushExploration();

    Drawing* drawing_;
    QLabel* values_;
    QLabel* status_;
    ErrorLine* errorLabel_;
    QSlider* targetSlider_;
    QPushButton* run_;
    QPushButton* connect_;  // only for pendulums on a device
    QPushButton* explore_;
    QSpinBox* explorePoints_;
    QProgressBar* exploreProgress_;
    QPushButton* recording_;
    int stepsBeforeExploring_ = 0;
    bool loopFinished_ = true;
    qint64 controllerId_ = 0;  // the controller of the running (or last) loop
    QTimer display_;
    std::unique_ptr<ControlLoop> loop_;
    std::vector<qint64> busyIds_;  // marked by this view for the loop
    double angle_ = 0;
    double motor_ = 0;
    double target_ = 180;
};
