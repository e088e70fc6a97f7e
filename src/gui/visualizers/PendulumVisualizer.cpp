#include "gui/visualizers/PendulumVisualizer.h"

#include "control/ControlLoop.h"
#include "framework/FWDeferredChanges.h"
#include "gui/app/ChangeCoalescer.h"

#include "control/PendulumController.h"
#include "datasources/pendulum/PendulumBaseModel.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "factorgraph/FactorGraph.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"
#include "gui/commands/PropertyChangeCommand.h"
#include "gui/commands/RecordTraceCommand.h"
#include "gui/views/ViewRegistry.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

REGISTER_VISUALIZER(PendulumBaseModel, PendulumVisualizer, "pendulum", "Pendulum")

namespace {
constexpr double pi = 3.14159265358979323846;

double wrap360(double degrees) {
    double d = std::fmod(degrees, 360.0);
    if (d < 0) d += 360.0;
    return d;
}

// 0° hangs down, angles grow counter-clockwise on screen (y points down).
QPointF onCircle(const QPointF& centre, double radius, double degrees) {
    const double r = degrees * pi / 180.0;
    return centre + QPointF(radius * std::sin(r), radius * std::cos(r));
}

void collectControllers(FWSerializable* object, std::vector<PendulumController*>& out) {
    if (!object) return;
    if (auto* c = dynamic_cast<PendulumController*>(object)) out.push_back(c);
    for (FWSerializable* child : object->children()) collectControllers(child, out);
}
}  // namespace

// The drawing: circle, blade, target, motor arrow. A click sets the target.
class PendulumVisualizer::Drawing : public QWidget {
public:
    explicit Drawing(PendulumVisualizer* owner) : QWidget(owner), owner_(owner) {
        setMinimumSize(200, 200);
        setToolTip(tr("Click to set the target angle"));
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        p.fillRect(rect(), palette().base());
        const QPointF c(width() / 2.0, height() / 2.0);
        const double radius = std::max(20.0, std::min(width(), height()) / 2.0 - 34.0);
        // Circle and scale (every 30°).
        p.setPen(QPen(QColor(0xb0, 0xb0, 0xb0), 1));
        p.drawEllipse(c, radius, radius);
        for (int d = 0; d < 360; d += 30)
            p.drawLine(onCircle(c, radius - 5, d), onCircle(c, radius + 5, d));
        p.setPen(palette().text().color());
        for (int d = 0; d < 360; d += 90) {
            const QPointF at = onCircle(c, radius + 18, d);
            p.drawText(QRectF(at.x() - 22, at.y() - 9, 44, 18), Qt::AlignCenter, QString::number(d));
        }
        // Target (dashed).
        QPen targetPen(QColor(0xd0, 0x40, 0x30), 2, Qt::DashLine);
        p.setPen(targetPen);
        p.drawLine(c, onCircle(c, radius, owner_->target_));
        // Blade.
        p.setPen(QPen(QColor(0x30, 0x50, 0x90), 7, Qt::SolidLine, Qt::RoundCap));
        const QPointF tip = onCircle(c, radius * 0.92, owner_->angle_);
        p.drawLine(c, tip);
        p.setBrush(QColor(0x30, 0x50, 0x90));
        p.drawEllipse(tip, 6, 6);
        p.setPen(Qt::NoPen);
        p.setBrush(palette().text());
        p.drawEllipse(c, 4, 4);
        // Motor command: an arc arrow at the hub, length ∝ |command| (up to 120°).
        const double m = std::clamp(owner_->motor_, -1.0, 1.0);
        if (std::abs(m) > 1e-6) {
            const double r = radius * 0.35;
            const double span = 120.0 * m;
            QPainterPath arc;
            const int segments = 24;
            for (int i = 0; i <= segments; ++i) {
                const QPointF q = onCircle(c, r, owner_->angle_ + span * i / segments);
                if (i == 0)
                    arc.moveTo(q);
                else
                    arc.lineTo(q);
            }
            p.setBrush(Qt::NoBrush);
            p.setPen(QPen(QColor(0x2a, 0x9d, 0x4a), 4, Qt::SolidLine, Qt::RoundCap));
            p.drawPath(arc);
            // Arrow head along the direction of motion.
            const double endDeg = owner_->angle_ + span;
            const QPointF end = onCircle(c, r, endDeg);
            const QPointF ahead = onCircle(c, r, endDeg + (m > 0 ? 8 : -8));
            QPointF dir = ahead - end;
            const double len = std::hypot(dir.x(), dir.y());
            if (len > 0) {
                dir /= len;
                const QPointF normal(-dir.y(), dir.x());
                QPolygonF head;
                head << end + dir * 10 << end + normal * 6 << end - normal * 6;
                p.setPen(Qt::NoPen);
                p.setBrush(QColor(0x2a, 0x9d, 0x4a));
                p.drawPolygon(head);
            }
        }
    }

