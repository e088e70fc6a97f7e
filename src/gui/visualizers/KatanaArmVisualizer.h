#pragma once

#include "datasources/katana/KatanaKinematics.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"

#include <QTimer>

#include <array>
#include <deque>
#include <optional>

class JobRunner;
class KatanaBaseModel;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;

// What a Katana arm shows (§3.7, Figs. 3.19/3.21): the arm drawn in two
// projections, a side view (distance in the arm's vertical plane against
// height) and a top view (x against y), both in millimetres of KNI's frame,
// with the table, the base column, the links shoulder → elbow → wrist →
// gripper centre, the target pose of the current move (dashed), a
// Cartesian target point a controller may set (setTargetPoint) and the
// gripper centre's path over the last steps. Registered for
// KatanaBaseModel, so every arm gets it.
//
// Jogging: one slider per joint A1–A4 over the joint's range (shown in
// degrees). Moving a slider sends the arm towards the new target angles
// through the collision filter (KatanaBaseModel::moveTo); a move the filter
// shortened says why in the error line and the slider returns to where the
// filter lets the arm go. While the arm moves, a timer steps it once every
// data step (stepSeconds()) on the GUI thread, passes the observation to
// the arm's DataVariables (DataModel::setLiveValues) and notifies the arm,
// so every view of it, this one too, redraws through its coalescer. Like
// the pendulum's controller run, jogging moves the device and is no undo
// step; Recording (the arm's `recording` parameter) is one, as in the
// properties window.
//
// "Record reaching movements…" records N points of random reaching moves
// (KatanaBaseModel::recordReachingMovements) as a job (JobRunner) on a copy
// of the setup, in chunks of chunkPoints: the progress bar counts the
// points, Cancel ends the run after its chunk. Every chunk's points are
// appended to the arm's trace on the GUI thread as they arrive; the whole
// run is one undo step (RecordTraceCommand). Chunk k uses the k-th number
// drawn from a generator seeded with the seed, so the same points and seed
// give the same trace. While it runs the arm is busy and cannot be jogged.
class KatanaArmVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    // How many of the last gripper-centre positions the path shows.
    static constexpr int trailLength = 250;
    static constexpr int chunkPoints = 500;

    KatanaArmVisualizer(KatanaBaseModel* arm, EditorContext* context, QWidget* parentWidget);
    ~KatanaArmVisualizer() override;

    void serializableChanged(FWSerializable* serializable) override;

    /// @name Jogging
    /// @{
    // The slider of joint 0..3 (A1..A4); its value is tenths of a degree.
    QSlider* jointSlider(int joint) const { return sliders_[static_cast<std::size_t>(joint)]; }
    // Moves joint `joint` to `radians` as the slider does; false when the
    // filter shortened the move or the arm could not take it (shown).
    bool jogJoint(int joint, double radians);
    // The whole target at once (the joints' sliders follow).
    bool jogTo(const katana::JointAngles& target);
    // Stops the arm where it is (Stop button).
    void stopArm();
    bool isStepping() const { return stepper_.isActive(); }
    // One control step now, as the timer does it.
    void stepArm();
    /// @}

    // Turns the arm's recording on or off (an undo step in an editor).
    void setRecording(bool on);

    /// @name Reaching movements
    /// @{
    // Asks for points and seed, then runs (the button's action).
    void askAndRecordReachingMovements();
    // Starts the run; false (with the error shown) when it cannot start.
    bool recordReachingMovements(int points, qint64 seed);
    void cancelRecording();
    bool isRecordingReachingMovements() const { return recordingRun_; }
    bool waitUntilIdle(int timeoutMs = 60000);
    /// @}

    // A Cartesian point to mark (mm, KNI's frame): what a controller aims
    // the gripper centre at. Cleared with clearTargetPoint().
    void setTargetPoint(const katana::Point& point);
    void clearTargetPoint();
    std::optional<katana::Point> targetPoint() const { return targetPoint_; }

    /// @name What is shown (tests)
    /// @{
    katana::Point shownTip() const { return shownPoints_.tcp; }
    // The tip's marker in the side and the top view, in drawing pixels.
    QPointF tipMarkerInSideView() const;
    QPointF tipMarkerInTopView() const;
    int trailSize() const { return static_cast<int>(trail_.size()); }
    QString shownText() const;
    QString shownRecordedCount() const;
    QString lastError() const { return errorLabel_->message(); }
    QWidget* drawing() const;
    QPushButton* recordingButton() const { return recording_; }
    QPushButton* stopButton() const { return stop_; }
    QProgressBar* progressBar() const { return progress_; }
    /// @}

signals:
    void reachingMovementsFinished(bool ok, const QString& message);

private:
    class Drawing;
    struct Run;
    KatanaBaseModel* arm() const;
    void refresh();
    void syncSliders();
    void rememberTip(const katana::Point& tip);
    void showError(const QString& message);
    void deliverChunk(const std::shared_ptr<Run>& run);
    void finishRun(bool ok, const QString& message);
    void updateControls();

    Drawing* drawing_;
    QLabel* values_;
    QLabel* status_;
    QLabel* recordedCount_;
    ErrorLine* errorLabel_;
    std::array<QSlider*, katana::jointCount> sliders_{};
    std::array<QLabel*, katana::jointCount> sliderValues_{};
    QPushButton* recording_;
    QPushButton* stop_;
    QPushButton* connect_;  // only for arms on a device
    QPushButton* reaching_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QTimer stepper_;
    JobRunner* jobs_;
    std::shared_ptr<Run> run_;
    bool recordingRun_ = false;

    katana::ArmPoints shownPoints_;
    katana::ArmPoints targetPoints_;
    katana::JointAngles shownAngles_{};
    std::optional<katana::Point> targetPoint_;
    std::deque<katana::Point> trail_;  // oldest first
};
