#include "gui/app/ModelFiles.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/Node.h"
#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWError.h"
#include "gui/canvas/GraphLayout.h"

#include <QFileInfo>

namespace {
QString suffixOf(const QString& path) { return QFileInfo(path).suffix().toLower(); }

void checkSuffix(const QString& path) {
    if (!ModelFiles::isModelFile(path))
        throw FWError::inFile(path.toStdString(), -1,
                              "unknown model format '." + QFileInfo(path).suffix().toStdString() +
                                  "' (expected .fg or .uai)");
}
}  // namespace

namespace ModelFiles {

bool isModelFile(const QString& path) {
    const QString suffix = suffixOf(path);
    return suffix == QLatin1String("fg") || suffix == QLatin1String("uai");
}

DiscreteModel read(const QString& path) {
    checkSuffix(path);
    return suffixOf(path) == QLatin1String("fg") ? readFgFile(path.toStdString()) : readUaiFile(path.toStdString());
}

void write(const DiscreteModel& model, const QString& path) {
    checkSuffix(path);
    if (suffixOf(path) == QLatin1String("fg"))
        writeFgFile(path.toStdString(), model);
    else
        writeUaiFile(path.toStdString(), model);
}

FactorGraph* buildLaidOut(const DiscreteModel& model, const QString& path, FWSerializable* parent,
                          QString* layoutNote) {
    auto* graph = new FactorGraph(QFileInfo(path).completeBaseName(), parent);
    try {
        graph->appendModel(model);
    } catch (...) {
        delete graph;
        throw;
    }
    try {
        GraphLayout::Engine engine = GraphLayout::Engine::Dot;
        const std::map<qint64, QPointF> positions = GraphLayout::layOut(*graph, &engine);
        for (FWSerializable* child : graph->children())
            if (auto* node = dynamic_cast<Node*>(child)) node->setPosition(positions.at(node->id()));
        if (layoutNote) *layoutNote = QStringLiteral("laid out with %1").arg(GraphLayout::engineName(engine));
    } catch (const FWError& e) {
        if (layoutNote) *layoutNote = QStringLiteral("not laid out: %1").arg(QString::fromStdString(e.what()));
    }
    return graph;
}

}  // namespace ModelFiles
