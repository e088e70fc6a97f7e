#pragma once

#include "framework/FWParameterSynchronizationInterface.h"

#include <QVariant>

#include <vector>

// What the properties window shows: an object's parameters as one section
// per class of its hierarchy (Fig. 2.4), produced by running the object's own
// serializeParameters through FWTreeSavingArchive. There is no second list of
// parameters anywhere.
struct FWParameterTreeItem {
    QString name;            // section: the class name; value: the parameter name
    QString typeName;        // "section", "bool", "int", "int64", "double", "string", "enum", "point", ...
    QVariant value;          // bool/int/qint64/double/QString; enum: the value's name; others: display text
    QStringList enumNames;   // for enums
    FWParameterOptions options;
    bool editable = false;   // numbers, bools, strings and enums, unless read-only
    std::vector<FWParameterTreeItem> children;  // sections hold parameters

    bool isSection() const { return typeName == QLatin1String("section"); }
    const FWParameterTreeItem* find(const QString& section, const QString& parameter) const;
};

class FWTreeSavingArchive : public FWParameterSynchronizationInterface {
public:
    FWTreeSavingArchive();

    bool isLoading() const override { return false; }
    int openSection(const QString& name) override;
    void closeSection() override;

    FW_ARCHIVE_SYNCHRONIZE_OVERRIDES

    // Top level: the sections, in the order the object opened them.
    const FWParameterTreeItem& tree() const { return root_; }

private:
    FWParameterTreeItem& current();
    void add(const QString& name, const QString& typeName, const QVariant& value, const FWParameterOptions& options,
             bool editable);

    FWParameterTreeItem root_;
    std::vector<std::size_t> path_;  // indices of open sections
};

// Writes ONE edited parameter back into an object: every synchronize call
// leaves its value alone except the one named (section, parameter), which
// receives `value` converted to the parameter's type. Throws FWError when the
// value does not convert or is out of range; the object is then unchanged.
class FWTreeLoadingArchive : public FWParameterSynchronizationInterface {
public:
    FWTreeLoadingArchive(QString section, QString parameter, QVariant value);

    bool isLoading() const override { return true; }
    int openSection(const QString& name) override;
    void closeSection() override;

    FW_ARCHIVE_SYNCHRONIZE_OVERRIDES

    bool applied() const { return applied_; }

private:
    bool isTarget(const QString& name) const;
    void checkRange(double v, const FWParameterOptions& options) const;
    [[noreturn]] void fail(const std::string& problem) const;

    QString section_;
    QString parameter_;
    QVariant value_;
    QStringList open_;
    bool applied_ = false;
};
