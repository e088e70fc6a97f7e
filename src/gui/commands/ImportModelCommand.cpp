#include "gui/commands/ImportModelCommand.h"

#include "factorgraph/FactorGraph.h"
#include "framework/FWRoot.h"

ImportModelCommand::ImportModelCommand(EditorContext* context, FactorGraph* graph, const QString& fileName)
    : EditorCommand(context, QStringLiteral("Import %1").arg(fileName)), snapshot_(SubtreeSnapshot::capture(graph)) {
    delete graph;
}

void ImportModelCommand::redo() {
    FWRoot* root = context()->root();
    const FactorGraph* shown = context()->canvasGraph();
    previousCanvasGraph_ = shown ? shown->id() : 0;
    FWSerializable* graph = snapshot_.restore(root);
    root->moveChild(graph, root->children().size() - 1);
    root->contentsChanged();
    context()->setCanvasGraph(static_cast<FactorGraph*>(graph));
}

void ImportModelCommand::undo() {
    auto* graph = find<FactorGraph>(snapshot_.id());
    context()->setCanvasGraph(dynamic_cast<FactorGraph*>(context()->findById(previousCanvasGraph_)));
    FWSerializable* selected = context()->selected();
    if (selected && (selected == graph || graph->findById(selected->id()))) context()->select(nullptr);
    FWRoot* root = context()->root();
    delete graph;
    root->contentsChanged();
}
