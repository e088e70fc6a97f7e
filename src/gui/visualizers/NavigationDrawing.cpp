#include "gui/visualizers/NavigationDrawing.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }

QColor greyOf(double shade) {
    const int v = static_cast<int>(std::lround(255.0 * (1.0 - std::clamp(shade, 0.0, 1.0))));
    return QColor(v, v, v);
}
}  // namespace

NavigationLayout NavigationLayout::layered(const NavigationGraph& graph) {
    NavigationLayout out;
    const int n = graph.positions;
    out.positions = n;
    out.layerOf.assign(sz(n), -1);
    out.placeInLayer.assign(sz(n), 0.5);
    out.selfEdges.assign(sz(n), 0);
    if (n <= 0) return out;

    // Undirected neighbours, sorted: the picture ignores edge directions.
    std::vector<std::set<int>> neighbours(sz(n));
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < graph.actions; ++k) {
            const int j = graph.nextOf(i, k);
            if (j == i) {
                ++out.selfEdges[sz(i)];
            } else if (j >= 0 && j < n) {
                neighbours[sz(i)].insert(j);
                neighbours[sz(j)].insert(i);
            }
        }
    for (int i = 0; i < n; ++i)
        for (int j : neighbours[sz(i)])
            if (i < j) out.edges.emplace_back(i, j);

    // Layers by breadth-first distance from position 0; anything unreached
    // (a table that is not connected) goes into one more layer at the end.
    std::vector<std::vector<int>> layers;
    std::vector<int> queue{0};
    out.layerOf[0] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int i = queue[head];
        const int d = out.layerOf[sz(i)];
        if (static_cast<int>(layers.size()) <= d) layers.resize(sz(d + 1));
        layers[sz(d)].push_back(i);
        for (int j : neighbours[sz(i)])
            if (out.layerOf[sz(j)] < 0) {
                out.layerOf[sz(j)] = d + 1;
                queue.push_back(j);
            }
    }
    std::vector<int> unreached;
    for (int i = 0; i < n; ++i)
        if (out.layerOf[sz(i)] < 0) unreached.push_back(i);
    if (!unreached.empty()) {
        for (int i : unreached) out.layerOf[sz(i)] = static_cast<int>(layers.size());
        layers.push_back(unreached);
    }

    // Order within the layers: barycentres of the neighbours in the layer
    // before (down sweeps) and after (up sweeps), ties by number.
    std::vector<double> order(sz(n), 0);
    auto numberLayer = [&](const std::vector<int>& layer) {
        for (std::size_t r = 0; r < layer.size(); ++r) order[sz(layer[r])] = static_cast<double>(r);
    };
    for (auto& layer : layers) {
        std::sort(layer.begin(), layer.end());
        numberLayer(layer);
    }
    auto sweep = [&](std::size_t l, std::size_t towards) {
        std::vector<int>& layer = layers[l];
        std::vector<std::pair<double, int>> keyed;
        for (int i : layer) {
            double sum = 0;
            int count = 0;
            for (int j : neighbours[sz(i)])
                if (out.layerOf[sz(j)] == static_cast<int>(towards)) {
                    sum += order[sz(j)];
                    ++count;
                }
            keyed.emplace_back(count > 0 ? sum / count : order[sz(i)], i);
        }
        std::sort(keyed.begin(), keyed.end());
        for (std::size_t r = 0; r < keyed.size(); ++r) layer[r] = keyed[r].second;
        numberLayer(layer);
    };
    for (int pass = 0; pass < 4; ++pass) {
        for (std::size_t l = 1; l < layers.size(); ++l) sweep(l, l - 1);
        for (std::size_t l = layers.size(); l-- > 1;) sweep(l - 1, l);
    }

    out.layerCount = static_cast<int>(layers.size());
    for (const auto& layer : layers) {
        out.widestLayer = std::max(out.widestLayer, static_cast<int>(layer.size()));
        for (std::size_t r = 0; r < layer.size(); ++r)
            out.placeInLayer[sz(layer[r])] = (static_cast<double>(r) + 0.5) / static_cast<double>(layer.size());
    }
    return out;
}

QPointF NavigationLayout::place(int position, const QRectF& area) const {
    const double along = layerCount > 1 ? static_cast<double>(layerOf[sz(position)]) / (layerCount - 1) : 0.5;
    const double across = placeInLayer[sz(position)];
    const double r = nodeRadius(area) * 1.6;
    const QRectF inner = area.adjusted(r, r, -r, -r);
    if (area.width() >= area.height())
        return QPointF(inner.left() + along * inner.width(), inner.top() + across * inner.height());
    return QPointF(inner.left() + across * inner.width(), inner.top() + along * inner.height());
}

double NavigationLayout::nodeRadius(const QRectF& area) const {
    const double longer = std::max(area.width(), area.height());
    const double shorter = std::min(area.width(), area.height());
    const double alongGap = longer / std::max(2, layerCount + 1);
    const double acrossGap = shorter / std::max(1, widestLayer + 1);
    return std::clamp(0.3 * std::min(alongGap, acrossGap), 1.5, 14.0);
}

