#include "framework/FWQDomLoadingArchive.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWSerializableReference.h"

#include <QRegularExpression>

#include <cmath>
#include <limits>

namespace {
// XML's white space (space, tab, CR, LF) separates list items, as in xs:list.
const QRegularExpression& xmlWhiteSpace() {
    static const QRegularExpression ws(QStringLiteral("[ \\t\\r\\n]+"));
    return ws;
}
}  // namespace

FWQDomLoadingArchive::FWQDomLoadingArchive(QDomElement objectElement, std::string fileName, qint64 objectId,
                                           QString objectType)
    : fileName_(std::move(fileName)), objectId_(objectId), objectType_(std::move(objectType)) {
    stack_.push_back(objectElement);
}

void FWQDomLoadingArchive::fail(const QDomNode& node, const QString& parameter, const std::string& problem) const {
    FWError::Location where;
    where.file = fileName_;
    where.line = node.lineNumber();
    where.column = node.columnNumber();
    where.objectId = objectId_;
    where.objectType = objectType_.toStdString();
    where.parameter = parameter.toStdString();
    throw FWError(problem, where);
}

int FWQDomLoadingArchive::openSection(const QString& name) {
    for (QDomElement e = stack_.back().firstChildElement(QStringLiteral("section")); !e.isNull();
         e = e.nextSiblingElement(QStringLiteral("section"))) {
        if (e.attribute(QStringLiteral("class")) == name) {
            stack_.push_back(e);
            return ARCHIVE_OK;
        }
    }
    return ARCHIVE_SECTION_MISSING;
}

void FWQDomLoadingArchive::closeSection() {
    if (stack_.size() > 1) stack_.pop_back();
}

QDomElement FWQDomLoadingArchive::find(const QString& name, const QString& tag) {
    for (QDomElement e = stack_.back().firstChildElement(); !e.isNull(); e = e.nextSiblingElement()) {
        if (e.tagName() == QLatin1String("section") || e.tagName() == QLatin1String("object")) continue;
        if (e.attribute(QStringLiteral("name")) != name) continue;
        if (e.tagName() != tag)
            fail(e, name, "expected a <" + tag.toStdString() + "> element, found <" + e.tagName().toStdString() + ">");
        return e;
    }
    return QDomElement();
}

bool FWQDomLoadingArchive::parseDouble(const QString& text, double& value) {
    const QString t = text.trimmed();
    if (t == QLatin1String("nan")) {
        value = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    if (t == QLatin1String("inf")) {
        value = std::numeric_limits<double>::infinity();
        return true;
    }
    if (t == QLatin1String("-inf")) {
        value = -std::numeric_limits<double>::infinity();
        return true;
    }
    bool ok = false;
    value = t.toDouble(&ok);
    return ok;
}

void FWQDomLoadingArchive::checkRange(const QDomNode& node, const QString& name, double value,
                                      const FWParameterOptions& options) const {
    if (std::isnan(value) && (std::isfinite(options.minimum) || std::isfinite(options.maximum)))
        fail(node, name, "value is not a number");
    if (value < options.minimum || value > options.maximum)
        fail(node, name,
             "value " + FWParameterCheck::number(value) + " is outside the allowed range [" +
                 FWParameterCheck::number(options.minimum) + ", " + FWParameterCheck::number(options.maximum) + "]");
}

void FWQDomLoadingArchive::synchronize(const QString& name, bool& value, const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("bool"));
    if (e.isNull()) return;
    const QString t = e.text().trimmed();
    if (t == QLatin1String("true") || t == QLatin1String("1"))
        value = true;
    else if (t == QLatin1String("false") || t == QLatin1String("0"))
        value = false;
    else
        fail(e, name, "expected true or false, found '" + t.toStdString() + "'");
}

void FWQDomLoadingArchive::synchronize(const QString& name, int& value, const FWParameterOptions& options) {
    QDomElement e = find(name, QStringLiteral("int"));
    if (e.isNull()) return;
    bool ok = false;
    const int v = e.text().trimmed().toInt(&ok);
    if (!ok) fail(e, name, "expected an integer, found '" + e.text().trimmed().toStdString() + "'");
    checkRange(e, name, v, options);
    value = v;
}

void FWQDomLoadingArchive::synchronize(const QString& name, qint64& value, const FWParameterOptions& options) {
    QDomElement e = find(name, QStringLiteral("int64"));
    if (e.isNull()) return;
    bool ok = false;
    const qint64 v = e.text().trimmed().toLongLong(&ok);
    if (!ok) fail(e, name, "expected a 64-bit integer, found '" + e.text().trimmed().toStdString() + "'");
    checkRange(e, name, static_cast<double>(v), options);
    value = v;
}

