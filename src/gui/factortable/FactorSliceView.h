#pragma once

#include <QWidget>

#include <vector>

// One 2-D slice of a factor as grey values, darker = higher (Fig. 2.2).
// Values are scaled to the whole table's maximum so that slices compare.
// A click on a cell reports its (column, row).
class FactorSliceView : public QWidget {
    Q_OBJECT
public:
    explicit FactorSliceView(QWidget* parent = nullptr);

    // values[row * columns + column]
    void setSlice(int columns, int rows, std::vector<double> values, double maximum);
    void setAxisTitles(const QString& columns, const QString& rows);
    QRect cellRect(int column, int row) const;

    QSize sizeHint() const override { return QSize(320, 260); }
    QSize minimumSizeHint() const override { return QSize(120, 100); }

signals:
    void cellClicked(int column, int row);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    QRect gridRect() const;

    int columns_ = 1, rows_ = 1;
    std::vector<double> values_;
    double maximum_ = 1;
    QString columnTitle_, rowTitle_;
};
