#pragma once

#include "framework/FWParameterSynchronizationInterface.h"

#include <QDomElement>
#include <QVector>

#include <string>

// Reads parameters written by FWQDomSavingArchive. A parameter that is not
// in the file keeps its current (default) value, so files written before a
// parameter existed still load. A parameter of the wrong type, text that does
// not parse, or a value outside its declared range throws FWError with the
// file, line and column, the object and the parameter name.
class FWQDomLoadingArchive : public FWParameterSynchronizationInterface {
public:
    FWQDomLoadingArchive(QDomElement objectElement, std::string fileName, qint64 objectId, QString objectType);

    bool isLoading() const override { return true; }
    int openSection(const QString& name) override;
    void closeSection() override;

    FW_ARCHIVE_SYNCHRONIZE_OVERRIDES

    // Parses a double as written by the saving archive ("nan", "inf" included).
    static bool parseDouble(const QString& text, double& value);

private:
    // The element for `name` in the current section, or a null element.
    // Throws if it exists with another tag.
    QDomElement find(const QString& name, const QString& tag);
    [[noreturn]] void fail(const QDomNode& node, const QString& parameter, const std::string& problem) const;
    void checkRange(const QDomNode& node, const QString& name, double value, const FWParameterOptions& options) const;
    double readDoubleAttribute(const QDomElement& e, const QString& parameter, const QString& attribute) const;

    QVector<QDomElement> stack_;
    std::string fileName_;
    qint64 objectId_;
    QString objectType_;
};
