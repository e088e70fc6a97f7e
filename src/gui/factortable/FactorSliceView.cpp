#include "gui/factortable/FactorSliceView.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace {
constexpr int margin = 22;
}

FactorSliceView::FactorSliceView(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void FactorSliceView::setSlice(int columns, int rows, std::vector<double> values, double maximum) {
    columns_ = std::max(1, columns);
    rows_ = std::max(1, rows);
    values_ = std::move(values);
    maximum_ = maximum;
    update();
}

void FactorSliceView::setAxisTitles(const QString& columns, const QString& rows) {
    columnTitle_ = columns;
    rowTitle_ = rows;
    update();
}

QRect FactorSliceView::gridRect() const { return rect().adjusted(margin, margin, -4, -4); }

QRect FactorSliceView::cellRect(int column, int row) const {
    const QRect g = gridRect();
    const int x0 = g.left() + g.width() * column / columns_, x1 = g.left() + g.width() * (column + 1) / columns_;
    const int y0 = g.top() + g.height() * row / rows_, y1 = g.top() + g.height() * (row + 1) / rows_;
    return QRect(QPoint(x0, y0), QPoint(x1 - 1, y1 - 1));
}

void FactorSliceView::paintEvent(QPaintEvent* event) {
    (void)event;
    QPainter painter(this);
    painter.fillRect(rect(), palette().window());
    const bool showNumbers = cellRect(0, 0).width() > 34 && cellRect(0, 0).height() > 16;
    QFont small = font();
    small.setPointSizeF(7);
    painter.setFont(small);
    for (int r = 0; r < rows_; ++r)
        for (int c = 0; c < columns_; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c);
            const double v = i < values_.size() ? values_[i] : 0.0;
            const double t = maximum_ > 0 ? std::clamp(v / maximum_, 0.0, 1.0) : 0.0;
            const int grey = static_cast<int>(255 * (1.0 - t));
            const QRect cell = cellRect(c, r);
            painter.fillRect(cell, QColor(grey, grey, grey));
            if (showNumbers) {
                painter.setPen(grey < 128 ? Qt::white : Qt::black);
                painter.drawText(cell, Qt::AlignCenter, QString::number(v, 'g', 3));
            }
        }
    painter.setPen(QColor(0x88, 0x88, 0x88));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(gridRect().adjusted(0, 0, -1, -1));
    painter.setPen(palette().windowText().color());
    painter.drawText(QRect(margin, 2, width() - margin, margin - 4), Qt::AlignLeft | Qt::AlignVCenter,
                     columnTitle_ + QStringLiteral(" \u2192"));
    painter.save();
    painter.translate(margin - 6, margin);
    painter.rotate(90);
    painter.drawText(QRect(0, 0, height() - margin, margin - 6), Qt::AlignLeft | Qt::AlignBottom,
                     rowTitle_ + QStringLiteral(" \u2192"));
    painter.restore();
}

void FactorSliceView::mousePressEvent(QMouseEvent* event) {
    for (int r = 0; r < rows_; ++r)
        for (int c = 0; c < columns_; ++c)
            if (cellRect(c, r).contains(event->pos())) {
                emit cellClicked(c, r);
                return;
            }
}