    void mousePressEvent(QMouseEvent* event) override {
        const QPointF d = event->localPos() - QPointF(width() / 2.0, height() / 2.0);
        if (std::hypot(d.x(), d.y()) < 3) return;
        owner_->setTargetDegrees(std::atan2(d.x(), d.y()) * 180.0 / pi);
    }

private:
    PendulumVisualizer* owner_;
};

PendulumVisualizer::PendulumVisualizer(PendulumBaseModel* pendulum, QWidget* parentWidget)
    : BasicSerializableVisualizer(pendulum, parentWidget), drawing_(new Drawing(this)), values_(new QLabel),
      status_(new QLabel), errorLabel_(new ErrorLine(QStringLiteral("pendulumError"))), targetSlider_(new QSlider(Qt::Horizontal)),
      run_(new QPushButton(tr("Run controller"))), connect_(new QPushButton(tr("Connect"))),
      explore_(new QPushButton(tr("Explore"))), explorePoints_(new QSpinBox), exploreProgress_(new QProgressBar),
      recording_(new QPushButton(tr("Recording"))) {
    // Status lines wrap rather than widen the dock as their text changes.
values_->setWordWrap(true);
status_->setWordWrap(true);
    values_->setObjectName(QStringLiteral("pendulumValues"));
    status_->setObjectName(QStringLiteral("pendulumStatus"));
    targetSlider_->setRange(0, 359);
    targetSlider_->setValue(static_cast<int>(target_));
    targetSlider_->setToolTip(tr("Target angle (degrees)"));
    run_->setCheckable(true);
    run_->setObjectName(QStringLiteral("runController"));
    connect_->setObjectName(QStringLiteral("connectDevice"));
    connect_->setToolTip(tr("Open or close the pendulum's device (experiments and the controller also connect "
                            "on demand)"));
    connect_->setVisible(pendulum && pendulum->needsConnection());
    explore_->setCheckable(true);
    explore_->setObjectName(QStringLiteral("explorePendulum"));
    explore_->setToolTip(tr("Record data points with the exploration function (section 3.2.2): random motor "
                            "commands, biased towards those least tried in each state"));
    explorePoints_->setObjectName(QStringLiteral("explorePoints"));
    explorePoints_->setRange(1, 10000000);
    explorePoints_->setValue(10000);
    explorePoints_->setSuffix(tr(" points"));
    explorePoints_->setToolTip(tr("How many data points Explore records"));
    exploreProgress_->setObjectName(QStringLiteral("exploreProgress"));
    exploreProgress_->setVisible(false);
    recording_->setCheckable(true);
    recording_->setObjectName(QStringLiteral("pendulumRecording"));
    recording_->setToolTip(tr("Append a data point to the trace every step the controller runs (the pendulum's "
                              "'recording' parameter)"));

    getLayout()->addWidget(drawing_, 1);
    getLayout()->addWidget(values_);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Target")));
    row->addWidget(targetSlider_, 1);
    row->addWidget(run_);
    row->addWidget(connect_);
    getLayout()->addLayout(row);
    auto* exploreRow = new QHBoxLayout;
    exploreRow->addWidget(explore_);
    exploreRow->addWidget(explorePoints_);
    exploreRow->addWidget(exploreProgress_, 1);
    exploreRow->addStretch();
    exploreRow->addWidget(recording_);
    getLayout()->addLayout(exploreRow);
    getLayout()->addWidget(status_);
    getLayout()->addWidget(errorLabel_);

    connect(targetSlider_, &QSlider::valueChanged, this, [this](int v) {
        if (static_cast<int>(std::lround(target_)) % 360 != v) setTargetDegrees(v);
    });
    connect(run_, &QPushButton::toggled, this, [this](bool on) {
        if (on != isControllerRunning()) setControllerRunning(on);
    });
    connect(explore_, &QPushButton::toggled, this, [this](bool on) {
        if (on != isExploring()) setExploring(on);
    });
    connect(recording_, &QPushButton::toggled, this, [this](bool on) { setRecording(on); });
    connect(connect_, &QPushButton::clicked, this, [this] {
        auto* p = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
        if (p) setDeviceConnected(!p->isOperational());
    });
    display_.setInterval(ChangeCoalescer::intervalMs);
    connect(&display_, &QTimer::timeout, this, &PendulumVisualizer::showLoop);
    refresh();
}