MazeGeometry::MazeGeometry(const Maze& maze, const QRectF& area) : width(maze.width), height(maze.height) {
    if (width <= 0 || height <= 0) return;
    side = std::max(1.0, std::min(area.width() / width, area.height() / height));
    origin = QPointF(area.left() + (area.width() - side * width) / 2.0, area.top() + (area.height() - side * height) / 2.0);
}

QRectF MazeGeometry::cell(int position) const {
    const int x = position % width, y = position / width;
    return QRectF(origin.x() + x * side, origin.y() + y * side, side, side);
}

QPointF MazeGeometry::centre(int position) const { return cell(position).center(); }

QPointF MazeGeometry::wallCentre(int position, int neighbour) const {
    return (centre(position) + centre(neighbour)) / 2.0;
}

bool MazeGeometry::sideAt(const QPointF& point, int& position, int& neighbour) const {
    if (width <= 0 || side <= 0) return false;
    const double fx = (point.x() - origin.x()) / side, fy = (point.y() - origin.y()) / side;
    const int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
    if (x < 0 || y < 0 || x >= width || y >= height) return false;
    const double dx = fx - x, dy = fy - y;
    // The nearest of the cell's four sides.
    struct Side {
        double distance;
        int nx, ny;
    };
    const Side sides[] = {{dy, x, y - 1}, {1 - dy, x, y + 1}, {dx, x - 1, y}, {1 - dx, x + 1, y}};
    const Side* best = &sides[0];
    for (const Side& s : sides)
        if (s.distance < best->distance) best = &s;
    if (best->distance > 0.25) return false;
    if (best->nx < 0 || best->ny < 0 || best->nx >= width || best->ny >= height) return false;
    position = y * width + x;
    neighbour = best->ny * width + best->nx;
    return true;
}

void drawMaze(QPainter& painter, const Maze& maze, const MazeGeometry& g, const std::vector<double>* shade,
              double wallWidth) {
    if (maze.width <= 0 || maze.height <= 0) return;
    for (int p = 0; p < maze.cellCount(); ++p)
        painter.fillRect(g.cell(p), shade && sz(p) < shade->size() ? greyOf((*shade)[sz(p)]) : QColor(Qt::white));
    QPen pen(QColor(0x20, 0x20, 0x20), wallWidth, Qt::SolidLine, Qt::SquareCap);
    painter.setPen(pen);
    for (int y = 0; y < maze.height; ++y)
        for (int x = 0; x < maze.width; ++x) {
            const int p = maze.positionOf(x, y);
            const QRectF c = g.cell(p);
            if (maze.wallRight[sz(p)]) painter.drawLine(c.topRight(), c.bottomRight());
            if (maze.wallBelow[sz(p)]) painter.drawLine(c.bottomLeft(), c.bottomRight());
        }
    painter.drawLine(QPointF(g.origin.x(), g.origin.y()), QPointF(g.origin.x() + g.side * g.width, g.origin.y()));
    painter.drawLine(QPointF(g.origin.x(), g.origin.y()), QPointF(g.origin.x(), g.origin.y() + g.side * g.height));
}

void drawGraph(QPainter& painter, const NavigationLayout& layout, const QRectF& area, const std::vector<double>* shade,
               bool labels) {
    const double r = layout.nodeRadius(area);
    painter.setPen(QPen(QColor(0x90, 0x90, 0x90), std::max(0.6, r / 7.0)));
    painter.setBrush(Qt::NoBrush);
    for (const auto& e : layout.edges) painter.drawLine(layout.place(e.first, area), layout.place(e.second, area));
    // Self-edges: a loop above the node.
    for (int i = 0; i < layout.positions; ++i) {
        const int loops = layout.selfEdges[sz(i)];
        if (loops == 0) continue;
        const QPointF c = layout.place(i, area);
        const QRectF loop(c.x() - 0.55 * r, c.y() - 1.9 * r, 1.1 * r, 1.3 * r);
        painter.drawEllipse(loop);
        if (loops > 1 && labels) {
            QFont f = painter.font();
            f.setPointSizeF(std::max(5.0, 0.75 * r));
            painter.save();
            painter.setFont(f);
            painter.drawText(QRectF(loop.right(), loop.top() - r, 2 * r, 1.4 * r), Qt::AlignLeft | Qt::AlignVCenter,
                             QString::number(loops));
            painter.restore();
        }
    }
    for (int i = 0; i < layout.positions; ++i) {
        const QPointF c = layout.place(i, area);
        const double s = shade && sz(i) < shade->size() ? (*shade)[sz(i)] : 0.0;
        painter.setPen(QPen(QColor(0x30, 0x30, 0x30), std::max(0.5, r / 10.0)));
        painter.setBrush(shade ? greyOf(s) : QColor(0xe8, 0xf0, 0xfb));
        painter.drawEllipse(c, r, r);
        if (labels && r >= 6) {
            QFont f = painter.font();
            f.setPointSizeF(std::max(5.0, 0.8 * r));
            painter.save();
            painter.setFont(f);
            painter.setPen(shade && s > 0.55 ? Qt::white : Qt::black);
            painter.drawText(QRectF(c.x() - 2 * r, c.y() - r, 4 * r, 2 * r), Qt::AlignCenter, QString::number(i));
            painter.restore();
        }
    }
}
