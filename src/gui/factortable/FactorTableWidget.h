#pragma once

#include <QWidget>

#include <vector>

class FactorNode;
class FactorSliceView;
class QComboBox;
class QGridLayout;
class QSpinBox;

// A factor of any dimensionality as a 2-D slice of grey values (Fig. 2.2):
// two combo boxes choose the connected variables along the columns and the
// rows, a slider with a spin box per other variable picks its index. Used
// by the factor dialog (editing) and the factor contents monitor (live).
class FactorTableWidget : public QWidget {
    Q_OBJECT
public:
    explicit FactorTableWidget(QWidget* parent = nullptr);

    // The owner keeps `factor` alive or calls setFactor(nullptr) first.
    void setFactor(FactorNode* factor);
    FactorNode* factor() const { return factor_; }
    // Re-reads the table (and the axes, if the factor's shape changed).
    void refresh();

    int columnAxis() const;
    int rowAxis() const;  // -1: one row
    void setAxes(int columnAxis, int rowAxis);
    void setIndex(int axis, int index);
    // The full state of the entry shown at (column, row).
    std::vector<int> statesAt(int column, int row) const;
    FactorSliceView* sliceView() const { return slice_; }

signals:
    void cellActivated(const std::vector<int>& states);

private:
    void rebuildAxes();
    void redraw();

    FactorNode* factor_ = nullptr;
    std::vector<int> shownDims_;
    QComboBox* columnBox_;
    QComboBox* rowBox_;
    QGridLayout* indexGrid_;
    QWidget* indexPanel_;
    std::vector<QSpinBox*> indexBoxes_;  // per axis; nullptr for the shown axes
    std::vector<int> index_;             // per axis
    FactorSliceView* slice_;
    bool rebuilding_ = false;
};
