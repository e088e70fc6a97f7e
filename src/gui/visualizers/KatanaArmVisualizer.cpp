#include "gui/visualizers/KatanaArmVisualizer.h"

#include "datasources/katana/KatanaBaseModel.h"
#include "datasources/katana/SimulatedKatana.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/commands/PropertyChangeCommand.h"
#include "gui/commands/RecordTraceCommand.h"
#include "gui/jobs/JobRunner.h"
#include "gui/views/ViewRegistry.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <climits>
#include <cmath>
#include <iterator>
#include <random>

REGISTER_VISUALIZER(KatanaBaseModel, KatanaArmVisualizer, "arm", "Katana arm (side and top view, jogging)")

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double tenthsPerRadian = 1800.0 / pi;

double degrees(double radians) { return radians * 180.0 / pi; }

// The part of KNI's frame each view shows (mm): the whole reach around the
// base and the table below it.
constexpr double sideLeft = -700, sideRight = 700, sideBottom = -260, sideTop = 700;
constexpr double topExtent = 700;
// Grid steps to choose from (mm): the finest whose numbers do not collide.
constexpr double gridSteps[] = {100, 200, 250, 500};

const QColor armColour(0x30, 0x50, 0x90);
const QColor targetPoseColour(0x80, 0x80, 0x80);
const QColor targetPointColour(0xd0, 0x30, 0x30);
const QColor trailColour(0x2a, 0x9d, 0x4a);
const QColor tableColour(0xc8, 0xb8, 0xa0);
const QColor columnColour(0xd8, 0xd8, 0xd8);

// The observation as a data point: the quantities of KatanaBaseModel in order.
std::vector<double> observationOf(const KatanaBaseModel& arm) {
    const katana::JointAngles q = arm.jointAngles();
    const katana::JointAngles t = arm.targetAngles();
    const katana::Point tip = katana::tipPosition(q);
    return {q[0], q[1], q[2], q[3], tip.x, tip.y, tip.z, t[0], t[1], t[2], t[3]};
}

// One view's mapping from millimetres to pixels, the same scale on both
// axes, `up` growing upwards on screen.
struct Projection {
    QRectF plot;
    double left = 0, bottom = 0, scale = 1;
    QPointF map(double across, double up) const {
        return {plot.left() + (across - left) * scale, plot.bottom() - (up - bottom) * scale};
    }
};

Projection fit(const QRectF& area, double left, double right, double bottom, double top) {
    Projection p;
    p.scale = std::max(1e-6, std::min(area.width() / (right - left), area.height() / (top - bottom)));
    const double w = (right - left) * p.scale, h = (top - bottom) * p.scale;
    p.plot = QRectF(area.left() + (area.width() - w) / 2, area.top() + (area.height() - h) / 2, w, h);
    p.left = left;
    p.bottom = bottom;
    return p;
}
}  // namespace

// What one reaching-movements run shares between the worker and the view.
struct KatanaArmVisualizer::Run {
    std::shared_ptr<FWRoot> copy;
    KatanaBaseModel* worker = nullptr;  // in `copy`
    qint64 armId = 0;
    int points = 0;
    int done = 0;
    int stepsBefore = 0;       // the arm's trace length when the run started
    int copyStepsTaken = 0;    // rows of the copy's trace already copied back
    std::mt19937_64 seeds;     // one seed per chunk
    qint64 chunkSeed = 0;
    std::vector<double> appended;
};

// The two projections side by side, with their axes in millimetres.
class KatanaArmVisualizer::Drawing : public QWidget {
public:
    explicit Drawing(KatanaArmVisualizer* owner) : QWidget(owner), owner_(owner) {
        setMinimumSize(300, 300);
        setObjectName(QStringLiteral("katanaDrawing"));
    }

    Projection sideProjection() const { return fit(panelArea(0), sideLeft, sideRight, sideBottom, sideTop); }
    Projection topProjection() const { return fit(panelArea(1), -topExtent, topExtent, -topExtent, topExtent); }

