// fgc-plot: draws the figures of docs/results-pendulum.md as SVG with
// QPainter on a QSvgGenerator, from the files `fgcontrol-cli run` writes.
//
//   fgc-plot deviation SERIES.csv OUT.svg [--from S] [--to S] [--title T]
//       Fig. 3.7: |angle - target| over time, controller (black) and PID (grey),
//       from NAME-series.csv (--series DIR); target changes as thin lines.
//   fgc-plot field FIELD.csv OUT.svg [--title T]
//       Fig. 3.6: the inferred motor command at speed 0 as arrows over
//       (current angle, target angle), from NAME-field.csv; a dot where the
//       controller fell back to its default command.
//   fgc-plot likelihood OUT.svg RESULTS.json[:NAME,NAME...]... [--title T] [--per-point N]
//       Figs. 3.16 / 3.18: log_likelihood_per_round of the experiments in the
//       results files (all, or the named ones); --per-point divides by N
//       (the training points) to show the average log-likelihood.
//   fgc-plot penalties RESULTS.json OUT.svg [--experiment NAME] [--median] [--title T]
//       Figs. 4.8 / 4.9: the mean path penalty per goal-distance group over
//       the training steps (penalty_curves of an HNN experiment; --median:
//       the median over the runs, penalty_curves_median), on a logarithmic
//       axis (early penalties are orders of magnitude above the final ones).
//   fgc-plot reach TRACE.csv OUT.svg [--compare TRACE2.csv] [--from S] [--to S] [--title T]
//       Figs. 3.22 / 3.23: the arm tip's distance to its target over time
//       (NAME-trace.csv of a Katana experiment, black; --compare: a second
//       trace, e.g. NAME-trace-kdl.csv, grey), target changes as thin lines.
//   fgc-plot png IN.svg OUT.png
//       Renders an SVG to PNG (to look at a figure without a browser).
//
// Run with QT_QPA_PLATFORM=offscreen on a machine without a display.
#include <QBuffer>
#include <QFile>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>
#include <QSvgRenderer>
#include <QImage>

#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

namespace {

struct Failure {
    std::string message;
};

using Table = std::map<QString, std::vector<double>>;

Table readCsv(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) throw Failure{path.toStdString() + ": cannot open"};
    const QList<QByteArray> header = file.readLine().trimmed().split(',');
    Table table;
    int line = 1;
    while (!file.atEnd()) {
        ++line;
        const QByteArray row = file.readLine().trimmed();
        if (row.isEmpty()) continue;
        const QList<QByteArray> cells = row.split(',');
        if (cells.size() != header.size())
            throw Failure{path.toStdString() + ":" + std::to_string(line) + ": expected " +
                          std::to_string(header.size()) + " columns"};
        for (int i = 0; i < cells.size(); ++i) {
            bool ok = false;
            const double v = cells[i].toDouble(&ok);
            if (!ok) throw Failure{path.toStdString() + ":" + std::to_string(line) + ": not a number"};
            table[QString::fromLatin1(header[i])].push_back(v);
        }
    }
    return table;
}

const std::vector<double>& column(const Table& t, const char* name, const QString& path) {
    auto it = t.find(QString::fromLatin1(name));
    if (it == t.end()) throw Failure{path.toStdString() + ": no column '" + name + "'"};
    return it->second;
}

// Round tick spacing covering [lo, hi] with about `count` ticks.
double tickStep(double lo, double hi, int count) {
    const double raw = (hi - lo) / std::max(1, count);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * magnitude >= raw) return m * magnitude;
    return 10 * magnitude;
}

