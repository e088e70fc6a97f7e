#include "gui/visualizers/KatanaMessagesVisualizer.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"
#include "gui/jobs/InferenceResults.h"
#include "gui/views/ViewRegistry.h"

#include <QLabel>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

REGISTER_VISUALIZER_IF(FactorGraph, KatanaMessagesVisualizer, "katana-messages",
                       "Katana inputs and outputs (Fig. 3.21)", &KatanaMessagesVisualizer::observesAKatana)

namespace {
constexpr double pi = 3.14159265358979323846;

// The arm's DataVariable a node is linked to, or nullptr.
DataVariable* katanaVariableOf(const VariableNode& node) {
    auto* variable = dynamic_cast<DataVariable*>(node.evidenceSourceObject());
    return variable && dynamic_cast<KatanaBaseModel*>(variable->model()) ? variable : nullptr;
}

bool isAngle(const DataVariable& v) { return v.quantity().startsWith(QLatin1Char('a')); }

QString decoded(const DataVariable& v, const std::vector<double>& message) {
    if (message.empty() || static_cast<int>(message.size()) != v.states()) return QStringLiteral("—");
    const double value = v.decode(message);
    if (!std::isfinite(value)) return QStringLiteral("—");
    return isAngle(v) ? QStringLiteral("%1°").arg(value * 180.0 / pi, 0, 'f', 1)
                      : QStringLiteral("%1 mm").arg(value, 0, 'f', 0);
}

// Normalised to sum 1; empty when there is nothing to normalise.
std::vector<double> normalised(std::vector<double> v) {
    double sum = 0;
    for (double x : v) sum += x;
    if (!(sum > 0) || !std::isfinite(sum)) return {};
    for (double& x : v) x /= sum;
    return v;
}
}  // namespace

// The rows drawn: label line, then the input and output bars side by side.
class KatanaMessagesVisualizer::Bars : public QWidget {
public:
    explicit Bars(KatanaMessagesVisualizer* owner) : QWidget(owner), owner_(owner) {
        setObjectName(QStringLiteral("katanaMessageBars"));
        setMinimumSize(420, 120);
    }

