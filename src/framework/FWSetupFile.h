#pragma once

#include "framework/FWRoot.h"

#include <QString>
#include <QStringList>

#include <memory>

// Storing and restoring a setup (§2.3.1): NAME.xml holds the structure and
// parameters of every object and the editor's layout; NAME.data holds the
// bulk data each object writes in serializeData. Formats: docs/file-formats.md.
namespace FWSetupFile {

constexpr int xmlFormatVersion = 1;
constexpr quint32 dataFormatVersion = 1;

// "X.xml" -> "X.data".
QString dataPathFor(const QString& xmlPath);

// Writes both files atomically (each through QSaveFile: a failed or
// interrupted save leaves the previous file intact). The .data file is
// committed first, so an XML on disk never names data that was not written.
// Throws FWError naming the file on any I/O error.
void save(FWRoot& root, const QString& xmlPath, const QString& dataPath);

// Builds a new setup from an XML file, aside from any current one: every
// object is created, its parameters read, and every link relinked before the
// tree is returned. With a non-empty dataPath the .data file is loaded into
// the new tree too. Throws FWError (file, line/column or byte offset, object,
// problem) and leaves nothing behind on failure.
std::unique_ptr<FWRoot> load(const QString& xmlPath, const QString& dataPath = QString());

// Loads the bulk data of a .data file into an existing setup, matching
// blocks to objects by id. All or nothing: when any block fails, every object
// already changed is restored to its previous data. Blocks for ids that are
// not in the setup are skipped and reported in `skipped` (if given).
void loadData(FWRoot& root, const QString& dataPath, QStringList* skipped = nullptr);

// The serialised forms, for tests, fuzzing and the CLI.
QByteArray toXml(FWRoot& root);
QByteArray toData(FWRoot& root);
std::unique_ptr<FWRoot> fromXml(const QByteArray& xml, const QString& fileNameForMessages);
void dataFromBytes(FWRoot& root, const QByteArray& data, const QString& fileNameForMessages,
                   QStringList* skipped = nullptr);

}  // namespace FWSetupFile