// A rectangular chart: data ranges, margins, axes with ticks and labels.
class Chart {
public:
    Chart(QPainter& p, QSize size, double x0, double x1, double y0, double y1)
        : p_(p), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
        area_ = QRectF(70, 40, size.width() - 70 - 20, size.height() - 40 - 55);
    }
    QPointF at(double x, double y) const {
        return {area_.left() + (x - x0_) / (x1_ - x0_) * area_.width(),
                area_.bottom() - (y - y0_) / (y1_ - y0_) * area_.height()};
    }
    const QRectF& area() const { return area_; }
    void axes(const QString& title, const QString& xLabel, const QString& yLabel, double xStep = 0, double yStep = 0,
              const std::function<QString(double)>& yText = {}) {
        p_.setPen(QPen(Qt::black, 1));
        p_.setBrush(Qt::NoBrush);
        p_.drawRect(area_);
        QFont f = p_.font();
        f.setPixelSize(11);
        p_.setFont(f);
        const QFontMetricsF fm(f);
        if (xStep <= 0) xStep = tickStep(x0_, x1_, 8);
        if (yStep <= 0) yStep = tickStep(y0_, y1_, 6);
        for (double x = std::ceil(x0_ / xStep - 1e-9) * xStep; x <= x1_ + 1e-9 * xStep; x += xStep) {
            const QPointF q = at(x, y0_);
            p_.drawLine(q, q + QPointF(0, 4));
            const QString s = QString::number(x, 'g', 6);
            p_.drawText(QPointF(q.x() - fm.horizontalAdvance(s) / 2, q.y() + 16), s);
        }
        for (double y = std::ceil(y0_ / yStep - 1e-9) * yStep; y <= y1_ + 1e-9 * yStep; y += yStep) {
            const QPointF q = at(x0_, y);
            p_.drawLine(q, q - QPointF(4, 0));
            const QString s = yText ? yText(y) : QString::number(y, 'g', 6);
            p_.drawText(QPointF(q.x() - 7 - fm.horizontalAdvance(s), q.y() + 4), s);
        }
        p_.drawText(QPointF(area_.center().x() - fm.horizontalAdvance(xLabel) / 2, area_.bottom() + 38), xLabel);
        p_.save();
        p_.translate(area_.left() - 55, area_.center().y() + fm.horizontalAdvance(yLabel) / 2);
        p_.rotate(-90);
        p_.drawText(QPointF(0, 0), yLabel);
        p_.restore();
        f.setPixelSize(14);
        f.setBold(true);
        p_.setFont(f);
        p_.drawText(QPointF(area_.left(), 24), title);
        f.setBold(false);
        f.setPixelSize(11);
        p_.setFont(f);
    }
    void legend(const std::vector<std::pair<QString, QPen>>& entries, bool bottom = false) {
        double y = bottom ? area_.bottom() - 8 - 16.0 * (static_cast<double>(entries.size()) - 1) : area_.top() + 16;
        for (const auto& [label, pen] : entries) {
            const double x = area_.right() - 230;
            p_.setPen(pen);
            p_.drawLine(QPointF(x, y - 4), QPointF(x + 24, y - 4));
            p_.setPen(Qt::black);
            p_.drawText(QPointF(x + 30, y), label);
            y += 16;
        }
    }

private:
    QPainter& p_;
    double x0_, x1_, y0_, y1_;
    QRectF area_;
};

