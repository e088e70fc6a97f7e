#pragma once

#include "factorgraph/engine/InferenceSettings.h"
#include "gui/dialogs/SerializableDialog.h"

#include <map>
#include <string>

class FactorGraph;
class QComboBox;
class QFormLayout;
class QLineEdit;
class QWidget;

// Inference settings of a factor graph: the method and one control per
// setting the registry declares for it (InferenceRegistry), with the
// settings' one-line text below, which can also be edited directly. OK
// applies the graph's `inference` parameter (one undo step).
class FactorGraphDialog : public SerializableDialog {
    Q_OBJECT
public:
    FactorGraphDialog(FactorGraph* graph, QWidget* parentWidget);

    // The settings the controls describe now (canonical); throws FWError.
    InferenceSettings currentSettings() const;

protected:
    void addControls(QBoxLayout* layout) override;
    bool evaluateControls() override;

private:
    // Rebuilds the setting controls for `settings` (canonical).
    void showSettings(const InferenceSettings& settings);
    void updateText();
    void setText(const QString& text);
    void applyText();

    QComboBox* method_ = nullptr;
    QFormLayout* settingsForm_ = nullptr;
    std::map<std::string, QWidget*> controls_;  // by setting key
    QLineEdit* text_ = nullptr;
    bool updating_ = false;
};
