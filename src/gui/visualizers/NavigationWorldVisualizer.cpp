#include "gui/visualizers/NavigationWorldVisualizer.h"

#include "datasources/worlds/GraphWorld.h"
#include "datasources/worlds/MazeWorld.h"
#include "datasources/worlds/NavigationWorld.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"
#include "gui/commands/ToggleWallCommand.h"
#include "gui/views/ViewRegistry.h"

#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

REGISTER_VISUALIZER(NavigationWorld, NavigationWorldVisualizer, "world", "World (maze or graph, the agent's path)")

namespace {
constexpr double margin = 10;

QString firstLine(const QString& text) { return text.section(QLatin1Char('\n'), 0, 0); }
}  // namespace

class NavigationWorldVisualizer::Drawing : public QWidget {
public:
    explicit Drawing(NavigationWorldVisualizer* owner) : QWidget(owner), owner_(owner) {
        setMinimumSize(240, 200);
        setMouseTracking(false);
    }

    QRectF area() const { return QRectF(rect()).adjusted(margin, margin, -margin, -margin); }

    MazeGeometry mazeGeometry() const {
        const auto* maze = dynamic_cast<const MazeWorld*>(owner_->world());
        return maze ? MazeGeometry(maze->maze(), area()) : MazeGeometry(Maze(), area());
    }

    QPointF pointOf(int position) const {
        const NavigationWorld* w = owner_->world();
        if (!w || position < 0 || position >= w->positionCount()) return QPointF();
        if (owner_->isMaze()) return mazeGeometry().centre(position);
        return owner_->layout_.place(position, area());
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        p.fillRect(rect(), palette().base());
        const NavigationWorld* w = owner_->world();
        if (!w) return;
        double mark = 6;
        if (const auto* maze = dynamic_cast<const MazeWorld*>(w)) {
            const MazeGeometry g = mazeGeometry();
            drawMaze(p, maze->maze(), g, nullptr, std::clamp(g.side / 9.0, 1.5, 4.0));
            mark = std::max(2.0, g.side * 0.3);
            if (g.side >= 26) {
                QFont f = p.font();
                f.setPointSizeF(std::clamp(g.side / 6.0, 6.0, 9.0));
                p.setFont(f);
                p.setPen(QColor(0xa0, 0xa0, 0xa0));
                for (int i = 0; i < maze->maze().cellCount(); ++i)
                    p.drawText(g.cell(i).adjusted(3, 2, -3, -2), Qt::AlignLeft | Qt::AlignTop, QString::number(i));
            }
        } else {
            drawGraph(p, owner_->layout_, area(), nullptr, true);
            mark = owner_->layout_.nodeRadius(area()) * 0.8;
        }
        // The path (oldest faintest), the goal, the agent.
        const QVector<int>& path = owner_->track_.path;
        for (int i = 1; i < path.size(); ++i) {
            const double age = static_cast<double>(i) / path.size();
            QColor c(0x2a, 0x9d, 0x4a);
            c.setAlphaF(0.15 + 0.7 * age);
            p.setPen(QPen(c, std::max(1.5, mark * 0.35), Qt::SolidLine, Qt::RoundCap));
            p.drawLine(pointOf(path[i - 1]), pointOf(path[i]));
        }
        if (owner_->lastGoal_ >= 0 && owner_->lastGoal_ < w->positionCount()) {
            p.setPen(QPen(QColor(0xd0, 0x30, 0x30), std::max(2.0, mark * 0.35)));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(pointOf(owner_->lastGoal_), mark * 1.2, mark * 1.2);
        }
        if (!path.isEmpty()) {
            p.setPen(QPen(QColor(0x10, 0x50, 0x20), 1));
            p.setBrush(QColor(0x2a, 0xb0, 0x4a));
            p.drawEllipse(pointOf(path.back()), mark, mark);
        }
    }

    void mousePressEvent(QMouseEvent* event) override {
        if (event->button() != Qt::LeftButton || !owner_->isMaze()) return;
        int a = -1, b = -1;
        if (mazeGeometry().sideAt(event->pos(), a, b))
            owner_->toggleWall(a, b);
        else
            owner_->showStatus(tr("Click on the side between two cells to open or close a wall"), false);
    }

private:
    NavigationWorldVisualizer* owner_;
};