// Drawn into memory; finish() writes the file through AtomicFile, so a full
// disk never leaves a truncated figure in place of the previous one.
struct Svg {
    QByteArray bytes;
    QBuffer buffer{&bytes};
    QSvgGenerator generator;
    QPainter painter;
    QString path;
    Svg(const QString& file, QSize size, const QString& title) : path(file) {
        buffer.open(QIODevice::WriteOnly);
        generator.setOutputDevice(&buffer);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(title);
        generator.setDescription(QStringLiteral("fgc-plot"));
        if (!painter.begin(&generator)) throw Failure{path.toStdString() + ": cannot write"};
        painter.setRenderHint(QPainter::Antialiasing);
        painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
    }
    void finish() {
        if (!painter.end()) throw Failure{path.toStdString() + ": cannot render the figure"};
        try {
            writeFileAtomically(path.toStdString(),
                                std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
        } catch (const FWError& e) {
            throw Failure{e.what()};
        }
    }
};

void deviationPlot(const QString& in, const QString& out, double from, double to, const QString& title) {
    const Table t = readCsv(in);
    const auto& sec = column(t, "seconds", in);
    const auto& dev = column(t, "deviation_deg", in);
    const auto& target = column(t, "target_deg", in);
    const bool pid = t.count(QStringLiteral("pid_deviation_deg")) > 0;
    if (sec.empty()) throw Failure{in.toStdString() + ": no rows"};
    if (to <= from) to = sec.back();
    const QSize size(900, 360);
    Svg svg(out, size, title);
    Chart chart(svg.painter, size, from, to, 0, 180);
    svg.painter.setClipRect(chart.area());
    svg.painter.setPen(QPen(QColor(200, 200, 255), 1));
    for (std::size_t i = 1; i < sec.size(); ++i)
        if (target[i] != target[i - 1] && sec[i] >= from && sec[i] <= to) {
            const double x = (sec[i] + sec[i - 1]) / 2;
            svg.painter.drawLine(chart.at(x, 0), chart.at(x, 180));
        }
    auto curve = [&](const std::vector<double>& y, const QPen& pen) {
        QPainterPath path;
        bool started = false;
        for (std::size_t i = 0; i < sec.size(); ++i) {
            if (sec[i] < from || sec[i] > to) continue;
            if (!started) path.moveTo(chart.at(sec[i], y[i]));
            else path.lineTo(chart.at(sec[i], y[i]));
            started = true;
        }
        svg.painter.setPen(pen);
        svg.painter.setBrush(Qt::NoBrush);
        svg.painter.drawPath(path);
    };
    const QPen pidPen(QColor(150, 150, 150), 1.2), fgPen(Qt::black, 1.4);
    if (pid) curve(column(t, "pid_deviation_deg", in), pidPen);
    curve(dev, fgPen);
    svg.painter.setClipping(false);
    chart.axes(title, QStringLiteral("time (s)"), QStringLiteral("|angle - target| (degrees)"), 0, 30);
    std::vector<std::pair<QString, QPen>> entries = {{QStringLiteral("factor-graph controller"), fgPen}};
    if (pid) entries.emplace_back(QStringLiteral("PID baseline"), pidPen);
    entries.emplace_back(QStringLiteral("new target"), QPen(QColor(200, 200, 255), 1));
    chart.legend(entries);
    svg.finish();
}

void fieldPlot(const QString& in, const QString& out, const QString& title) {
    const Table t = readCsv(in);
    const auto& angle = column(t, "angle_deg", in);
    const auto& target = column(t, "target_deg", in);
    const auto& command = column(t, "command", in);
    const auto& isDefault = column(t, "default", in);
    const QSize size(560, 560);
    Svg svg(out, size, title);
    Chart chart(svg.painter, size, 0, 360, 0, 360);
    const int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(angle.size()))));
    const double cell = 360.0 / std::max(1, n);
    QPainter& p = svg.painter;
    for (std::size_t i = 0; i < angle.size(); ++i) {
        const QPointF origin = chart.at(angle[i], target[i]);
        if (isDefault[i] != 0) {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(200, 60, 60));
            p.drawEllipse(origin, 1.8, 1.8);
            if (std::abs(command[i]) < 1e-9) continue;
        }
        // The command moves the current angle: an arrow along the x axis,
        // a full cell long at command +-1.
        const QPointF tip = chart.at(angle[i] + command[i] * cell * 0.9, target[i]);
        if (std::abs(tip.x() - origin.x()) < 0.5) {
            p.setPen(Qt::NoPen);
            p.setBrush(Qt::black);
            p.drawEllipse(origin, 1.2, 1.2);
            continue;
        }
        p.setPen(QPen(isDefault[i] != 0 ? QColor(200, 60, 60) : Qt::black, 1.1));
        p.drawLine(origin, tip);
        const double dir = tip.x() > origin.x() ? 1 : -1;
        QPolygonF head;
        head << tip << tip + QPointF(-4 * dir, -2.5) << tip + QPointF(-4 * dir, 2.5);
        p.setBrush(p.pen().color());
        p.drawPolygon(head);
    }
    p.setPen(QPen(QColor(180, 180, 180), 1, Qt::DashLine));
    p.drawLine(chart.at(0, 0), chart.at(360, 360));
    chart.axes(title, QStringLiteral("current angle (degrees)"), QStringLiteral("target angle (degrees)"), 60, 60);
    svg.finish();
}

