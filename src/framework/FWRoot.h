#pragma once

#include "framework/FWSerializable.h"

#include <QMap>
#include <QString>

// The base object that holds a whole setup together (§2.4.1): its children
// are the top-level objects of the configuration window. It also carries the
// setup's identity (which .data files belong to it) and the editor's layout,
// which the GUI stores here as opaque key/value strings.
class FWRoot : public FWSerializable {
public:
    explicit FWRoot(const QString& name = QStringLiteral("setup"), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("FWRoot"); }

    // A random UUID made when the setup is created; a .data file written for
    // one setup is refused by another.
    const QString& setupUid() const { return setupUid_; }
    void setSetupUid(const QString& uid) { setupUid_ = uid; }

    // Which save of the setup this tree was last read from or written as: a
    // fresh random id per save, stored in both the XML and the .data file, so
    // that a loader can tell the .data of this save from that of another
    // (docs/file-formats.md, "Saving"). Empty for a setup never saved.
    const QString& dataRevision() const { return dataRevision_; }
    void setDataRevision(const QString& revision) { dataRevision_ = revision; }

    QMap<QString, QString>& guiLayout() { return guiLayout_; }
    const QMap<QString, QString>& guiLayout() const { return guiLayout_; }

private:
    QString setupUid_;
    QString dataRevision_;
    QMap<QString, QString> guiLayout_;
};
