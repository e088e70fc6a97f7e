#include "gui/visualizers/HnnSoftRegionsVisualizer.h"

#include "datasources/worlds/MazeWorld.h"
#include "datasources/worlds/NavigationWorld.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWError.h"
#include "trainers/hnn/HnnTrainer.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

// Registered with the trainer dock (HnnTrainerVisualizer.cpp), after it.

class HnnSoftRegionsVisualizer::Panels : public QWidget {
public:
    explicit Panels(HnnSoftRegionsVisualizer* owner) : QWidget(owner), owner_(owner) { setMinimumSize(240, 160); }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        p.fillRect(rect(), palette().window());
        const int n = owner_->panelCount();
        if (n == 0) return;
        // The grid of panels that makes them largest.
        const double aspect = owner_->isMaze_ && owner_->maze_.height > 0
                                  ? static_cast<double>(owner_->maze_.width) / owner_->maze_.height
                                  : 1.6;
        int bestColumns = 1;
        double bestSide = 0;
        for (int columns = 1; columns <= n; ++columns) {
            const int rows = (n + columns - 1) / columns;
            const double w = width() / static_cast<double>(columns), h = height() / static_cast<double>(rows);
            const double side = std::min(w, h * aspect);
            if (side > bestSide) {
                bestSide = side;
                bestColumns = columns;
            }
        }
        const int rows = (n + bestColumns - 1) / bestColumns;
        const double w = width() / static_cast<double>(bestColumns), h = height() / static_cast<double>(rows);
        QFont f = p.font();
        f.setPointSizeF(std::clamp(h / 12.0, 6.0, 9.0));
        p.setFont(f);
        const double label = f.pointSizeF() * 1.8;
        for (int s = 0; s < n; ++s) {
            const QRectF cellArea(w * (s % bestColumns), h * (s / bestColumns), w, h);
            p.setPen(palette().text().color());
            p.drawText(QRectF(cellArea.left(), cellArea.top(), cellArea.width(), label), Qt::AlignCenter,
                       tr("state %1").arg(s));
            const QRectF area = cellArea.adjusted(4, label, -4, -4);
            const std::vector<double>& shade = owner_->activation_[static_cast<std::size_t>(s)];
            if (owner_->isMaze_) {
                const MazeGeometry g(owner_->maze_, area);
                drawMaze(p, owner_->maze_, g, &shade, std::clamp(g.side / 8.0, 0.8, 2.0));
            } else {
                drawGraph(p, owner_->layout_, area, &shade, false);
            }
        }
    }

private:
    HnnSoftRegionsVisualizer* owner_;
};

HnnSoftRegionsVisualizer::HnnSoftRegionsVisualizer(HnnTrainer* trainer, EditorContext* context,
                                                   QWidget* parentWidget)
    : BasicSerializableVisualizer(trainer, parentWidget), title_(new QLabel), level_(new QSpinBox),
      status_(new QLabel), panels_(new Panels(this)) {
    // Status lines wrap rather than widen the dock as their text changes.
    status_->setWordWrap(true);
    setContext(context);
    level_->setObjectName(QStringLiteral("regionLevel"));
    level_->setPrefix(tr("level "));
    level_->setToolTip(tr("The level whose states are shown"));
    status_->setObjectName(QStringLiteral("regionsStatus"));
    status_->setWordWrap(true);
    panels_->setObjectName(QStringLiteral("regionPanels"));
    title_->setWordWrap(true);
    auto* row = new QHBoxLayout;
    row->addWidget(title_, 1);
    row->addWidget(level_);
    getLayout()->addLayout(row);
    getLayout()->addWidget(panels_, 1);
    getLayout()->addWidget(status_);
    connect(level_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] {
        levelChosen_ = true;
        recompute();
    });
    recompute();
}

HnnTrainer* HnnSoftRegionsVisualizer::trainer() const {
    return dynamic_cast<HnnTrainer*>(getConnectedSerializable());
}