void likelihoodPlot(const QString& out, const QStringList& inputs, const QString& title, double perPoint) {
    struct Curve {
        QString name;
        std::vector<double> ll;
    };
    std::vector<Curve> curves;
    for (const QString& input : inputs) {
        const int colon = input.lastIndexOf(QLatin1Char(':'));
        const QString path = colon > 1 ? input.left(colon) : input;
        const QStringList only = colon > 1 ? input.mid(colon + 1).split(QLatin1Char(',')) : QStringList();
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) throw Failure{path.toStdString() + ": cannot open"};
        const QJsonArray experiments = QJsonDocument::fromJson(file.readAll()).object().value("experiments").toArray();
        for (const QJsonValue& e : experiments) {
            const QString name = e.toObject().value("name").toString();
            if (!only.isEmpty() && !only.contains(name)) continue;
            Curve c{name, {}};
            for (const QJsonValue& v : e.toObject().value("metrics").toObject().value("log_likelihood_per_round").toArray())
                c.ll.push_back(v.toDouble() / perPoint);
            if (!c.ll.empty()) curves.push_back(c);
        }
    }
    if (curves.empty()) throw Failure{"no experiment with log_likelihood_per_round"};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t rounds = 0;
    for (const Curve& c : curves) {
        rounds = std::max(rounds, c.ll.size());
        // Skip the first rounds for the range: they start far below.
        for (std::size_t i = std::min<std::size_t>(2, c.ll.size() - 1); i < c.ll.size(); ++i) {
            lo = std::min(lo, c.ll[i]);
            hi = std::max(hi, c.ll[i]);
        }
    }
    const double pad = (hi - lo) * 0.08 + 1e-9;
    const QSize size(760, 420);
    Svg svg(out, size, title);
    Chart chart(svg.painter, size, 1, static_cast<double>(rounds), lo - pad, hi + pad);
    const QPen pens[] = {QPen(Qt::black, 1.6, Qt::DashLine), QPen(QColor(140, 140, 140), 1.6),
                         QPen(QColor(30, 90, 200), 1.6, Qt::DashLine), QPen(QColor(200, 80, 30), 1.6)};
    std::vector<std::pair<QString, QPen>> entries;
    svg.painter.setClipRect(chart.area());
    for (std::size_t k = 0; k < curves.size(); ++k) {
        QPainterPath path;
        for (std::size_t i = 0; i < curves[k].ll.size(); ++i) {
            const QPointF q = chart.at(static_cast<double>(i + 1), curves[k].ll[i]);
            if (i == 0) path.moveTo(q);
            else path.lineTo(q);
        }
        const QPen pen = pens[k % 4];
        svg.painter.setPen(pen);
        svg.painter.setBrush(Qt::NoBrush);
        svg.painter.drawPath(path);
        entries.emplace_back(curves[k].name, pen);
    }
    svg.painter.setClipping(false);
    chart.axes(title, QStringLiteral("EM round"),
               perPoint == 1 ? QStringLiteral("log-likelihood of the training data")
                             : QStringLiteral("average log-likelihood per data point"));
    chart.legend(entries, true);  // the curves rise to the top
    svg.finish();
}