    // The coordinate across the side view: the distance along the arm's
    // vertical plane (the plane A1 turns), so the arm's own points show at
    // their true radial distance and other points as projected onto it.
    double along(const katana::Point& p) const {
        const double a1 = owner_->shownAngles_[0];
        return p.x * std::cos(a1) + p.y * std::sin(a1);
    }
    QPointF side(const katana::Point& p) const { return sideProjection().map(along(p), p.z); }
    QPointF top(const katana::Point& p) const { return topProjection().map(p.x, p.y); }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        p.fillRect(rect(), palette().base());
        const KatanaBaseModel* arm = owner_->arm();
        const double columnRadius = arm ? arm->collisionLimits().baseColumnRadius : 90;
        const double tableMargin = arm ? arm->collisionLimits().tableMargin : 30;
        const double table = -katana::basePlateDepth;

        // Side view.
        const Projection s = sideProjection();
        drawFrame(p, s, {tr("Side (the arm's plane)"), tr("Side")},
                  {tr("distance in the arm's plane (mm)"), tr("distance (mm)"), tr("r (mm)")}, tr("z (mm)"), sideLeft,
                  sideRight, sideBottom, sideTop);
        p.save();
        p.setClipRect(s.plot);
        p.setPen(Qt::NoPen);
        p.setBrush(tableColour);
        p.drawRect(QRectF(s.map(sideLeft, table), s.map(sideRight, sideBottom)).normalized());
        p.setBrush(columnColour);
        p.drawRect(QRectF(s.map(-columnRadius, 0), s.map(columnRadius, table)).normalized());
        p.setPen(QPen(tableColour.darker(150), 2));
        p.drawLine(s.map(sideLeft, table), s.map(sideRight, table));
        p.setPen(QPen(tableColour.darker(150), 1, Qt::DashLine));
        p.drawLine(s.map(sideLeft, table + tableMargin), s.map(sideRight, table + tableMargin));
        drawTrail(p, [this](const katana::Point& q) { return side(q); });
        drawArm(p, owner_->targetPoints_, [this](const katana::Point& q) { return side(q); }, true);
        drawArm(p, owner_->shownPoints_, [this](const katana::Point& q) { return side(q); }, false);
        if (owner_->targetPoint_) drawTargetPoint(p, side(*owner_->targetPoint_));
        p.restore();

