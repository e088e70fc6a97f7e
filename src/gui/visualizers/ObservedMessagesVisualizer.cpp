#include "gui/visualizers/ObservedMessagesVisualizer.h"

#include "datasources/DataVariable.h"
#include "datasources/DataModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"
#include "gui/jobs/InferenceResults.h"
#include "gui/views/ViewRegistry.h"

#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

REGISTER_VISUALIZER_IF(FactorGraph, ObservedMessagesVisualizer, "messages-io",
                       "Inputs and outputs of the observed variables (Fig. 3.21)",
                       &ObservedMessagesVisualizer::observesData)

namespace {
DataVariable* dataVariableOf(const VariableNode& node) { return dynamic_cast<DataVariable*>(node.evidenceSourceObject()); }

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
class ObservedMessagesVisualizer::Bars : public QWidget {
public:
    explicit Bars(ObservedMessagesVisualizer* owner) : QWidget(owner), owner_(owner) {
        setObjectName(QStringLiteral("observedMessageBars"));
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

    ObservedMessagesVisualizer* owner_;
};

ObservedMessagesVisualizer::ObservedMessagesVisualizer(FactorGraph* graph, QWidget* parentWidget)
    : BasicSerializableVisualizer(graph, parentWidget), bars_(new Bars(this)), notice_(new QLabel),
      chooser_(new QListWidget) {
    notice_->setObjectName(QStringLiteral("observedMessagesNotice"));
    notice_->setWordWrap(true);
    chooser_->setObjectName(QStringLiteral("observedVariables"));
    chooser_->setToolTip(tr("The observed variables to show (checked)"));
    chooser_->setFlow(QListView::LeftToRight);
    chooser_->setWrapping(true);
    chooser_->setMaximumHeight(3 * QFontMetrics(font()).height() + 12);
    getLayout()->addWidget(notice_);
    getLayout()->addWidget(chooser_);
    getLayout()->addWidget(bars_, 1);
    connect(chooser_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const qint64 id = item->data(Qt::UserRole).toLongLong();
        if (item->checkState() == Qt::Checked) hidden_.erase(id);
        else hidden_.insert(id);
        refresh();
    });
    // A result the graph holds already is older than any the editor brings.
    if (graph && graph->hasResult()) {
        graphResultSeen_ = graph->lastResult().marginals;
        editorResultIsNewer_ = false;
    }
    start();
}

void ObservedMessagesVisualizer::start() {
    watchModels();
    refresh();
}

DataVariable* ObservedMessagesVisualizer::shownVariableOf(const VariableNode& node) const {
    return dataVariableOf(node);
}

int ObservedMessagesVisualizer::rankOf(const DataVariable& variable) const {
    // The data model's own order of its variables.
    const DataModel* model = variable.model();
    if (!model) return 0;
    const std::vector<DataVariable*> all = model->variables();
    const auto at = std::find(all.begin(), all.end(), &variable);
    return static_cast<int>(at - all.begin());
}

QString ObservedMessagesVisualizer::formatValue(const DataVariable&, double value) const {
    return QString::number(value, 'g', 4);
}

QString ObservedMessagesVisualizer::noticeFor(const FactorGraph& graph, int rows) const {
    if (rows == 0)
        return tr("'%1' shows no observed variable: link variable nodes to DataVariables (and check them above) to "
                  "see their inputs and outputs here.")
            .arg(graph.name());
    return rows == 1 ? tr("'%1': 1 observed variable").arg(graph.name())
                     : tr("'%1': %2 observed variables").arg(graph.name()).arg(rows);
}

QString ObservedMessagesVisualizer::decoded(const DataVariable& v, const std::vector<double>& message) const {
    if (message.empty() || static_cast<int>(message.size()) != v.states()) return QStringLiteral("—");
    const double value = v.decode(message);
    if (!std::isfinite(value)) return QStringLiteral("—");
    return formatValue(v, value);
}

void ObservedMessagesVisualizer::fillChooser() {
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    std::vector<std::pair<qint64, QString>> wanted;
    if (graph)
        for (const VariableNode* v : graph->variables())
            if (shownVariableOf(*v)) wanted.emplace_back(v->id(), v->name());
    std::vector<std::pair<qint64, QString>> listed;
    for (int i = 0; i < chooser_->count(); ++i)
        listed.emplace_back(chooser_->item(i)->data(Qt::UserRole).toLongLong(), chooser_->item(i)->text());
    if (listed == wanted) return;  // the items (and the user's current one) stay
    const QSignalBlocker block(chooser_);
    chooser_->clear();
    for (const auto& [id, name] : wanted) {
        auto* item = new QListWidgetItem(name, chooser_);
        item->setData(Qt::UserRole, id);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        item->setCheckState(hidden_.count(id) ? Qt::Unchecked : Qt::Checked);
    }
}

void ObservedMessagesVisualizer::setContext(EditorContext* context) {
    BasicSerializableVisualizer::setContext(context);
    if (context)
        connect(context->results(), &InferenceResults::updated, this, [this](qint64 graphId) {
            if (!getConnectedSerializable() || graphId != getConnectedSerializable()->id()) return;
            editorResultIsNewer_ = true;
            refresh();
        });
    refresh();
}

bool ObservedMessagesVisualizer::observesData(const FWSerializable* graph) {
    const auto* g = dynamic_cast<const FactorGraph*>(graph);
    if (!g) return false;
    for (const VariableNode* v : g->variables())
        if (dataVariableOf(*v)) return true;
    return false;
}

void ObservedMessagesVisualizer::watchModels() {
    // The models' steps change the nodes' evidence: watch them too.
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    if (!graph) return;
    for (const VariableNode* v : graph->variables())
        if (DataVariable* d = shownVariableOf(*v)) watch(d->model());
}

void ObservedMessagesVisualizer::serializableChanged(FWSerializable* serializable) {
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    if (graph && serializable == graph) {
        watchModels();  // a node linked since
        if (graph->hasResult() && graph->lastResult().marginals != graphResultSeen_) {
            graphResultSeen_ = graph->lastResult().marginals;
            editorResultIsNewer_ = false;
        }
    }
    refresh();
}

std::vector<double> ObservedMessagesVisualizer::outputOf(FactorGraph& graph, VariableNode& node) const {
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

void ObservedMessagesVisualizer::refresh() {
    auto* graph = dynamic_cast<FactorGraph*>(getConnectedSerializable());
    rows_.clear();
    if (!graph) return;
    fillChooser();
    std::vector<std::pair<int, VariableNode*>> linked;
    for (VariableNode* v : graph->variables())
        if (DataVariable* d = shownVariableOf(*v); d && !hidden_.count(v->id())) linked.emplace_back(rankOf(*d), v);
    std::stable_sort(linked.begin(), linked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : linked) {
        VariableNode* node = entry.second;
        const DataVariable* d = shownVariableOf(*node);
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
            problem = errorText(e);
        }
        row.output = outputOf(*graph, *node);
        row.inputValue = problem.isEmpty() ? decoded(*d, row.input) : tr("— (%1)").arg(problem);
        row.outputValue = decoded(*d, row.output);
        row.label = tr("%1 (node '%2', %3 states%4)   input %5   output %6")
                        .arg(row.name, node->name(), QString::number(row.states),
                             row.observed ? QString() : tr(", not observed"), row.inputValue, row.outputValue);
        rows_.push_back(std::move(row));
    }
    notice_->setText(noticeFor(*graph, static_cast<int>(rows_.size())));
    bars_->updateGeometry();
    bars_->update();
}

QString ObservedMessagesVisualizer::shownNotice() const { return notice_->text(); }
QWidget* ObservedMessagesVisualizer::drawing() const { return bars_; }