PendulumVisualizer::~PendulumVisualizer() {
    display_.stop();
    if (loop_) loop_->stop();  // joins: nothing runs on the objects after this
    releaseBusy();
}

bool PendulumVisualizer::isControllerRunning() const { return loop_ && loop_->isRunning() && !loop_->isExploring(); }

bool PendulumVisualizer::isExploring() const { return loop_ && loop_->isRunning() && loop_->isExploring(); }

void PendulumVisualizer::markBusy(const std::vector<FWSerializable*>& used) {
    if (!context()) return;
    // What another job has marked already is left to that job to free.
    for (FWSerializable* object : used) {
        if (object && !context()->isBusy(object)) {
            context()->setBusy(object->id(), true);
            busyIds_.push_back(object->id());
        }
    }
}

long long PendulumVisualizer::loopSteps() const { return loop_ ? loop_->state().steps : 0; }

void PendulumVisualizer::releaseBusy() {
    if (context())
        for (qint64 id : busyIds_) context()->setBusy(id, false);
    busyIds_.clear();
}

void PendulumVisualizer::showLoop() {
    if (!loop_) return;
    const ControlLoop::State state = loop_->state();
    if (!state.running) {
        finishLoop();  // the thread has ended: nothing below waits
        if (!state.error.empty())
            showError(tr("Controller stopped: %1").arg(QString::fromStdString(state.error)));
        return;
    }
    // Pass the loop's notifications on, between its steps only.
    {
        std::unique_lock<std::mutex> lock(FWModelLock::mutex(), std::try_to_lock);
        if (lock.owns_lock())
            for (FWSerializable* changed : loop_->changes().take()) changed->contentsChanged();
    }
    angle_ = wrap360(state.angleDegrees);
    motor_ = state.motorCommand;
    if (loop_->isExploring()) exploreProgress_->setValue(static_cast<int>(state.steps));
    values_->setText(tr("angle %1°   speed %2°/s   motor %3   target %4°   loop %5 steps")
                         .arg(angle_, 0, 'f', 1)
                         .arg(state.speedDegreesPerSecond, 0, 'f', 1)
                         .arg(motor_, 0, 'f', 2)
                         .arg(target_, 0, 'f', 0)
                         .arg(state.steps));
    drawing_->update();
}

void PendulumVisualizer::finishLoop() {
    display_.stop();
    // Once per loop: an ended loop is finished again when the next starts.
    const bool first = loop_ && !loopFinished_;
    loopFinished_ = true;
    const bool explored = first && loop_->isExploring();
    if (loop_) {
        loop_->stop();  // joins a thread that has ended or ends after its step
        for (FWSerializable* changed : loop_->changes().take()) changed->contentsChanged();
    }
    releaseBusy();
    if (explored) {
        pushExploration();
    } else if (auto* controller = dynamic_cast<PendulumController*>(
                   first && context() && controllerId_ ? context()->findById(controllerId_) : nullptr)) {
        controller->clearObservedValues();  // no stale evidence on the graph
    }
    exploreProgress_->setVisible(false);
    explorePoints_->setEnabled(true);
    const QSignalBlocker blockRun(run_);
    run_->setChecked(false);
    run_->setText(tr("Run controller"));
    const QSignalBlocker blockExplore(explore_);
    explore_->setChecked(false);
    explore_->setText(tr("Explore"));
    refresh();
}

