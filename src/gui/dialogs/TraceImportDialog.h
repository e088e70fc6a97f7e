#pragma once

#include <QDialog>

class QCheckBox;
class QLineEdit;

// File → Import trace (CSV): the file and whether values outside a data
// variable's range may be clamped to its edge (off unless the user asks).
class TraceImportDialog : public QDialog {
    Q_OBJECT
public:
    TraceImportDialog(const QString& modelName, const QString& startDirectory, QWidget* parent = nullptr);
    QString path() const;
    bool clamp() const;

private:
    QLineEdit* path_;
    QCheckBox* clamp_;
};
