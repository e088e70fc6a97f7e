#include "gui/commands/AutoLayoutCommand.h"

AutoLayoutCommand::AutoLayoutCommand(EditorContext* context, std::map<qint64, Move> moves, const QString& engine)
    : MoveNodesCommand(context, std::move(moves)) {
    setText(QStringLiteral("Auto layout (%1)").arg(engine));
}