        // Top view.
        const Projection t = topProjection();
        drawFrame(p, t, {tr("Top")}, {tr("x (mm)")}, tr("y (mm)"), -topExtent, topExtent, -topExtent, topExtent);
        p.save();
        p.setClipRect(t.plot);
        p.setPen(QPen(targetPoseColour, 1, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        const QPointF centre = t.map(0, 0);
        p.drawEllipse(centre, katana::reach * t.scale, katana::reach * t.scale);
        p.setPen(Qt::NoPen);
        p.setBrush(columnColour);
        p.drawEllipse(centre, columnRadius * t.scale, columnRadius * t.scale);
        drawTrail(p, [this](const katana::Point& q) { return top(q); });
        drawArm(p, owner_->targetPoints_, [this](const katana::Point& q) { return top(q); }, true);
        drawArm(p, owner_->shownPoints_, [this](const katana::Point& q) { return top(q); }, false);
        if (owner_->targetPoint_) drawTargetPoint(p, top(*owner_->targetPoint_));
        p.restore();
    }

private:
    // The room around a plot for the axes' numbers and titles.
    QMarginsF axisRoom() const {
        const QFontMetrics fm(font());
        return QMarginsF(fm.horizontalAdvance(QStringLiteral("\u2212600")) + fm.height() + 14, fm.height() + 8, 10,
                         2 * fm.height() + 14);
    }

    // Side by side when that gives the larger drawing, else one above the other.
    bool stacked() const {
        const QMarginsF m = axisRoom();
        const double w = width() - 2 * (m.left() + m.right()), h = height() - m.top() - m.bottom();
        const double wStacked = width() - m.left() - m.right(), hStacked = height() - 2 * (m.top() + m.bottom());
        auto scaleOf = [](double pw, double ph) {
            return std::min({pw / (sideRight - sideLeft), ph / (sideTop - sideBottom), pw / (2 * topExtent),
                             ph / (2 * topExtent)});
        };
        return scaleOf(wStacked, hStacked / 2) > scaleOf(w / 2, h);
    }

    QRectF panelArea(int panel) const {
        QRectF whole;
        if (stacked()) {
            // The side view is flatter: give it its share of the height.
            const double sideShare = (sideTop - sideBottom) / (sideTop - sideBottom + 2 * topExtent);
            const double split = height() * sideShare;
            whole = panel == 0 ? QRectF(0, 0, width(), split) : QRectF(0, split, width(), height() - split);
        } else {
            const double half = width() / 2.0;
            whole = QRectF(panel * half, 0, half, height());
        }
        return whole.marginsRemoved(axisRoom());
    }

    static QString millimetres(double v) {
        // A real minus sign: the numbers line up with the positive ones.
        return v < 0 ? QStringLiteral("\u2212%1").arg(-v, 0, 'f', 0) : QString::number(v, 'f', 0);
    }

    // The finest grid step whose numbers keep apart at this scale.
    double gridStepFor(const Projection& pr) const {
        const QFontMetrics fm(font());
        const double widest = fm.horizontalAdvance(QStringLiteral("\u2212600")) + 10;
        for (double step : gridSteps)
            if (step * pr.scale >= widest) return step;
        return gridSteps[std::size(gridSteps) - 1];
    }

    // The first title that fits `room`, else the last one elided.
    QString fitting(const QStringList& titles, double room) const {
        const QFontMetrics fm(font());
        for (const QString& t : titles)
            if (fm.horizontalAdvance(t) <= room) return t;
        return fm.elidedText(titles.back(), Qt::ElideRight, static_cast<int>(room));
    }

    void drawFrame(QPainter& p, const Projection& pr, const QStringList& titles, const QStringList& acrossTitles,
                   const QString& upTitle, double left, double right, double bottom, double top) const {
        const QFontMetrics fm(font());
        const double step = gridStepFor(pr);
        p.setPen(QPen(QColor(0xe4, 0xe4, 0xe4), 1));
        for (double v = std::ceil(left / step) * step; v <= right; v += step)
            p.drawLine(pr.map(v, bottom), pr.map(v, top));
        for (double v = std::ceil(bottom / step) * step; v <= top; v += step)
            p.drawLine(pr.map(left, v), pr.map(right, v));
        p.setPen(QPen(palette().text().color(), 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(pr.plot);
        for (double v = std::ceil(left / step) * step; v <= right; v += step) {
            const QPointF at = pr.map(v, bottom);
            p.drawLine(at, at + QPointF(0, 4));
            p.drawText(QRectF(at.x() - 40, at.y() + 5, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                       millimetres(v));
        }
        for (double v = std::ceil(bottom / step) * step; v <= top; v += step) {
            const QPointF at = pr.map(left, v);
            p.drawLine(at, at - QPointF(4, 0));
            const QString text = millimetres(v);
            const double w = fm.horizontalAdvance(text);
            p.drawText(QRectF(at.x() - 7 - w, at.y() - fm.height() / 2.0, w, fm.height()),
                       Qt::AlignRight | Qt::AlignVCenter, text);
        }
        p.drawText(QRectF(pr.plot.left() - 20, pr.plot.bottom() + fm.height() + 6, pr.plot.width() + 40, fm.height()),
                   Qt::AlignHCenter | Qt::AlignTop, fitting(acrossTitles, pr.plot.width() + 40));
        p.save();
        const double numbersWidth = fm.horizontalAdvance(QStringLiteral("\u2212600")) + 8;
        p.translate(pr.plot.left() - numbersWidth - fm.height() / 2.0 - 2, pr.plot.center().y());
        p.rotate(-90);
        p.drawText(QRectF(-pr.plot.height() / 2, -fm.height() / 2.0, pr.plot.height(), fm.height()),
                   Qt::AlignCenter, upTitle);
        p.restore();
        QFont bold = font();
        bold.setBold(true);
        p.setFont(bold);
        const QFontMetrics boldMetrics(bold);
        QString title = titles.back();
        for (const QString& t : titles)
            if (boldMetrics.horizontalAdvance(t) <= pr.plot.width()) {
                title = t;
                break;
            }
        p.drawText(QRectF(pr.plot.left(), pr.plot.top() - fm.height() - 4, pr.plot.width(), fm.height()),
                   Qt::AlignLeft | Qt::AlignBottom, title);
        p.setFont(font());
    }

    template <class Map>
    void drawArm(QPainter& p, const katana::ArmPoints& a, Map map, bool isTarget) const {
        const QPointF points[] = {map(a.shoulder), map(a.elbow), map(a.wrist), map(a.tcp)};
        if (isTarget) {
            p.setPen(QPen(targetPoseColour, 2, Qt::DashLine, Qt::RoundCap));
            p.setBrush(Qt::NoBrush);
            p.drawPolyline(points, 4);
            p.drawEllipse(points[3], 7, 7);
            return;
        }
        p.setPen(QPen(armColour, 7, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawPolyline(points, 4);
        p.setPen(QPen(palette().base().color(), 1.5));
        p.setBrush(armColour.darker(130));
        for (int i = 0; i < 3; ++i) p.drawEllipse(points[i], 5, 5);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0xf0, 0xa0, 0x20));
        p.drawEllipse(points[3], 6, 6);
    }

    template <class Map>
    void drawTrail(QPainter& p, Map map) const {
        const std::deque<katana::Point>& trail = owner_->trail_;
        if (trail.size() < 2) return;
        QPolygonF line;
        for (const katana::Point& q : trail) line << map(q);
        p.setPen(QPen(trailColour, 1.5));
        p.setBrush(Qt::NoBrush);
        p.drawPolyline(line);
    }

    static void drawTargetPoint(QPainter& p, const QPointF& at) {
        p.setPen(QPen(targetPointColour, 2));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(at, 8, 8);
        p.drawLine(at - QPointF(12, 0), at + QPointF(12, 0));
        p.drawLine(at - QPointF(0, 12), at + QPointF(0, 12));
    }

    KatanaArmVisualizer* owner_;
};

KatanaArmVisualizer::KatanaArmVisualizer(KatanaBaseModel* arm, EditorContext* context, QWidget* parentWidget)
    : BasicSerializableVisualizer(arm, parentWidget), drawing_(new Drawing(this)), values_(new QLabel),
      status_(new QLabel), recordedCount_(new QLabel), errorLabel_(new ErrorLine(QStringLiteral("katanaError"))),
      recording_(new QPushButton(tr("Recording"))), stop_(new QPushButton(tr("Stop"))),
      connect_(new QPushButton(tr("Connect"))), reaching_(new QPushButton(tr("Record reaching movements…"))),
      cancel_(new QPushButton(tr("Cancel"))), progress_(new QProgressBar), jobs_(new JobRunner(context, this)) {
    // Status lines wrap rather than widen the dock as their text changes.
    values_->setWordWrap(true);
    status_->setWordWrap(true);
    recordedCount_->setWordWrap(true);
    setContext(context);
    values_->setObjectName(QStringLiteral("katanaValues"));
    status_->setObjectName(QStringLiteral("katanaStatus"));
    recordedCount_->setObjectName(QStringLiteral("katanaRecorded"));
    recording_->setObjectName(QStringLiteral("katanaRecording"));
    recording_->setCheckable(true);
    recording_->setToolTip(tr("Record a data point every control step (the arm's 'recording' parameter)"));
    stop_->setObjectName(QStringLiteral("katanaStop"));
    stop_->setToolTip(tr("Stop the arm where it is"));
    connect_->setObjectName(QStringLiteral("katanaConnect"));
    connect_->setVisible(arm && arm->needsConnection());
    reaching_->setObjectName(QStringLiteral("katanaReaching"));
    reaching_->setToolTip(tr("Record N data points of random collision-free reaching moves (training data)"));
    cancel_->setObjectName(QStringLiteral("katanaCancelReaching"));
    progress_->setObjectName(QStringLiteral("katanaReachingProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("idle"));

    // Two fixed lines, not wrapped: a dock does not give a wrapped label
    // the height it needs, and its lines would cover the drawing.
    auto* legend = new QLabel(
        tr("<span style='color:%1'>&#9644;</span> arm &nbsp; <span style='color:%2'>&#9679;</span> gripper centre "
           "&nbsp; <span style='color:%3'>- - -</span> target pose &nbsp; <span style='color:%4'>&#8853;</span> "
           "target point<br><span style='color:%5'>&#9644;</span> path of the last %6 steps &nbsp; "
           "<span style='color:%7'>&#9632;</span> table, dashed: the filter's margin &nbsp; "
           "<span style='color:%8'>&#9632;</span> base column")
            .arg(armColour.name(), QColor(0xf0, 0xa0, 0x20).name(), targetPoseColour.name(), targetPointColour.name(),
                 trailColour.name())
            .arg(trailLength)
            .arg(tableColour.darker(120).name(), columnColour.darker(120).name()));
    legend->setObjectName(QStringLiteral("katanaLegend"));
    getLayout()->addWidget(drawing_, 1);
    getLayout()->addWidget(legend);
    getLayout()->addWidget(values_);
    auto* joints = new QGridLayout;
    for (int j = 0; j < katana::jointCount; ++j) {
        const katana::JointSpec& spec = katana::joints()[static_cast<std::size_t>(j)];
        auto* slider = new QSlider(Qt::Horizontal);
        slider->setObjectName(QStringLiteral("katanaJoint%1").arg(j + 1));
        slider->setRange(static_cast<int>(std::ceil(spec.minimum * tenthsPerRadian)),
                         static_cast<int>(std::floor(spec.maximum * tenthsPerRadian)));
        slider->setSingleStep(10);
        slider->setPageStep(100);
        slider->setToolTip(tr("Target angle of %1: %2° to %3°")
                               .arg(QLatin1String(spec.name))
                               .arg(degrees(spec.minimum), 0, 'f', 1)
                               .arg(degrees(spec.maximum), 0, 'f', 1));
        auto* value = new QLabel;
        value->setMinimumWidth(QFontMetrics(value->font()).horizontalAdvance(QStringLiteral("000.0°")) + 4);
        value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        sliders_[static_cast<std::size_t>(j)] = slider;
        sliderValues_[static_cast<std::size_t>(j)] = value;
        joints->addWidget(new QLabel(QLatin1String(spec.name)), j, 0);
        joints->addWidget(slider, j, 1);
        joints->addWidget(value, j, 2);
        connect(slider, &QSlider::valueChanged, this, [this, j](int tenths) {
            sliderValues_[static_cast<std::size_t>(j)]->setText(
                QStringLiteral("%1°").arg(tenths / 10.0, 0, 'f', 1));
            jogJoint(j, tenths / tenthsPerRadian);
        });
    }
    joints->setColumnStretch(1, 1);
    getLayout()->addLayout(joints);
    auto* row = new QHBoxLayout;
    row->addWidget(recording_);
    row->addWidget(recordedCount_);
    row->addStretch(1);
    row->addWidget(stop_);
    row->addWidget(connect_);
    getLayout()->addLayout(row);
    auto* reachingRow = new QHBoxLayout;
    reachingRow->addWidget(reaching_);
    reachingRow->addWidget(progress_, 1);
    reachingRow->addWidget(cancel_);
    getLayout()->addLayout(reachingRow);
    getLayout()->addWidget(status_);
    getLayout()->addWidget(errorLabel_);

    connect(recording_, &QPushButton::toggled, this, [this](bool on) { setRecording(on); });
    connect(stop_, &QPushButton::clicked, this, &KatanaArmVisualizer::stopArm);
    connect(connect_, &QPushButton::clicked, this, [this] {
        KatanaBaseModel* a = this->arm();
        if (!a) return;
        try {
            if (a->isOperational())
                a->disconnectDevice();
            else
                a->connectDevice();
            showError(QString());
        } catch (const FWError& e) {
            showError(tr("Cannot connect: %1").arg(errorText(e)));
        }
        a->contentsChanged();
    });
    connect(reaching_, &QPushButton::clicked, this, &KatanaArmVisualizer::askAndRecordReachingMovements);
    connect(cancel_, &QPushButton::clicked, this, &KatanaArmVisualizer::cancelRecording);
    connect(jobs_, &JobRunner::finished, this, &KatanaArmVisualizer::finishRun);
    connect(&stepper_, &QTimer::timeout, this, &KatanaArmVisualizer::stepArm);

    if (arm) {
        // The path so far: the end of the recorded trace, if any.
        const int steps = arm->recordedSteps();
        for (int k = std::max(0, steps - trailLength); k < steps; ++k) trail_.push_back(arm->recordedTip(k));
        stepper_.setInterval(std::max(1, static_cast<int>(std::lround(arm->stepSeconds() * 1000))));
    }
    syncSliders();
    refresh();
}

KatanaArmVisualizer::~KatanaArmVisualizer() {
    stepper_.stop();
    disconnect(jobs_, nullptr, this, nullptr);  // the runner's end must not reach a half-destroyed view
}

KatanaBaseModel* KatanaArmVisualizer::arm() const { return dynamic_cast<KatanaBaseModel*>(getConnectedSerializable()); }

QWidget* KatanaArmVisualizer::drawing() const { return drawing_; }

void KatanaArmVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    if (!stepper_.isActive()) syncSliders();  // a loaded or undone pose; never while the user jogs
    refresh();
}

void KatanaArmVisualizer::syncSliders() {
    const KatanaBaseModel* a = arm();
    if (!a) return;
    const katana::JointAngles target = a->targetAngles();
    for (int j = 0; j < katana::jointCount; ++j) {
        QSlider* slider = sliders_[static_cast<std::size_t>(j)];
        const QSignalBlocker block(slider);
        slider->setValue(static_cast<int>(std::lround(target[static_cast<std::size_t>(j)] * tenthsPerRadian)));
        sliderValues_[static_cast<std::size_t>(j)]->setText(
            QStringLiteral("%1°").arg(slider->value() / 10.0, 0, 'f', 1));
    }
}

void KatanaArmVisualizer::rememberTip(const katana::Point& tip) {
    if (!trail_.empty()) {
        const katana::Point& last = trail_.back();
        if (last.x == tip.x && last.y == tip.y && last.z == tip.z) return;
    }
    trail_.push_back(tip);
    while (trail_.size() > static_cast<std::size_t>(trailLength)) trail_.pop_front();
}

bool KatanaArmVisualizer::jogJoint(int joint, double radians) {
    KatanaBaseModel* a = arm();
    if (!a || joint < 0 || joint >= katana::jointCount) return false;
    katana::JointAngles target = a->targetAngles();
    target[static_cast<std::size_t>(joint)] = radians;
    return jogTo(target);
}

bool KatanaArmVisualizer::jogTo(const katana::JointAngles& target) {
    KatanaBaseModel* a = arm();
    if (!a) return false;
    if (recordingRun_ || (context() && context()->isBusy(a))) {
        showError(tr("'%1' is in use by a running job; jog it when the job is done").arg(a->name()));
        syncSliders();
        return false;
    }
    bool whole = false;
    try {
        if (a->needsConnection() && !a->isOperational()) a->connectDevice();
        whole = a->moveTo(target);
    } catch (const FWError& e) {
        showError(tr("Cannot move the arm: %1").arg(errorText(e)));
        syncSliders();
        a->contentsChanged();
        return false;
    }
    if (whole)
        showError(QString());
    else
        showError(tr("The collision filter shortened the move: %1").arg(a->lastStopReason()));
    // The sliders show where the arm is going: a shortened move's end.
    syncSliders();
    if (a->isMoving() && !stepper_.isActive()) stepper_.start();
    a->contentsChanged();
    return whole;
}

void KatanaArmVisualizer::stepArm() {
    KatanaBaseModel* a = arm();
    if (!a) {
        stepper_.stop();
        return;
    }
    try {
        a->step();
        a->setLiveValues(observationOf(*a));
    } catch (const FWError& e) {
        stepper_.stop();
        showError(tr("The arm stopped: %1").arg(errorText(e)));
    }
    rememberTip(a->tipPosition());
    if (!a->isMoving()) stepper_.stop();
    a->contentsChanged();
}

void KatanaArmVisualizer::stopArm() {
    KatanaBaseModel* a = arm();
    stepper_.stop();
    if (!a || recordingRun_) return;
    try {
        a->stop();
    } catch (const FWError& e) {
        showError(tr("Cannot stop the arm: %1").arg(errorText(e)));
    }
    syncSliders();
    a->contentsChanged();
}

void KatanaArmVisualizer::setRecording(bool on) {
    KatanaBaseModel* a = arm();
    if (!a || a->isRecording() == on) return;
    // A parameter edit reloads the arm's parameters, and a simulated arm's
    // pose among them, which ends its move: the move is sent again after it.
    const bool wasMoving = a->isMoving();
    const katana::JointAngles target = a->targetAngles();
    if (context()) {
        // As an edit of the parameter in the properties window: undoable.
        if (!context()->push(new PropertyChangeCommand(context(), a->id(), QStringLiteral("KatanaBaseModel"),
                                                       QStringLiteral("recording"), on)))
            showError(tr("Cannot switch recording: %1").arg(context()->lastRefusal()));
    } else {
        a->setRecording(on);
        a->contentsChanged();
    }
    if (wasMoving && !a->isMoving()) {
        try {
            a->moveTo(target);
        } catch (const FWError& e) {
            showError(tr("Cannot move the arm: %1").arg(errorText(e)));
        }
        if (a->isMoving() && !stepper_.isActive()) stepper_.start();
    }
    refresh();
}

void KatanaArmVisualizer::setTargetPoint(const katana::Point& point) {
    targetPoint_ = point;
    refresh();
}

void KatanaArmVisualizer::clearTargetPoint() {
    targetPoint_.reset();
    refresh();
}

void KatanaArmVisualizer::refresh() {
    const KatanaBaseModel* a = arm();
    if (!a) return;
    shownAngles_ = a->jointAngles();
    shownPoints_ = katana::armPoints(shownAngles_);
    targetPoints_ = katana::armPoints(a->targetAngles());
    rememberTip(shownPoints_.tcp);
    const katana::Point& tip = shownPoints_.tcp;
    values_->setText(tr("A1 %1°  A2 %2°  A3 %3°  A4 %4°\ngripper centre x %5  y %6  z %7 mm, %8")
                         .arg(degrees(shownAngles_[0]), 0, 'f', 1)
                         .arg(degrees(shownAngles_[1]), 0, 'f', 1)
                         .arg(degrees(shownAngles_[2]), 0, 'f', 1)
                         .arg(degrees(shownAngles_[3]), 0, 'f', 1)
                         .arg(tip.x, 0, 'f', 0)
                         .arg(tip.y, 0, 'f', 0)
                         .arg(tip.z, 0, 'f', 0)
                         .arg(a->isMoving() ? tr("moving") : tr("at rest")));
    const int recorded = a->recordedSteps();
    recordedCount_->setText(recorded == 1 ? tr("1 point recorded") : tr("%1 points recorded").arg(recorded));
    {
        const QSignalBlocker block(recording_);
        recording_->setChecked(a->isRecording());
    }
    connect_->setText(a->isOperational() ? tr("Disconnect") : tr("Connect"));
    status_->setText(tr("%1 '%2': %3%4")
                         .arg(a->getType(), a->name(), a->status(),
                              recordingRun_ ? tr(" — recording reaching movements") : QString()));
    updateControls();
    drawing_->update();
}

void KatanaArmVisualizer::updateControls() {
    for (QSlider* s : sliders_) s->setEnabled(!recordingRun_);
    stop_->setEnabled(!recordingRun_);
    recording_->setEnabled(!recordingRun_);
    reaching_->setEnabled(!recordingRun_);
    cancel_->setEnabled(recordingRun_);
}

QString KatanaArmVisualizer::shownText() const { return values_->text(); }
QString KatanaArmVisualizer::shownRecordedCount() const { return recordedCount_->text(); }
QPointF KatanaArmVisualizer::tipMarkerInSideView() const { return drawing_->side(shownPoints_.tcp); }
QPointF KatanaArmVisualizer::tipMarkerInTopView() const { return drawing_->top(shownPoints_.tcp); }

void KatanaArmVisualizer::showError(const QString& message) { errorLabel_->setMessage(message, context()); }

void KatanaArmVisualizer::askAndRecordReachingMovements() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Record reaching movements"));
    auto* form = new QFormLayout(&dialog);
    auto* points = new QSpinBox;
    points->setRange(1, 1000000);
    points->setValue(2000);
    points->setSuffix(tr(" points"));
    auto* seed = new QSpinBox;
    seed->setRange(0, INT_MAX);
    seed->setValue(1);
    form->addRow(tr("Data points"), points);
    form->addRow(tr("Seed"), seed);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() == QDialog::Accepted) recordReachingMovements(points->value(), seed->value());
}

bool KatanaArmVisualizer::recordReachingMovements(int points, qint64 seed) {
    KatanaBaseModel* a = arm();
    if (!a) return false;
    if (recordingRun_) {
        if (context()) context()->showStatus(tr("'%1' is already recording").arg(a->name()));
        return false;
    }
    auto run = std::make_shared<Run>();
    try {
        if (points < 1) throw FWError("the number of points must be at least 1");
        if (a->needsConnection())
            throw FWError("reaching movements are recorded on a simulated arm here; a device arm records them "
                          "while it is jogged with Recording on");
        if (context() && context()->isBusy(a)) throw FWError("the arm is in use by a running job");
        stopArm();
        run->copy = JobRunner::copySetup(a, QStringLiteral("(reaching movements copy)"));
        run->worker = dynamic_cast<KatanaBaseModel*>(run->copy->findById(a->id()));
        if (!run->worker) throw FWError("the setup could not be copied for recording");
    } catch (const FWError& e) {
        showError(tr("Cannot record reaching movements: %1").arg(errorText(e)));
        emit reachingMovementsFinished(false, errorLabel_->message());
        return false;
    }
    showError(QString());
    run->armId = a->id();
    run->points = points;
    run->stepsBefore = a->recordedSteps();
    run->copyStepsTaken = run->worker->recordedSteps();
    run->seeds.seed(static_cast<std::uint64_t>(seed));
    run_ = run;
    recordingRun_ = true;
    progress_->setRange(0, points);
    progress_->setValue(0);
    progress_->setFormat(tr("%v of %m points"));

    JobRunner::Job job;
    job.title = tr("Recording reaching movements on '%1'").arg(a->name());
    job.busy = {a->id()};
    job.cancel = JobRunner::Cancel::FinishStep;
    // The generator is used between steps only: on the GUI thread.
    auto nextChunk = [run] { run->chunkSeed = static_cast<qint64>(run->seeds() >> 1); };
    nextChunk();
    job.step = [this, run](const std::atomic<bool>&) -> JobRunner::Delivery {
        // Only the copy, which nothing else touches while the step runs.
        run->worker->recordReachingMovements(std::min(chunkPoints, run->points - run->done), run->chunkSeed);
        return [this, run] { deliverChunk(run); };
    };
    job.another = [run, nextChunk] {
        if (run->done >= run->points) return false;
        nextChunk();
        return true;
    };
    if (context()) context()->showStatus(tr("Recording %1 reaching-movement points on '%2'").arg(points).arg(a->name()));
    refresh();
    jobs_->start(std::move(job));
    return true;
}

void KatanaArmVisualizer::deliverChunk(const std::shared_ptr<Run>& run) {
    auto* a = dynamic_cast<KatanaBaseModel*>(context() ? context()->findById(run->armId) : getConnectedSerializable());
    if (!a) throw FWError("the arm was deleted while it recorded");
    const std::size_t columns = static_cast<std::size_t>(a->quantities().size());
    const std::vector<double>& trace = run->worker->trace();
    for (std::size_t at = static_cast<std::size_t>(run->copyStepsTaken) * columns; at + columns <= trace.size();
         at += columns) {
        const std::vector<double> row(trace.begin() + static_cast<std::ptrdiff_t>(at),
                                      trace.begin() + static_cast<std::ptrdiff_t>(at + columns));
        a->appendDataPoint(row);
        run->appended.insert(run->appended.end(), row.begin(), row.end());
        ++run->done;
        rememberTip(a->recordedTip(a->recordedSteps() - 1));
    }
    run->copyStepsTaken = run->worker->recordedSteps();
    // The simulated arm stands where the copy's stopped.
    auto* simulated = dynamic_cast<SimulatedKatana*>(a);
    auto* workerSimulated = dynamic_cast<SimulatedKatana*>(run->worker);
    if (simulated && workerSimulated) simulated->setPose(workerSimulated->trueAngles());
    progress_->setValue(std::min(run->done, run->points));
    a->contentsChanged();
}

void KatanaArmVisualizer::cancelRecording() {
    if (!recordingRun_) return;
    jobs_->cancel();
    if (context()) context()->showStatus(tr("Stopping after the current chunk…"));
}

void KatanaArmVisualizer::finishRun(bool ok, const QString& message) {
    const std::shared_ptr<Run> run = run_;
    run_.reset();
    recordingRun_ = false;
    KatanaBaseModel* a = arm();
    QString result;
    if (run && a && !run->appended.empty()) {
        const QString text = tr("Record %1 reaching-movement points on '%2'").arg(run->done).arg(a->name());
        if (context())
            context()->push(new RecordTraceCommand(context(), text, a->id(), run->stepsBefore, std::move(run->appended)));
        result = tr("Recorded %1 of %2 points").arg(run->done).arg(run->points);
    }
    if (!ok) {
        showError(tr("Recording reaching movements failed: %1%2")
                      .arg(message, result.isEmpty() ? QString() : tr(" (%1 kept)").arg(result)));
        result = errorLabel_->message();
    } else if (context()) {
        context()->showStatus(result);
    }
    syncSliders();
    refresh();
    emit reachingMovementsFinished(ok, result);
}

bool KatanaArmVisualizer::waitUntilIdle(int timeoutMs) { return jobs_->waitUntilIdle(timeoutMs) && !recordingRun_; }
