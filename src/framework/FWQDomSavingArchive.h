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

    void synchronize(const QString& name, bool& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, int& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, qint64& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, double& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, QString& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, QPointF& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, QSizeF& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, QStringList& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, std::vector<double>& value, const FWParameterOptions& options = {}) override;
    void synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions& options = {}) override;
    void synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                         const FWParameterOptions& options = {}) override;
    void synchronizeArray(const QString& name, std::vector<double>& value, std::size_t expectedSize) override;

    using FWParameterSynchronizationInterface::synchronize;

    // Shortest text that reads back to exactly the same double.
    static QString formatDouble(double value);

private:
    QDomElement addParameter(const QString& tag, const QString& name, const QString& text = QString());

    QDomDocument& document_;
    QVector<QDomElement> stack_;
};
