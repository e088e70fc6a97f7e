#include "gui/views/ErrorLine.h"

#include "gui/app/EditorContext.h"

ErrorLine::ErrorLine(const QString& objectName, QWidget* parent) : QLabel(parent) {
    if (!objectName.isEmpty()) setObjectName(objectName);
    setStyleSheet(QStringLiteral("color: #b00020;"));
    setWordWrap(true);
    hide();
}

void ErrorLine::setMessage(const QString& message, EditorContext* context) {
    message_ = message;
    setText(message);
    setVisible(!message.isEmpty());
    if (!message.isEmpty() && context) context->showStatus(message);
}