void PendulumVisualizer::pushExploration() {
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    if (!pendulum || pendulum->recordedSteps() <= stepsBeforeExploring_) return;
    const int columns = static_cast<int>(pendulum->quantities().size());
    const std::vector<double>& trace = pendulum->trace();
    std::vector<double> appended(trace.begin() + static_cast<std::ptrdiff_t>(stepsBeforeExploring_) * columns,
                                 trace.end());
    const int points = pendulum->recordedSteps() - stepsBeforeExploring_;
    const QString text = tr("Explore %1 points on '%2'").arg(points).arg(pendulum->name());
    if (context()) {
        context()->push(new RecordTraceCommand(context(), text, pendulum->id(), stepsBeforeExploring_,
                                               std::move(appended)));
        context()->showStatus(tr("Explored %1 points on '%2'").arg(points).arg(pendulum->name()));
    }
}

bool PendulumVisualizer::setExploring(bool on, int points) {
    const QSignalBlocker block(explore_);
    if (!on) {
        if (isExploring()) {
            loop_->requestStop();  // the display tick finishes it
            status_->setText(tr("stopping the exploration…"));
        }
        explore_->setChecked(isExploring());
        return true;
    }
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    if (isExploring()) return true;
    if (!pendulum || isControllerRunning() || (context() && context()->isBusy(pendulum))) {
        showError(tr("Cannot explore while '%1' is in use (stop the controller or the job using it first)")
                      .arg(pendulum ? pendulum->name() : QString()));
        explore_->setChecked(false);
        return false;
    }
    if (!setDeviceConnected(true)) {
        explore_->setChecked(false);
        return false;
    }
    if (loop_) finishLoop();  // the last loop, ended: freed before the next
    showError(QString());
    const int count = points > 0 ? points : explorePoints_->value();
    stepsBeforeExploring_ = pendulum->recordedSteps();
    markBusy({pendulum});
    loop_ = std::make_unique<ControlLoop>(*pendulum);
    loopFinished_ = false;
    loop_->setStepLimit(count);
    // A device runs at its data step; a simulation as fast as it goes.
    const auto period = pendulum->needsConnection()
                            ? std::chrono::microseconds(std::llround(pendulum->stepSeconds() * 1e6))
                            : std::chrono::microseconds(0);
    loop_->start(period);
    exploreProgress_->setRange(0, count);
    exploreProgress_->setValue(0);
    exploreProgress_->setVisible(true);
    explorePoints_->setEnabled(false);
    explore_->setChecked(true);
    explore_->setText(tr("Stop exploring"));
    display_.start();
    refresh();
    return true;
}

void PendulumVisualizer::setRecording(bool on) {
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    if (!pendulum || pendulum->isRecording() == on) return;
    if (context()) {
        // As an edit of the parameter in the properties window: undoable.
        if (!context()->push(new PropertyChangeCommand(context(), pendulum->id(), QStringLiteral("PendulumBaseModel"),
                                                       QStringLiteral("recording"), on)))
            showError(tr("Cannot switch recording: %1").arg(context()->lastRefusal()));
    } else {
        pendulum->setRecording(on);
        pendulum->contentsChanged();
    }
    refresh();
}

void PendulumVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    refresh();
}

void PendulumVisualizer::setTargetDegrees(double degrees) {
    target_ = wrap360(degrees);
    if (loop_) loop_->setTargetDegrees(target_);
    const QSignalBlocker block(targetSlider_);
    targetSlider_->setValue(static_cast<int>(std::lround(target_)) % 360);
    refresh();
}

void PendulumVisualizer::refresh() {
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    if (!pendulum) return;
    if (isControllerRunning() || isExploring()) return;  // the loop owns the pendulum: showLoop displays it
    if (auto* sim = dynamic_cast<SimulatedPendulum*>(pendulum)) {
        angle_ = sim->angleDegrees();
        motor_ = sim->appliedMotorCommand();
    } else {
        const PendulumBaseModel::Observation o = pendulum->currentObservation();
        angle_ = wrap360(o.angleDegrees);
        motor_ = pendulum->motorCommand();
    }
    const PendulumBaseModel::Observation o = pendulum->currentObservation();
    values_->setText(tr("angle %1°   speed %2°/s   motor %3   target %4°   recorded %5 steps")
                         .arg(angle_, 0, 'f', 1)
                         .arg(o.speedDegreesPerSecond, 0, 'f', 1)
                         .arg(motor_, 0, 'f', 2)
                         .arg(target_, 0, 'f', 0)
                         .arg(pendulum->recordedSteps()));
    connect_->setText(pendulum->isOperational() ? tr("Disconnect") : tr("Connect"));
    {
        const QSignalBlocker block(recording_);
        recording_->setChecked(pendulum->isRecording());
    }
    status_->setText(tr("%1 '%2': %3%4")
                         .arg(pendulum->getType(), pendulum->name(), pendulum->status(),
                              isControllerRunning() ? tr(" — controller running") : QString()));
    drawing_->update();
}

