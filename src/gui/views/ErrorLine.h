#pragma once

#include <QLabel>

class EditorContext;

// The error line of a view: red, wrapped, hidden while there is no error;
// a message shown here also goes to the editor's status bar. The views that
// run jobs (trainer docks, experiment views, the pendulum view) keep their
// last error in it.
class ErrorLine : public QLabel {
public:
    explicit ErrorLine(const QString& objectName = QString(), QWidget* parent = nullptr);

    // Shows `message` (an empty one hides the line) and, when not empty and
    // there is a context, puts it on the status bar too.
    void setMessage(const QString& message, EditorContext* context);
    const QString& message() const { return message_; }

private:
    QString message_;
};
