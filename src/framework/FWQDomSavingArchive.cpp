#include "framework/FWQDomSavingArchive.h"

#include "framework/FWSerializableReference.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

FWQDomSavingArchive::FWQDomSavingArchive(QDomDocument& document, QDomElement objectElement) : document_(document) {
    stack_.push_back(objectElement);
}

int FWQDomSavingArchive::openSection(const QString& name) {
    QDomElement section = document_.createElement(QStringLiteral("section"));
    section.setAttribute(QStringLiteral("class"), name);
    stack_.back().appendChild(section);
    stack_.push_back(section);
    return ARCHIVE_OK;
}

void FWQDomSavingArchive::closeSection() {
    if (stack_.size() > 1) stack_.pop_back();
}

QDomElement FWQDomSavingArchive::addParameter(const QString& tag, const QString& name, const QString& text) {
    QDomElement e = document_.createElement(tag);
    e.setAttribute(QStringLiteral("name"), name);
    if (!text.isNull()) e.appendChild(document_.createTextNode(text));
    stack_.back().appendChild(e);
    return e;
}

QString FWQDomSavingArchive::formatDouble(double value) {
    if (std::isnan(value)) return QStringLiteral("nan");
    if (std::isinf(value)) return value > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    // Try increasing precision until the text reads back exactly: short
    // numbers for people, exact numbers for the machine.
    char buffer[40];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value) break;
    }
    return QString::fromLatin1(buffer);
}

void FWQDomSavingArchive::synchronize(const QString& name, bool& value, const FWParameterOptions&) {
    addParameter(QStringLiteral("bool"), name, value ? QStringLiteral("true") : QStringLiteral("false"));
}

void FWQDomSavingArchive::synchronize(const QString& name, int& value, const FWParameterOptions&) {
    addParameter(QStringLiteral("int"), name, QString::number(value));
}

void FWQDomSavingArchive::synchronize(const QString& name, qint64& value, const FWParameterOptions&) {
    addParameter(QStringLiteral("int64"), name, QString::number(value));
}

void FWQDomSavingArchive::synchronize(const QString& name, double& value, const FWParameterOptions&) {
    addParameter(QStringLiteral("double"), name, formatDouble(value));
}

void FWQDomSavingArchive::synchronize(const QString& name, QString& value, const FWParameterOptions&) {
    addParameter(QStringLiteral("string"), name, value.isNull() ? QStringLiteral("") : value);
}

void FWQDomSavingArchive::synchronize(const QString& name, QPointF& value, const FWParameterOptions&) {
    QDomElement e = addParameter(QStringLiteral("point"), name);
    e.setAttribute(QStringLiteral("x"), formatDouble(value.x()));
    e.setAttribute(QStringLiteral("y"), formatDouble(value.y()));
}

void FWQDomSavingArchive::synchronize(const QString& name, QSizeF& value, const FWParameterOptions&) {
    QDomElement e = addParameter(QStringLiteral("size"), name);
    e.setAttribute(QStringLiteral("width"), formatDouble(value.width()));
    e.setAttribute(QStringLiteral("height"), formatDouble(value.height()));
}

void FWQDomSavingArchive::synchronize(const QString& name, QStringList& value, const FWParameterOptions&) {
    QDomElement e = addParameter(QStringLiteral("strings"), name);
    for (const QString& s : value) {
        QDomElement item = document_.createElement(QStringLiteral("item"));
        item.appendChild(document_.createTextNode(s));
        e.appendChild(item);
    }
}

void FWQDomSavingArchive::synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions&) {
    QStringList parts;
    for (int v : value) parts << QString::number(v);
    addParameter(QStringLiteral("ints"), name, parts.join(QLatin1Char(' ')));
}

void FWQDomSavingArchive::synchronize(const QString& name, std::vector<double>& value, const FWParameterOptions&) {
    QStringList parts;
    for (double v : value) parts << formatDouble(v);
    addParameter(QStringLiteral("doubles"), name, parts.join(QLatin1Char(' ')));
}

void FWQDomSavingArchive::synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions&) {
    QDomElement e = addParameter(QStringLiteral("reference"), name);
    e.setAttribute(QStringLiteral("id"), QString::number(value.idForSaving()));
}

void FWQDomSavingArchive::synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                          const FWParameterOptions&) {
    const QString text = (value >= 0 && value < valueNames.size()) ? valueNames[value] : QString::number(value);
    addParameter(QStringLiteral("enum"), name, text);
}

void FWQDomSavingArchive::synchronizeArray(const QString& name, std::vector<double>& value, std::size_t) {
    synchronize(name, value);
}