QString PendulumVisualizer::shownText() const { return values_->text(); }
QString PendulumVisualizer::shownStatus() const { return status_->text(); }

void PendulumVisualizer::showError(const QString& message) {
    errorLabel_->setMessage(message, context());
}

PendulumController* PendulumVisualizer::findController() const {
    FWSerializable* self = getConnectedSerializable();
    if (!self) return nullptr;
    std::vector<PendulumController*> all;
    collectControllers(self->root(), all);
    for (PendulumController* c : all)
        if (c->pendulum() == self) return c;
    std::vector<PendulumController*> unbound;
    for (PendulumController* c : all)
        if (!c->pendulum()) unbound.push_back(c);
    return unbound.size() == 1 ? unbound.front() : nullptr;
}

bool PendulumVisualizer::setControllerRunning(bool on) {
    const QSignalBlocker block(run_);
    if (!on) {
        if (isControllerRunning()) {
            // The loop stops after its step; the display tick finishes it,
            // so the window never waits for a serial pendulum's frame.
            loop_->requestStop();
            run_->setChecked(false);
            status_->setText(tr("stopping the controller…"));
            return true;
        }
        finishLoop();
        return true;
    }
    if (isControllerRunning()) return true;
    if (isExploring()) {
        showError(tr("Stop exploring before running the controller"));
        run_->setChecked(false);
        return false;
    }
    PendulumController* controller = findController();
    if (!controller) {
        showError(tr("No PendulumController in this setup drives '%1'; add one and link it to this pendulum")
                      .arg(getConnectedSerializable() ? getConnectedSerializable()->name() : QString()));
        run_->setChecked(false);
        return false;
    }
    try {
        controller->validate();
    } catch (const FWError& e) {
        showError(tr("Cannot run the controller: %1").arg(errorText(e)));
        run_->setChecked(false);
        return false;
    }
    if (!setDeviceConnected(true)) {
        run_->setChecked(false);
        return false;
    }
    if (loop_) finishLoop();  // the last loop, ended: freed before the next
    showError(QString());
    controller->resetPolicy();
    // The loop thread owns the pendulum, the controller and its graph while
    // it runs: no edits of them meanwhile.
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    markBusy({pendulum, controller, controller->graph()});
    controllerId_ = controller->id();
    loop_ = std::make_unique<ControlLoop>(*controller, *pendulum);
    loopFinished_ = false;
    loop_->setTargetDegrees(target_);
    loop_->start(std::chrono::microseconds(std::llround(pendulum->stepSeconds() * 1e6)));
    run_->setChecked(true);
    run_->setText(tr("Stop controller"));
    display_.start();
    refresh();
    return true;
}

bool PendulumVisualizer::setDeviceConnected(bool on) {
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    if (!pendulum || !pendulum->needsConnection() || pendulum->isOperational() == on) return true;
    if (!on && loop_) finishLoop();  // never drive a closing port: wait for the loop's step
    try {
        if (on)
            pendulum->connectDevice();
        else
            pendulum->disconnectDevice();
    } catch (const FWError& e) {
        showError(tr("Cannot connect: %1").arg(errorText(e)));
        refresh();
        return false;
    }
    showError(QString());
    refresh();
    return true;
}

void PendulumVisualizer::controlStep() {
    if (isControllerRunning()) return;  // the loop steps
    auto* pendulum = dynamic_cast<PendulumBaseModel*>(getConnectedSerializable());
    PendulumController* controller = findController();
    if (!pendulum || !controller) {
        setControllerRunning(false);
        showError(tr("The controller or the pendulum is gone; stopped"));
        return;
    }
    try {
        const double command = controller->chooseCommand(pendulum->currentObservation(), target_);
        pendulum->setMotorCommand(command);
        pendulum->step();
    } catch (const FWError& e) {
        setControllerRunning(false);
        showError(tr("Controller stopped: %1").arg(errorText(e)));
    } catch (const std::exception& e) {
        setControllerRunning(false);
        showError(tr("Controller stopped: %1").arg(QString::fromLocal8Bit(e.what())));
    }
    refresh();
}
