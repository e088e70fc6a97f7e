#pragma once

#include <QDialog>

#include <optional>
#include <vector>

class EditorContext;
class ErrorLine;
class QLineEdit;

// "Soft evidence..." on a variable: one likelihood per state. OK sets the
// evidence as one undo step; input that cannot be used (not a number, the
// wrong count, a negative entry, a refused edit) is named in the dialog's
// error line and the dialog stays open with the text as typed.
class SoftEvidenceDialog : public QDialog {
    Q_OBJECT
public:
    SoftEvidenceDialog(EditorContext* context, qint64 variableId, QWidget* parent = nullptr);

    // The numbers of `text` (separated by blanks, commas or semicolons);
    // nothing, with `error` set, when a part is not a number.
    static std::optional<std::vector<double>> parse(const QString& text, QString* error);

    void accept() override;

private:
    EditorContext* context_;
    qint64 variableId_;
    QLineEdit* values_;
    ErrorLine* error_;
};
