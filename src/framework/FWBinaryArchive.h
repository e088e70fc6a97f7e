#pragma once

#include "framework/FWParameterSynchronizationInterface.h"

#include <QByteArray>
#include <QVector>

#include <map>
#include <string>

// The payload of one object's block in a .data file: a self-describing list
// of typed, named entries, little-endian (layout in docs/file-formats.md).
// Entries are found by section path and name, so the order in which an
// object synchronises them may change between versions.
namespace FWBinaryTag {
enum : quint8 {
    Bool = 1, Int = 2, Int64 = 3, Double = 4, String = 5, Point = 6, Size = 7, Strings = 8,
    Ints = 9, Doubles = 10, Reference = 11, Enum = 12, SectionOpen = 13, SectionClose = 14
};
const char* name(quint8 tag);
}  // namespace FWBinaryTag

class FWBinarySavingArchive : public FWParameterSynchronizationInterface {
public:
    bool isLoading() const override { return false; }
    int openSection(const QString& name) override;
    void closeSection() override;

    FW_ARCHIVE_SYNCHRONIZE_OVERRIDES

    const QByteArray& payload() const { return payload_; }

private:
    void header(quint8 tag, const QString& name);
    void putString(const QString& s);
    template <class T>
    void put(T value);

    QByteArray payload_;
};

class FWBinaryLoadingArchive : public FWParameterSynchronizationInterface {
public:
    // Parses and checks the whole payload up front, so that a damaged block
    // is refused before any value reaches an object. `baseOffset` is the
    // payload's byte offset in the file, for messages.
    FWBinaryLoadingArchive(QByteArray payload, std::string fileName, qint64 baseOffset, qint64 objectId,
                           QString objectType);

    // A payload this process saved from the same object a moment ago (the
    // backup restored after a failed load): array shapes are not checked
    // against what the structure declares, because the object may have
    // declared a shape its old data never had.
    void trustShapes() { trustShapes_ = true; }

    bool isLoading() const override { return true; }
    int openSection(const QString& name) override;
    void closeSection() override;

    FW_ARCHIVE_SYNCHRONIZE_OVERRIDES

private:
    struct Entry {
        quint8 tag;
        qint64 valueOffset;  // within payload_
        qint64 count;        // element count for lists; string byte length for strings
    };

    void parse();
    [[noreturn]] void fail(qint64 payloadOffset, const QString& parameter, const std::string& problem) const;
    const Entry* find(const QString& name, quint8 tag) const;
    QString key(const QString& name) const;
    template <class T>
    T get(qint64 offset) const;
    QString getString(qint64 offset, qint64 length) const;
    void checkRange(const Entry& e, const QString& name, double value, const FWParameterOptions& options) const;

    QByteArray payload_;
    bool trustShapes_ = false;
    std::string fileName_;
    qint64 baseOffset_;
    qint64 objectId_;
    QString objectType_;
    std::map<QString, Entry> entries_;
    QStringList sections_;  // open sections while loading
};