    QSize sizeHint() const override {
        return {620, headerHeight() + static_cast<int>(owner_->rows_.size()) * rowHeight() + 4};
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.fillRect(rect(), palette().base());
        const QFontMetrics fm(font());
        const double gap = 16;
        const double chartWidth = (width() - 3 * gap) / 2.0;
        const QRectF inputColumn(gap, 0, chartWidth, height());
        const QRectF outputColumn(2 * gap + chartWidth, 0, chartWidth, height());
        QFont bold = font();
        bold.setBold(true);
        p.setFont(bold);
        p.setPen(palette().text().color());
        p.drawText(QRectF(inputColumn.left(), 2, chartWidth, fm.height()), Qt::AlignLeft,
                   tr("input (evidence)"));
        const QFontMetrics boldMetrics(bold);
        const QString outputTitle = boldMetrics.horizontalAdvance(tr("output (product of the factors' messages)")) <=
                                            chartWidth
                                        ? tr("output (product of the factors' messages)")
                                        : tr("output (factors' messages)");
        p.drawText(QRectF(outputColumn.left(), 2, chartWidth, fm.height()), Qt::AlignLeft,
                   boldMetrics.elidedText(outputTitle, Qt::ElideRight, static_cast<int>(chartWidth)));
        p.setFont(font());
        double y = headerHeight();
        for (const Row& row : owner_->rows_) {
            p.setPen(palette().text().color());
            // The value under each chart; the name and state count lead.
            const QString left = tr("%1, %2 states: %3").arg(row.name).arg(row.states).arg(row.inputValue);
            const QString right = tr("%1: %2").arg(row.name, row.outputValue);
            p.drawText(QRectF(inputColumn.left(), y, chartWidth, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                       fm.elidedText(left, Qt::ElideRight, static_cast<int>(chartWidth)));
            p.drawText(QRectF(outputColumn.left(), y, chartWidth, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                       fm.elidedText(right, Qt::ElideRight, static_cast<int>(chartWidth)));
            const double barsTop = y + fm.height() + 3;
            const double barsHeight = rowHeight() - fm.height() - 12;
            drawBars(p, QRectF(inputColumn.left(), barsTop, chartWidth, barsHeight), row.input, row.states,
                     QColor(0xf0, 0xa0, 0x40), tr("no evidence"));
            drawBars(p, QRectF(outputColumn.left(), barsTop, chartWidth, barsHeight), row.output, row.states,
                     QColor(0x3b, 0x8e, 0x4f), tr("no inference result"));
            y += rowHeight();
        }
    }

private:
    int headerHeight() const { return QFontMetrics(font()).height() + 8; }
    int rowHeight() const { return QFontMetrics(font()).height() + 58; }

    void drawBars(QPainter& p, const QRectF& area, const std::vector<double>& values, int states,
                  const QColor& colour, const QString& emptyText) const {
        p.setPen(QPen(QColor(0xb0, 0xb0, 0xb0), 1));
        p.setBrush(Qt::NoBrush);
        p.drawLine(area.bottomLeft(), area.bottomRight());
        const double peak = values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
        if (states < 1 || static_cast<int>(values.size()) != states || !(peak > 0)) {
            p.setPen(palette().placeholderText().color());
            p.drawText(area, Qt::AlignCenter, emptyText);
            return;
        }
        const double slot = area.width() / states;
        const double barWidth = std::max(1.0, slot * 0.8);
        p.setPen(Qt::NoPen);
        p.setBrush(colour);
        for (int s = 0; s < states; ++s) {
            const double h = area.height() * values[static_cast<std::size_t>(s)] / peak;
            p.drawRect(QRectF(area.left() + s * slot + (slot - barWidth) / 2, area.bottom() - h, barWidth, h));
        }
    }

    KatanaMessagesVisualizer* owner_;
};

KatanaMessagesVisualizer::KatanaMessagesVisualizer(FactorGraph* graph, QWidget* parentWidget)
    : BasicSerializableVisualizer(graph, parentWidget), bars_(new Bars(this)), notice_(new QLabel) {
    notice_->setObjectName(QStringLiteral("katanaMessagesNotice"));
    notice_->setWordWrap(true);
    getLayout()->addWidget(notice_);
    getLayout()->addWidget(bars_, 1);
    // A result the graph holds already is older than any the editor brings.
    if (graph && graph->hasResult()) {
        graphResultSeen_ = graph->lastResult().marginals;
        editorResultIsNewer_ = false;
    }
    watchArms();
    refresh();
}

void KatanaMessagesVisualizer::setContext(EditorContext* context) {
    BasicSerializableVisualizer::setContext(context);
    if (context)
        connect(context->results(), &InferenceResults::updated, this, [this](qint64 graphId) {
            if (!getConnectedSerializable() || graphId != getConnectedSerializable()->id()) return;
            editorResultIsNewer_ = true;
            refresh();
        });
    refresh();
}

bool KatanaMessagesVisualizer::observesAKatana(const FWSerializable* graph) {
    const auto* g = dynamic_cast<const FactorGraph*>(graph);
    if (!g) return false;
    for (const VariableNode* v : g->variables())
        if (katanaVariableOf(*v)) return true;
    return false;
}

void KatanaMessagesVisualizer::watchArms() {
    // The arms' steps change the nodes' evidence: watch them too.
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    if (!graph) return;
    for (const VariableNode* v : graph->variables())
        if (DataVariable* d = katanaVariableOf(*v)) watch(d->model());
}

void KatanaMessagesVisualizer::serializableChanged(FWSerializable* serializable) {
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    if (graph && serializable == graph) {
        watchArms();  // a node linked since
        if (graph->hasResult() && graph->lastResult().marginals != graphResultSeen_) {
            graphResultSeen_ = graph->lastResult().marginals;
            editorResultIsNewer_ = false;
        }
    }
    refresh();
}

std::vector<double> KatanaMessagesVisualizer::outputOf(FactorGraph& graph, VariableNode& node) const {
    const bool fromEditor = context() && context()->results()->hasResult(graph.id()) &&
                            (editorResultIsNewer_ || !graph.hasResult());
    const std::vector<FactorNode*> factors = node.connectedFactors();
    if (factors.empty()) return {};
    std::vector<double> product(static_cast<std::size_t>(node.states()), 1.0);
    for (FactorNode* f : factors) {
        const std::vector<double> message =
            fromEditor ? context()->results()->message(graph.id(), f->id(), node.id(),
                                                       InferenceResults::Direction::FactorToVariable)
                       : graph.factorToVariableMessage(f, &node);
        if (message.size() != product.size()) return {};
        for (std::size_t s = 0; s < product.size(); ++s) product[s] *= message[s];
        // Renormalised after each factor, so that many small messages do not underflow.
        product = normalised(std::move(product));
        if (product.empty()) return {};
    }
    return product;
}

void KatanaMessagesVisualizer::refresh() {
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    rows_.clear();
    if (!graph) return;
    // X, Y, Z, A1–A4 first, in that order; then other linked variables.
    const QStringList order = KatanaBaseModel::standardVariableNames();
    std::vector<std::pair<int, VariableNode*>> linked;
    for (VariableNode* v : graph->variables())
        if (DataVariable* d = katanaVariableOf(*v)) {
            const int rank = order.indexOf(d->name());
            linked.emplace_back(rank < 0 ? order.size() : rank, v);
        }
    std::stable_sort(linked.begin(), linked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : linked) {
        VariableNode* node = entry.second;
        const DataVariable* d = katanaVariableOf(*node);
        Row row;
        row.name = d->name();
        row.nodeId = node->id();
        row.states = node->states();
        row.observed = node->observed();
        QString problem;
        try {
            row.input = node->evidence();
        } catch (const FWError& e) {
            // A node resized away from its DataVariable: say so in the row.
            problem = QString::fromStdString(e.what());
        }
        row.output = outputOf(*graph, *node);
        row.inputValue = problem.isEmpty() ? decoded(*d, row.input) : tr("— (%1)").arg(problem);
        row.outputValue = decoded(*d, row.output);
        row.label = tr("%1 (node '%2', %3 states%4)   input %5   output %6")
                        .arg(row.name, node->name(), QString::number(row.states),
                             row.observed ? QString() : tr(", not observed"), row.inputValue, row.outputValue);
        rows_.push_back(std::move(row));
    }
    if (rows_.empty())
        notice_->setText(tr("'%1' observes no Katana arm: link its variable nodes to the DataVariables of a "
                            "KatanaBaseModel (X, Y, Z, A1–A4) to see their inputs and outputs here.")
                             .arg(graph->name()));
    else
        notice_->setText(rows_.size() == 1 ? tr("'%1': 1 variable observes a Katana arm").arg(graph->name())
                                           : tr("'%1': %2 variables observe a Katana arm")
                                                 .arg(graph->name())
                                                 .arg(rows_.size()));
    bars_->updateGeometry();
    bars_->update();
}

QString KatanaMessagesVisualizer::shownNotice() const { return notice_->text(); }
QWidget* KatanaMessagesVisualizer::drawing() const { return bars_; }
