#pragma once

#include "framework/FWParameterSynchronizationInterface.h"

#include <QDomDocument>
#include <QDomElement>
#include <QVector>

// Writes parameters as XML elements below an object's element: one
// <section class="..."> per class, one element per parameter whose tag names
// its type (see docs/file-formats.md).
class FWQDomSavingArchive : public FWParameterSynchronizationInterface {
public:
    FWQDomSavingArchive(QDomDocument& document, QDomElement objectElement);

    bool isLoading() const override { return false; }
    int openSection(const QString& name) override;
    void closeSection() override;

    FW_ARCHIVE_SYNCHRONIZE_OVERRIDES

    // Shortest text that reads back to exactly the same double.
    static QString formatDouble(double value);

private:
    QDomElement addParameter(const QString& tag, const QString& name, const QString& text = QString());

    QDomDocument& document_;
    QVector<QDomElement> stack_;
};
