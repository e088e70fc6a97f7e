#pragma once

#include "factorgraph/engine/DiscreteModel.h"

#include <QString>

class FactorGraph;
class FWSerializable;

// The interchange formats the editor opens, imports and exports: libDAI's
// .fg and UAI's .uai (factorgraph/io; docs/file-formats.md, "Interchange
// formats"), chosen by the file's suffix. Errors are FWErrors naming the
// file (and the line, for a reader).
namespace ModelFiles {

// True for a .fg or .uai path (any case).
bool isModelFile(const QString& path);
DiscreteModel read(const QString& path);
// Written atomically (AtomicFile): a failed write leaves the old file.
void write(const DiscreteModel& model, const QString& path);

// A new FactorGraph under `parent`, named after the file, holding `model`
// with its nodes placed by GraphLayout. Returns what to tell the user about
// the layout ("laid out with dot", or why it could not be laid out: the
// nodes then stay on appendModel's grid).
FactorGraph* buildLaidOut(const DiscreteModel& model, const QString& path, FWSerializable* parent,
                          QString* layoutNote);

}  // namespace ModelFiles
