#include "framework/FWParameterTree.h"

#include "framework/FWError.h"
#include "framework/FWQDomSavingArchive.h"
#include "framework/FWSerializable.h"
#include "framework/FWSerializableReference.h"

#include <cmath>

const FWParameterTreeItem* FWParameterTreeItem::find(const QString& section, const QString& parameter) const {
    for (const FWParameterTreeItem& s : children) {
        if (!s.isSection() || s.name != section) continue;
        for (const FWParameterTreeItem& p : s.children)
            if (!p.isSection() && p.name == parameter) return &p;
    }
    return nullptr;
}

// ---------------------------------------------------------------- saving

FWTreeSavingArchive::FWTreeSavingArchive() { root_.typeName = QStringLiteral("section"); }

FWParameterTreeItem& FWTreeSavingArchive::current() {
    FWParameterTreeItem* item = &root_;
    for (std::size_t i : path_) item = &item->children[i];
    return *item;
}

int FWTreeSavingArchive::openSection(const QString& name) {
    FWParameterTreeItem section;
    section.name = name;
    section.typeName = QStringLiteral("section");
    current().children.push_back(section);
    path_.push_back(current().children.size() - 1);
    return ARCHIVE_OK;
}

void FWTreeSavingArchive::closeSection() {
    if (!path_.empty()) path_.pop_back();
}

void FWTreeSavingArchive::add(const QString& name, const QString& typeName, const QVariant& value,
                              const FWParameterOptions& options, bool editable) {
    FWParameterTreeItem item;
    item.name = name;
    item.typeName = typeName;
    item.value = value;
    item.options = options;
    item.editable = editable && !options.readOnly;
    current().children.push_back(item);
}

void FWTreeSavingArchive::synchronize(const QString& name, bool& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("bool"), value, options, true);
}
void FWTreeSavingArchive::synchronize(const QString& name, int& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("int"), value, options, true);
}
void FWTreeSavingArchive::synchronize(const QString& name, qint64& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("int64"), value, options, true);
}
void FWTreeSavingArchive::synchronize(const QString& name, double& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("double"), value, options, true);
}
void FWTreeSavingArchive::synchronize(const QString& name, QString& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("string"), value, options, true);
}
void FWTreeSavingArchive::synchronize(const QString& name, QPointF& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("point"),
        QStringLiteral("%1, %2").arg(FWQDomSavingArchive::formatDouble(value.x()),
                                     FWQDomSavingArchive::formatDouble(value.y())),
        options, false);
}
void FWTreeSavingArchive::synchronize(const QString& name, QSizeF& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("size"),
        QStringLiteral("%1 x %2").arg(FWQDomSavingArchive::formatDouble(value.width()),
                                      FWQDomSavingArchive::formatDouble(value.height())),
        options, false);
}
void FWTreeSavingArchive::synchronize(const QString& name, QStringList& value, const FWParameterOptions& options) {
    add(name, QStringLiteral("strings"), value.join(QStringLiteral(", ")), options, false);
}
void FWTreeSavingArchive::synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions& options) {
    QStringList parts;
    for (int v : value) parts << QString::number(v);
    add(name, QStringLiteral("ints"), parts.join(QLatin1Char(' ')), options, false);
}
void FWTreeSavingArchive::synchronize(const QString& name, std::vector<double>& value, const FWParameterOptions& options) {
    QStringList parts;
    // Long arrays belong to the .data file; show their size only.
    if (value.size() > 16) {
        add(name, QStringLiteral("doubles"), QStringLiteral("%1 values").arg(value.size()), options, false);
        return;
    }
    for (double v : value) parts << FWQDomSavingArchive::formatDouble(v);
    add(name, QStringLiteral("doubles"), parts.join(QLatin1Char(' ')), options, false);
}
void FWTreeSavingArchive::synchronize(const QString& name, FWSerializableReference& value,
                                      const FWParameterOptions& options) {
    QString text;
    if (FWSerializable* t = value.target())
        text = QStringLiteral("%1 (%2)").arg(t->name()).arg(t->id());
    else if (value.pendingId() != 0)
        text = QStringLiteral("id %1").arg(value.pendingId());
    add(name, QStringLiteral("reference"), text, options, false);
}
void FWTreeSavingArchive::synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                          const FWParameterOptions& options) {
    add(name, QStringLiteral("enum"), (value >= 0 && value < valueNames.size()) ? valueNames[value] : QString(),
        options, true);
    current().children.back().enumNames = valueNames;
}
void FWTreeSavingArchive::synchronizeArray(const QString& name, std::vector<double>& value, std::size_t) {
    synchronize(name, value);
}

// ---------------------------------------------------------------- loading