NavigationWorldVisualizer::NavigationWorldVisualizer(NavigationWorld* world, EditorContext* context,
                                                     QWidget* parentWidget)
    : BasicSerializableVisualizer(world, parentWidget), title_(new QLabel), drawing_(new Drawing(this)),
      status_(new QLabel) {
    // Status lines wrap rather than widen the dock as their text changes.
    status_->setWordWrap(true);
    setContext(context);
    drawing_->setObjectName(QStringLiteral("worldDrawing"));
    status_->setObjectName(QStringLiteral("worldStatus"));
    status_->setWordWrap(true);
    getLayout()->addWidget(title_);
    getLayout()->addWidget(drawing_, 1);
    getLayout()->addWidget(status_);
    connect(&HnnLiveRun::hub(), &HnnLiveRun::agentMoved, this, &NavigationWorldVisualizer::agentMoved);
    rebuild();
    if (isMaze()) showStatus(tr("Click on the side between two cells to open or close a wall"), false);
}

NavigationWorld* NavigationWorldVisualizer::world() const {
    return dynamic_cast<NavigationWorld*>(getConnectedSerializable());
}

QWidget* NavigationWorldVisualizer::drawing() const { return drawing_; }

bool NavigationWorldVisualizer::isMaze() const { return dynamic_cast<const MazeWorld*>(world()) != nullptr; }

void NavigationWorldVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    rebuild();
}

void NavigationWorldVisualizer::rebuild() {
    NavigationWorld* w = world();
    if (!w) return;
    const NavigationGraph& graph = w->graph();
    if (const auto* maze = dynamic_cast<const MazeWorld*>(w)) {
        title_->setText(tr("<b>%1</b> — maze %2 × %3, %4 inner walls")
                            .arg(w->name().toHtmlEscaped())
                            .arg(maze->width())
                            .arg(maze->height())
                            .arg(maze->maze().interiorWallCount()));
    } else {
        layout_ = NavigationLayout::layered(graph);
        title_->setText(tr("<b>%1</b> — %2 positions, %3 actions each, %4 self-edges, diameter %5; "
                           "columns: distance from position 0")
                            .arg(w->name().toHtmlEscaped())
                            .arg(graph.positions)
                            .arg(graph.actions)
                            .arg(graph.selfEdgeCount())
                            .arg(graph.diameter()));
    }
    // A track of another table (the world was regenerated) is dropped.
    const bool stale = std::any_of(track_.path.begin(), track_.path.end(),
                                   [&](int p) { return p < 0 || p >= graph.positions; });
    if (stale) {
        track_ = HnnAgentTrack();
        lastGoal_ = -1;
    }
    drawing_->update();
}

void NavigationWorldVisualizer::agentMoved(const NavigationWorld* world, const HnnAgentTrack& track) {
    if (world != this->world()) return;
    track_ = track;
    if (track.goal >= 0) lastGoal_ = track.goal;
    drawing_->update();
}

QPoint NavigationWorldVisualizer::wallPoint(int position, int neighbour) const {
    return drawing_->mazeGeometry().wallCentre(position, neighbour).toPoint();
}

QPoint NavigationWorldVisualizer::positionPoint(int position) const { return drawing_->pointOf(position).toPoint(); }

QString NavigationWorldVisualizer::statusText() const { return status_->text(); }

void NavigationWorldVisualizer::showStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

bool NavigationWorldVisualizer::toggleWall(int position, int neighbour) {
    auto* maze = dynamic_cast<MazeWorld*>(world());
    if (!maze) return false;
    bool wasWall = false;
    try {
        wasWall = maze->hasWallBetween(position, neighbour);
    } catch (const FWError& e) {
        showStatus(firstLine(errorText(e)), true);
        return false;
    }
    bool ok = false;
    QString refusal;
    if (context()) {
        ok = context()->push(new ToggleWallCommand(context(), maze->id(), position, neighbour));
        if (!ok) refusal = context()->lastRefusal();
    } else {
        try {
            maze->toggleWall(position, neighbour);
            ok = true;
        } catch (const FWError& e) {
            refusal = errorText(e);
        }
    }
    if (!ok) {
        showStatus(firstLine(refusal), true);
        return false;
    }
    showStatus(wasWall ? tr("Opened the wall between cells %1 and %2").arg(position).arg(neighbour)
                       : tr("Closed the wall between cells %1 and %2").arg(position).arg(neighbour),
               false);
    rebuild();
    return true;
}