void FWQDomLoadingArchive::synchronize(const QString& name, double& value, const FWParameterOptions& options) {
    QDomElement e = find(name, QStringLiteral("double"));
    if (e.isNull()) return;
    double v = 0;
    if (!parseDouble(e.text(), v)) fail(e, name, "expected a number, found '" + e.text().trimmed().toStdString() + "'");
    checkRange(e, name, v, options);
    value = v;
}

void FWQDomLoadingArchive::synchronize(const QString& name, QString& value, const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("string"));
    if (!e.isNull()) value = e.text();
}

double FWQDomLoadingArchive::readDoubleAttribute(const QDomElement& e, const QString& parameter,
                                                 const QString& attribute) const {
    double v = 0;
    if (!e.hasAttribute(attribute) || !parseDouble(e.attribute(attribute), v))
        fail(e, parameter, "expected a number in attribute '" + attribute.toStdString() + "'");
    return v;
}

void FWQDomLoadingArchive::synchronize(const QString& name, QPointF& value, const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("point"));
    if (e.isNull()) return;
    value = QPointF(readDoubleAttribute(e, name, QStringLiteral("x")), readDoubleAttribute(e, name, QStringLiteral("y")));
}

void FWQDomLoadingArchive::synchronize(const QString& name, QSizeF& value, const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("size"));
    if (e.isNull()) return;
    value = QSizeF(readDoubleAttribute(e, name, QStringLiteral("width")),
                   readDoubleAttribute(e, name, QStringLiteral("height")));
}

void FWQDomLoadingArchive::synchronize(const QString& name, QStringList& value, const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("strings"));
    if (e.isNull()) return;
    QStringList list;
    for (QDomElement item = e.firstChildElement(); !item.isNull(); item = item.nextSiblingElement()) {
        if (item.tagName() != QLatin1String("item"))
            fail(item, name, "expected <item> elements, found <" + item.tagName().toStdString() + ">");
        list << item.text();
    }
    value = list;
}

void FWQDomLoadingArchive::synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions& options) {
    QDomElement e = find(name, QStringLiteral("ints"));
    if (e.isNull()) return;
    const QStringList parts = e.text().split(xmlWhiteSpace(), Qt::SkipEmptyParts);
    std::vector<int> v;
    v.reserve(static_cast<std::size_t>(parts.size()));
    for (int i = 0; i < parts.size(); ++i) {
        bool ok = false;
        const int x = parts[i].toInt(&ok);
        if (!ok)
            fail(e, name, "entry " + std::to_string(i) + " is not an integer: '" + parts[i].toStdString() + "'");
        checkRange(e, name, x, options);
        v.push_back(x);
    }
    value = std::move(v);
}

void FWQDomLoadingArchive::synchronize(const QString& name, std::vector<double>& value,
                                       const FWParameterOptions& options) {
    QDomElement e = find(name, QStringLiteral("doubles"));
    if (e.isNull()) return;
    const QStringList parts = e.text().split(xmlWhiteSpace(), Qt::SkipEmptyParts);
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(parts.size()));
    for (int i = 0; i < parts.size(); ++i) {
        double x = 0;
        if (!parseDouble(parts[i], x))
            fail(e, name, "entry " + std::to_string(i) + " is not a number: '" + parts[i].toStdString() + "'");
        checkRange(e, name, x, options);
        v.push_back(x);
    }
    value = std::move(v);
}

void FWQDomLoadingArchive::synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("reference"));
    if (e.isNull()) return;
    bool ok = false;
    const qint64 id = e.attribute(QStringLiteral("id")).toLongLong(&ok);
    if (!ok || id < 0) fail(e, name, "expected a numeric object id in attribute 'id'");
    value.setPendingId(id);
}

void FWQDomLoadingArchive::synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                           const FWParameterOptions&) {
    QDomElement e = find(name, QStringLiteral("enum"));
    if (e.isNull()) return;
    const QString t = e.text().trimmed();
    const int index = valueNames.indexOf(t);
    if (index < 0)
        fail(e, name, "unknown value '" + t.toStdString() + "'; expected one of: " +
                          valueNames.join(QStringLiteral(", ")).toStdString());
    value = index;
}

void FWQDomLoadingArchive::synchronizeArray(const QString& name, std::vector<double>& value, std::size_t expectedSize) {
    std::vector<double> v = value;
    synchronize(name, v);
    if (v.size() != expectedSize)
        fail(stack_.back(), name,
             "array has " + std::to_string(v.size()) + " entries, expected " + std::to_string(expectedSize));
    value = std::move(v);
}