FWTreeLoadingArchive::FWTreeLoadingArchive(QString section, QString parameter, QVariant value)
    : section_(std::move(section)), parameter_(std::move(parameter)), value_(std::move(value)) {}

int FWTreeLoadingArchive::openSection(const QString& name) {
    open_ << name;
    return ARCHIVE_OK;
}

void FWTreeLoadingArchive::closeSection() {
    if (!open_.isEmpty()) open_.removeLast();
}

bool FWTreeLoadingArchive::isTarget(const QString& name) const {
    return !applied_ && name == parameter_ && !open_.isEmpty() && open_.last() == section_;
}

void FWTreeLoadingArchive::fail(const std::string& problem) const {
    FWError::Location where;
    where.parameter = parameter_.toStdString();
    throw FWError(problem, where);
}

void FWTreeLoadingArchive::checkRange(double v, const FWParameterOptions& options) const {
    if (options.readOnly) fail("the parameter is read-only");
    if (std::isnan(v) || v < options.minimum || v > options.maximum)
        fail("value " + QString::number(v).toStdString() + " is outside the allowed range [" +
             QString::number(options.minimum).toStdString() + ", " + QString::number(options.maximum).toStdString() + "]");
}

void FWTreeLoadingArchive::synchronize(const QString& name, bool& value, const FWParameterOptions& options) {
    if (!isTarget(name)) return;
    if (options.readOnly) fail("the parameter is read-only");
    value = value_.toBool();
    applied_ = true;
}
void FWTreeLoadingArchive::synchronize(const QString& name, int& value, const FWParameterOptions& options) {
    if (!isTarget(name)) return;
    bool ok = false;
    const int v = value_.toInt(&ok);
    if (!ok) fail("'" + value_.toString().toStdString() + "' is not an integer");
    checkRange(v, options);
    value = v;
    applied_ = true;
}
void FWTreeLoadingArchive::synchronize(const QString& name, qint64& value, const FWParameterOptions& options) {
    if (!isTarget(name)) return;
    bool ok = false;
    const qint64 v = value_.toLongLong(&ok);
    if (!ok) fail("'" + value_.toString().toStdString() + "' is not an integer");
    checkRange(static_cast<double>(v), options);
    value = v;
    applied_ = true;
}
void FWTreeLoadingArchive::synchronize(const QString& name, double& value, const FWParameterOptions& options) {
    if (!isTarget(name)) return;
    bool ok = false;
    const double v = value_.toDouble(&ok);
    if (!ok) fail("'" + value_.toString().toStdString() + "' is not a number");
    checkRange(v, options);
    value = v;
    applied_ = true;
}
void FWTreeLoadingArchive::synchronize(const QString& name, QString& value, const FWParameterOptions& options) {
    if (!isTarget(name)) return;
    if (options.readOnly) fail("the parameter is read-only");
    value = value_.toString();
    applied_ = true;
}
void FWTreeLoadingArchive::synchronize(const QString& name, QPointF&, const FWParameterOptions&) {
    if (isTarget(name)) fail("points are not edited in the properties window");
}
void FWTreeLoadingArchive::synchronize(const QString& name, QSizeF&, const FWParameterOptions&) {
    if (isTarget(name)) fail("sizes are not edited in the properties window");
}
void FWTreeLoadingArchive::synchronize(const QString& name, QStringList&, const FWParameterOptions&) {
    if (isTarget(name)) fail("lists are not edited in the properties window");
}
void FWTreeLoadingArchive::synchronize(const QString& name, std::vector<int>&, const FWParameterOptions&) {
    if (isTarget(name)) fail("lists are not edited in the properties window");
}
void FWTreeLoadingArchive::synchronize(const QString& name, std::vector<double>&, const FWParameterOptions&) {
    if (isTarget(name)) fail("lists are not edited in the properties window");
}
void FWTreeLoadingArchive::synchronize(const QString& name, FWSerializableReference&, const FWParameterOptions&) {
    if (isTarget(name)) fail("links are edited in the object's dialog");
}
void FWTreeLoadingArchive::synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                           const FWParameterOptions& options) {
    if (!isTarget(name)) return;
    if (options.readOnly) fail("the parameter is read-only");
    int index = valueNames.indexOf(value_.toString());
    if (index < 0 && value_.type() == QVariant::Int) index = value_.toInt();
    if (index < 0 || index >= valueNames.size())
        fail("unknown value '" + value_.toString().toStdString() + "'; expected one of: " +
             valueNames.join(QStringLiteral(", ")).toStdString());
    value = index;
    applied_ = true;
}
void FWTreeLoadingArchive::synchronizeArray(const QString& name, std::vector<double>&, std::size_t) {
    if (isTarget(name)) fail("arrays are not edited in the properties window");
}
