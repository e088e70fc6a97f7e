#pragma once

#include "framework/FWError.h"
#include "framework/FWRoot.h"

#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

// Storing and restoring a setup (§2.3.1): NAME.xml holds the structure and
// parameters of every object and the editor's layout; NAME.data holds the
// bulk data each object writes in serializeData. Formats: docs/file-formats.md.
namespace FWSetupFile {

constexpr int xmlFormatVersion = 1;
// Version 2 adds the save revision after the setup id; version 1 files are
// still read.
constexpr quint32 dataFormatVersion = 2;

// Deepest element nesting a setup XML may have; deeper files are refused
// before the DOM is built (QDom recurses per level).
constexpr int maxXmlDepth = 256;

// "X.xml" -> "X.data".
QString dataPathFor(const QString& xmlPath);

// "X.data" -> "X.data.new": where a save puts the new .data until its XML is
// in place.
QString pendingDataPathFor(const QString& dataPath);

// The points between the three atomic steps of save(), for tests that
// interrupt a save there.
enum class SaveStep { PendingDataWritten, XmlReplaced, DataReplaced };
using SaveStepHook = std::function<void(SaveStep)>;

// Writes the pair so that, after a failure or a kill at any instant, the
// files on disk open as either the complete previous setup or the complete
// new one: the new .data first goes to DATA.new, then the XML (naming the new
// save revision) replaces the old one, then DATA.new replaces DATA. Every
// write is checked and synced; a full disk throws FWError "disk full" naming
// the file, with the previous files untouched. `afterStep` (tests) is called
// after each step.
void save(FWRoot& root, const QString& xmlPath, const QString& dataPath, const SaveStepHook& afterStep = {});

enum class DataUse {
    Required,  // read the setup's .data; an XML that names a save revision needs it
    Ignore,    // the XML alone (the user's explicit choice: --no-data)
};

// Thrown by open() when the XML names a save whose .data file is not there:
// the caller may offer to open the XML alone.
class MissingDataError : public FWError {
public:
    using FWError::FWError;
};

struct OpenedSetup {
    std::unique_ptr<FWRoot> root;
    QString dataRead;            // the .data file actually read; empty when none was
    QStringList skippedBlocks;   // .data blocks for ids the XML does not have: "ID (TYPE)"
};

// Opens a setup: the XML, and with DataUse::Required its .data (dataPath, or
// dataPathFor(xmlPath) when empty). When the XML names a save revision, the
// .data of exactly that save is read (DATA, or DATA.new left by an
// interrupted save); a missing one is an error naming the file. An XML
// without a revision (hand-written, or older) reads DATA if it exists.
// Throws FWError (file, line/column or byte offset, object, problem).
OpenedSetup open(const QString& xmlPath, DataUse use = DataUse::Required, const QString& dataPath = QString());

// Builds a new setup from an XML file, aside from any current one: every
// object is created, its parameters read, and every link relinked before the
// tree is returned. With a non-empty dataPath that .data file is read as by
// open(). Throws FWError and leaves nothing behind on failure.
std::unique_ptr<FWRoot> load(const QString& xmlPath, const QString& dataPath = QString());

// Loads the bulk data of a .data file into an existing setup (the user's
// explicit choice: any save of the same setup), matching blocks to objects by
// id. All or nothing: when any block fails, every object
// already changed is restored to its previous data. Blocks for ids that are
// not in the setup are skipped and reported in `skipped` (if given).
void loadData(FWRoot& root, const QString& dataPath, QStringList* skipped = nullptr);

// The serialised forms, for tests, fuzzing and the CLI.
QByteArray toXml(FWRoot& root);
QByteArray toData(FWRoot& root);
std::unique_ptr<FWRoot> fromXml(const QByteArray& xml, const QString& fileNameForMessages);
enum class RevisionCheck {
    SameSave,   // the file must carry root.dataRevision() (when that is set)
    SetupOnly,  // any save of the same setup
};
void dataFromBytes(FWRoot& root, const QByteArray& data, const QString& fileNameForMessages,
                   QStringList* skipped = nullptr, RevisionCheck check = RevisionCheck::SameSave);

}  // namespace FWSetupFile
