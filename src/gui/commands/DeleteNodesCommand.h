#pragma once

#include "gui/commands/SubtreeSnapshot.h"
#include "gui/commands/EditorCommand.h"

#include <utility>
#include <vector>

// Deletes nodes and connections of one factor graph (the Delete key).
// Factors lose the axes of deleted connections and variables (summed out);
// undo restores the nodes with their ids and data, reconnects every factor
// at its old axis positions and puts its table back exactly as it was.
class DeleteNodesCommand : public EditorCommand {
public:
    using Connection = std::pair<qint64, qint64>;  // (factor id, variable id)

    DeleteNodesCommand(EditorContext* context, qint64 graphId, std::vector<qint64> nodeIds,
                       std::vector<Connection> connections);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override {
        std::vector<qint64> all{graphId_};
        all.insert(all.end(), nodeIds_.begin(), nodeIds_.end());
        return all;
    }

private:
    struct FactorState {
        qint64 factorId;
        std::vector<qint64> variableIds;  // in axis order
        std::vector<double> table;
    };

    qint64 graphId_;
    std::vector<qint64> nodeIds_;
    std::vector<Connection> connections_;
    // Captured on redo, in the order undo restores them: variables first.
    std::vector<SubtreeSnapshot> variables_;
    std::vector<SubtreeSnapshot> factors_;
    std::vector<FactorState> survivors_;
};