void penaltyPlot(const QString& in, const QString& out, const QString& experiment, bool median,
                 const QString& title) {
    const QString key = median ? QStringLiteral("penalty_curves_median") : QStringLiteral("penalty_curves");
    QFile file(in);
    if (!file.open(QIODevice::ReadOnly)) throw Failure{in.toStdString() + ": cannot open"};
    QJsonObject curves;
    for (const QJsonValue& e : QJsonDocument::fromJson(file.readAll()).object().value("experiments").toArray())
        if (experiment.isEmpty() || e.toObject().value("name").toString() == experiment) {
            curves = e.toObject().value("metrics").toObject().value(key).toObject();
            if (!curves.isEmpty()) break;
        }
    if (curves.isEmpty()) throw Failure{in.toStdString() + ": no experiment with " + key.toStdString()};
    std::vector<double> steps;
    for (const QJsonValue& v : curves.value("steps").toArray()) steps.push_back(v.toDouble());
    if (steps.empty()) throw Failure{in.toStdString() + ": the penalty curves have no steps"};
    const char* groups[] = {"1", "2", "3-4", "5-8", "9-12", "13-16", "17+"};
    // Penalties are >= 1; the axis shows log10 of them, capped at 10^4.
    constexpr double cap = 4.0;
    double top = 0.1;
    std::vector<std::pair<QString, std::vector<double>>> series;
    for (const char* g : groups) {
        const QJsonArray values = curves.value(QLatin1String(g)).toArray();
        if (values.isEmpty()) continue;
        std::vector<double> y;
        for (const QJsonValue& v : values) {
            const double x = v.isNull() ? std::nan("") : std::min(cap, std::log10(std::max(1.0, v.toDouble())));
            y.push_back(x);
            if (std::isfinite(x)) top = std::max(top, x);
        }
        series.emplace_back(QString::fromLatin1(g), y);
    }
    const QSize size(760, 440);
    Svg svg(out, size, title);
    Chart chart(svg.painter, size, 0, steps.back(), 0, top * 1.05);
    const QColor colours[] = {QColor(0, 0, 0), QColor(200, 60, 30), QColor(30, 110, 200), QColor(40, 150, 60),
                              QColor(150, 60, 170), QColor(120, 120, 120), QColor(200, 150, 0)};
    std::vector<std::pair<QString, QPen>> entries;
    svg.painter.setClipRect(chart.area());
    for (std::size_t k = 0; k < series.size(); ++k) {
        QPainterPath path;
        bool drawing = false;
        for (std::size_t i = 0; i < series[k].second.size() && i < steps.size(); ++i) {
            const double y = series[k].second[i];
            if (!std::isfinite(y)) {
                drawing = false;
                continue;
            }
            const QPointF q = chart.at(steps[i], y);
            if (!drawing) path.moveTo(q);
            else path.lineTo(q);
            drawing = true;
        }
        const QPen pen(colours[k % 7], 1.6);
        svg.painter.setPen(pen);
        svg.painter.setBrush(Qt::NoBrush);
        svg.painter.drawPath(path);
        entries.emplace_back(QStringLiteral("goal distance ") + series[k].first, pen);
    }
    svg.painter.setClipping(false);
    chart.axes(title, QStringLiteral("training steps"), QStringLiteral("path penalty (log scale)"), 0,
               top > 1.5 ? 0.5 : 0.1, [](double y) { return QString::number(std::pow(10.0, y), 'g', 3); });
    chart.legend(entries);
    svg.finish();
}

void reachPlot(const QString& in, const QString& compare, const QString& out, double from, double to,
               const QString& title) {
    struct Trace {
        std::vector<double> seconds, target, distance;
    };
    auto load = [](const QString& path) {
        const Table t = readCsv(path);
        Trace trace{column(t, "seconds", path), column(t, "target", path), column(t, "distance_mm", path)};
        if (trace.seconds.empty()) throw Failure{path.toStdString() + ": no rows"};
        return trace;
    };
    const Trace main = load(in);
    const bool second = !compare.isEmpty();
    const Trace other = second ? load(compare) : Trace();
    if (to <= from) to = main.seconds.back();
    double top = 1;
    for (const Trace* t : {&main, &other})
        for (std::size_t i = 0; i < t->seconds.size(); ++i)
            if (t->seconds[i] >= from && t->seconds[i] <= to) top = std::max(top, t->distance[i]);
    top = std::ceil(top / 100) * 100;
    const QSize size(900, 360);
    Svg svg(out, size, title);
    Chart chart(svg.painter, size, from, to, 0, top);
    svg.painter.setClipRect(chart.area());
    const QPen targetPen(QColor(200, 200, 255), 1);
    svg.painter.setPen(targetPen);
    for (std::size_t i = 1; i < main.seconds.size(); ++i)
        if (main.target[i] != main.target[i - 1] && main.seconds[i] >= from && main.seconds[i] <= to)
            svg.painter.drawLine(chart.at(main.seconds[i], 0), chart.at(main.seconds[i], top));
    auto curve = [&](const Trace& t, const QPen& pen) {
        QPainterPath path;
        bool started = false;
        for (std::size_t i = 0; i < t.seconds.size(); ++i) {
            if (t.seconds[i] < from || t.seconds[i] > to) continue;
            // A new target starts a new line (the distance jumps).
            const bool jump = i > 0 && t.target[i] != t.target[i - 1];
            if (!started || jump) path.moveTo(chart.at(t.seconds[i], t.distance[i]));
            else path.lineTo(chart.at(t.seconds[i], t.distance[i]));
            started = true;
        }
        svg.painter.setPen(pen);
        svg.painter.setBrush(Qt::NoBrush);
        svg.painter.drawPath(path);
    };
    const QPen otherPen(QColor(150, 150, 150), 1.2), mainPen(Qt::black, 1.4);
    if (second) curve(other, otherPen);
    curve(main, mainPen);
    svg.painter.setClipping(false);
    chart.axes(title, QStringLiteral("time (s)"), QStringLiteral("distance of the tip to the target (mm)"));
    std::vector<std::pair<QString, QPen>> entries = {{QStringLiteral("factor-graph controller"), mainPen}};
    if (second) entries.emplace_back(QStringLiteral("KDL baseline"), otherPen);
    entries.emplace_back(QStringLiteral("new target"), targetPen);
    chart.legend(entries);
    svg.finish();
}

