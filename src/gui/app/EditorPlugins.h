#pragma once

#include <QStringList>

// Loads the module plugins into the editor: their classes into
// FWSerializableFactory and their views into ViewRegistry and
// CanvasRegistry, each plugin all or nothing (FWPluginHost). Returns one
// line per refused plugin. Needs the QApplication (for the default folder).
QStringList loadEditorPlugins();