QWidget* HnnSoftRegionsVisualizer::panels() const { return panels_; }

QString HnnSoftRegionsVisualizer::statusText() const { return status_->text(); }

double HnnSoftRegionsVisualizer::shownActivation(int state, int position) const {
    if (state < 0 || state >= panelCount()) return std::nan("");
    const std::vector<double>& a = activation_[static_cast<std::size_t>(state)];
    return position >= 0 && position < static_cast<int>(a.size()) ? a[static_cast<std::size_t>(position)]
                                                                  : std::nan("");
}

void HnnSoftRegionsVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    recompute();
}

void HnnSoftRegionsVisualizer::recompute() {
    activation_.clear();
    HnnTrainer* t = trainer();
    auto fail = [this](const QString& why) {
        status_->setText(why);
        title_->setText(tr("<b>Soft regions</b>"));
        panels_->update();
    };
    if (!t) return fail(QString());
    FactorGraph* graph = t->graph();
    NavigationWorld* world = t->world();
    if (!graph || !world) return fail(tr("The trainer needs an HNN graph and a world."));
    watch(graph);
    watch(world);
    try {
        const HnnGraphBinding binding(*graph);
        // Follow the maps' tables (a table edit reaches the node, not the graph).
        for (int h = -1; h + 1 < binding.levelCount(); ++h) watch(binding.positionMap(h));
        const HnnNetwork network = binding.compile();
        const int positions = network.shape().positions;
        if (positions != world->positionCount())
            return fail(tr("The HNN takes %1 positions, the world has %2.").arg(positions).arg(world->positionCount()));
        if (levels_ != network.levelCount()) {
            levels_ = network.levelCount();
            levelChosen_ = false;
        }
        {
            const QSignalBlocker block(level_);
            level_->setRange(0, levels_ - 1);
            if (!levelChosen_) level_->setValue(levels_ - 1);
        }
        const int level = level_->value();
        const int states = network.states(level);
        activation_.assign(static_cast<std::size_t>(states), std::vector<double>(static_cast<std::size_t>(positions)));
        std::vector<double> in, out;
        for (int p = 0; p < positions; ++p) {
            in.assign(static_cast<std::size_t>(positions), 0.0);
            in[static_cast<std::size_t>(p)] = 1.0;
            for (int h = -1; h < level; ++h) {
                network.positionMap(h).apply(in, out, network.relativeCutoff());
                in.swap(out);
            }
            for (int s = 0; s < states; ++s)
                activation_[static_cast<std::size_t>(s)][static_cast<std::size_t>(p)] = in[static_cast<std::size_t>(s)];
        }
        for (std::vector<double>& a : activation_) {
            const double top = *std::max_element(a.begin(), a.end());
            if (top > 0)
                for (double& x : a) x /= top;
        }
        if (const auto* maze = dynamic_cast<const MazeWorld*>(world)) {
            isMaze_ = true;
            maze_ = maze->maze();
        } else {
            isMaze_ = false;
            layout_ = NavigationLayout::layered(world->graph());
        }
        title_->setText(tr("<b>%1</b> — %2 states at level %3 over the %4 positions of '%5'; dark = strong")
                            .arg(t->name().toHtmlEscaped())
                            .arg(states)
                            .arg(level)
                            .arg(positions)
                            .arg(world->name().toHtmlEscaped()));
        bool alike = true;
        for (const std::vector<double>& a : activation_)
            alike = alike && std::all_of(a.begin(), a.end(), [](double x) { return x > 1 - 1e-9; });
        if (alike)
            status_->setText(tr("Every state responds to every position alike (as before training)."));
        else if (t->stepsTrained() > 0)
            status_->setText(tr("After %1 steps of training.").arg(t->stepsTrained()));
        else
            status_->clear();
        panels_->update();
    } catch (const FWError& e) {
        activation_.clear();
        fail(errorText(e));
    }
}
