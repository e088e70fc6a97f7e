#include "gui/factortable/FactorTableWidget.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/factortable/FactorSliceView.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

FactorTableWidget::FactorTableWidget(QWidget* parent)
    : QWidget(parent), columnBox_(new QComboBox(this)), rowBox_(new QComboBox(this)), indexPanel_(new QWidget(this)),
      slice_(new FactorSliceView(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* axes = new QFormLayout;
    axes->addRow(tr("Columns:"), columnBox_);
    axes->addRow(tr("Rows:"), rowBox_);
    layout->addLayout(axes);
    indexGrid_ = new QGridLayout(indexPanel_);
    indexGrid_->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(indexPanel_);
    layout->addWidget(slice_, 1);
    auto axisChanged = [this] {
        if (rebuilding_) return;
        // The two shown axes must differ; the row axis gives way.
        if (rowAxis() >= 0 && rowAxis() == columnAxis()) rowBox_->setCurrentIndex(0);
        rebuildAxes();
    };
    connect(columnBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, axisChanged);
    connect(rowBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, axisChanged);
    connect(slice_, &FactorSliceView::cellClicked, this,
            [this](int c, int r) { emit cellActivated(statesAt(c, r)); });
}

void FactorTableWidget::setFactor(FactorNode* factor) {
    factor_ = factor;
    shownDims_.clear();
    refresh();
}

int FactorTableWidget::columnAxis() const { return columnBox_->currentData().isValid() ? columnBox_->currentData().toInt() : -1; }
int FactorTableWidget::rowAxis() const { return rowBox_->currentData().isValid() ? rowBox_->currentData().toInt() : -1; }

void FactorTableWidget::setAxes(int columnAxis, int rowAxis) {
    rebuilding_ = true;
    columnBox_->setCurrentIndex(std::max(0, columnBox_->findData(columnAxis)));
    rowBox_->setCurrentIndex(std::max(0, rowBox_->findData(rowAxis)));
    rebuilding_ = false;
    rebuildAxes();
}

void FactorTableWidget::setIndex(int axis, int index) {
    if (axis < 0 || static_cast<std::size_t>(axis) >= index_.size()) return;
    if (QSpinBox* box = indexBoxes_[static_cast<std::size_t>(axis)])
        box->setValue(index);
    else
        index_[static_cast<std::size_t>(axis)] = index;
    redraw();
}

void FactorTableWidget::refresh() {
    if (!factor_) {
        slice_->setSlice(1, 1, {}, 1);
        return;
    }
    if (factor_->dims() != shownDims_ || columnBox_->count() != factor_->dimensionality()) {
        // The shape changed (or a new factor): rebuild the axis choosers.
        shownDims_ = factor_->dims();
        rebuilding_ = true;
        const int oldColumn = columnAxis(), oldRow = rowAxis();
        columnBox_->clear();
        rowBox_->clear();
        rowBox_->addItem(tr("(one row)"));
        const auto& vars = factor_->variables();
        for (std::size_t a = 0; a < vars.size(); ++a) {
            const QString label = QStringLiteral("%1 (%2 states)").arg(vars[a]->name()).arg(vars[a]->states());
            columnBox_->addItem(label, static_cast<int>(a));
            rowBox_->addItem(label, static_cast<int>(a));
        }
        const int n = factor_->dimensionality();
        columnBox_->setCurrentIndex(oldColumn >= 0 && oldColumn < n ? oldColumn : 0);
        const int row = oldRow >= 0 && oldRow < n && oldRow != columnAxis() ? oldRow : (n > 1 ? 1 : -1);
        rowBox_->setCurrentIndex(std::max(0, rowBox_->findData(row)));
        index_.assign(static_cast<std::size_t>(n), 0);
        rebuilding_ = false;
        rebuildAxes();
        return;
    }
    redraw();
}

void FactorTableWidget::rebuildAxes() {
    while (QLayoutItem* item = indexGrid_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    indexBoxes_.assign(index_.size(), nullptr);
    if (factor_) {
        const auto& vars = factor_->variables();
        int row = 0;
        for (std::size_t a = 0; a < vars.size(); ++a) {
            if (static_cast<int>(a) == columnAxis() || static_cast<int>(a) == rowAxis()) continue;
            auto* label = new QLabel(vars[a]->name() + QLatin1Char(':'), indexPanel_);
            auto* slider = new QSlider(Qt::Horizontal, indexPanel_);
            auto* box = new QSpinBox(indexPanel_);
            slider->setRange(0, vars[a]->states() - 1);
            box->setRange(0, vars[a]->states() - 1);
            index_[a] = std::min(index_[a], vars[a]->states() - 1);
            slider->setValue(index_[a]);
            box->setValue(index_[a]);
            connect(slider, &QSlider::valueChanged, box, &QSpinBox::setValue);
            connect(box, QOverload<int>::of(&QSpinBox::valueChanged), slider, &QSlider::setValue);
            connect(box, QOverload<int>::of(&QSpinBox::valueChanged), this, [this, a](int v) {
                index_[a] = v;
                redraw();
            });
            indexGrid_->addWidget(label, row, 0);
            indexGrid_->addWidget(slider, row, 1);
            indexGrid_->addWidget(box, row, 2);
            indexBoxes_[a] = box;
            ++row;
        }
    }
    redraw();
}

std::vector<int> FactorTableWidget::statesAt(int column, int row) const {
    std::vector<int> states = index_;
    if (columnAxis() >= 0 && static_cast<std::size_t>(columnAxis()) < states.size())
        states[static_cast<std::size_t>(columnAxis())] = column;
    if (rowAxis() >= 0 && static_cast<std::size_t>(rowAxis()) < states.size())
        states[static_cast<std::size_t>(rowAxis())] = row;
    return states;
}

void FactorTableWidget::redraw() {
    if (!factor_ || factor_->dims() != shownDims_) {
        slice_->setSlice(1, 1, {}, 1);
        return;
    }
    const std::vector<int> dims = factor_->dims();
    const int columns = columnAxis() >= 0 ? dims[static_cast<std::size_t>(columnAxis())] : 1;
    const int rows = rowAxis() >= 0 ? dims[static_cast<std::size_t>(rowAxis())] : 1;
    const std::vector<double>& table = factor_->table();
    const double maximum = table.empty() ? 1.0 : *std::max_element(table.begin(), table.end());
    std::vector<double> values(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
            values[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(c)] =
                factor_->entry(statesAt(c, r));
    slice_->setSlice(columns, rows, std::move(values), maximum);
    const auto& vars = factor_->variables();
    slice_->setAxisTitles(columnAxis() >= 0 ? vars[static_cast<std::size_t>(columnAxis())]->name() : QString(),
                          rowAxis() >= 0 ? vars[static_cast<std::size_t>(rowAxis())]->name() : QString());
}