void toPng(const QString& in, const QString& out) {
    QSvgRenderer renderer(in);
    if (!renderer.isValid()) throw Failure{in.toStdString() + ": not a readable SVG"};
    QImage image(renderer.defaultSize(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    renderer.render(&p);
    p.end();
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) throw Failure{out.toStdString() + ": cannot encode the image as PNG"};
    try {
        writeFileAtomically(out.toStdString(), std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
    } catch (const FWError& e) {
        throw Failure{e.what()};
    }
}

const char usage[] =
    "usage: fgc-plot deviation SERIES.csv OUT.svg [--from S] [--to S] [--title T]\n"
    "       fgc-plot field FIELD.csv OUT.svg [--title T]\n"
    "       fgc-plot likelihood OUT.svg RESULTS.json[:NAME,...]... [--title T] [--per-point N]\n"
    "       fgc-plot penalties RESULTS.json OUT.svg [--experiment NAME] [--median] [--title T]\n"
    "       fgc-plot reach TRACE.csv OUT.svg [--compare TRACE2.csv] [--from S] [--to S] [--title T]\n"
    "       fgc-plot png IN.svg OUT.png\n";

}  // namespace

int main(int argc, char** argv) {
    // It only draws into files: no display needed (a shell over ssh has none).
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    QString title, experiment, compare;
    bool median = false;
    double from = 0, to = 60, perPoint = 1;
    QStringList positional;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if ((a == "--title" || a == "--from" || a == "--to" || a == "--per-point" || a == "--experiment" ||
             a == "--compare") &&
            i + 1 < args.size()) {
            const QString v = args[++i];
            if (a == "--title") title = v;
            else if (a == "--experiment") experiment = v;
            else if (a == "--compare") compare = v;
            else if (a == "--from") from = v.toDouble();
            else if (a == "--to") to = v.toDouble();
            else perPoint = std::max(1e-12, v.toDouble());
        } else if (a == "--median") {
            median = true;
        } else {
            positional << a;
        }
    }
    try {
        if (positional.size() == 3 && positional[0] == "deviation")
            deviationPlot(positional[1], positional[2], from, to, title);
        else if (positional.size() == 3 && positional[0] == "field")
            fieldPlot(positional[1], positional[2], title);
        else if (positional.size() == 3 && positional[0] == "reach")
            reachPlot(positional[1], compare, positional[2], from, to, title);
        else if (positional.size() == 3 && positional[0] == "png")
            toPng(positional[1], positional[2]);
        else if (positional.size() == 3 && positional[0] == "penalties")
            penaltyPlot(positional[1], positional[2], experiment, median, title);
        else if (positional.size() >= 3 && positional[0] == "likelihood")
            likelihoodPlot(positional[1], positional.mid(2), title, perPoint);
        else {
            std::cerr << usage;
            return 2;
        }
    } catch (const Failure& f) {
        std::cerr << "fgc-plot: " << f.message << "\n";
        return 1;
    }
    return 0;
}
