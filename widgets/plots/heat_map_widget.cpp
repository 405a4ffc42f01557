#include "widgets/plots/heat_map_widget.h"

#include "widgets/plots/plot_ticks.h"
#include "widgets/results/result_text.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

namespace dexplan::ui {

/// The drawing area of a HeatMapWidget: paints the map and answers hover and clicks.
class HeatMapCanvas : public QWidget {
public:
    explicit HeatMapCanvas(HeatMapWidget* owner)
        : QWidget(owner)
        , m_owner(owner)
    {
        setObjectName(QStringLiteral("heatMapCanvas"));
        setMouseTracking(true);
        setMinimumSize(240, 200);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter painter(this);
        m_owner->paintMap(painter, size(), false);
    }
    void mousePressEvent(QMouseEvent* event) override
    {
        if (event->button() != Qt::LeftButton)
            return;
        const int pose = m_owner->poseAt(event->position(), size());
        if (pose >= 0)
            emit m_owner->poseClicked(pose);
    }
    bool event(QEvent* event) override
    {
        if (event->type() == QEvent::ToolTip) {
            auto* help = static_cast<QHelpEvent*>(event);
            const QString text = m_owner->tooltipAt(help->pos(), size());
            if (text.isEmpty())
                QToolTip::hideText();
            else
                QToolTip::showText(help->globalPos(), text, this);
            return true;
        }
        return QWidget::event(event);
    }

private:
    HeatMapWidget* m_owner;
};

namespace {

constexpr double kPositionQuantum = 1e-7; // m: positions closer than this are one grid value
constexpr double kAngleQuantum = 1e-6;    // rad
constexpr double kInf = std::numeric_limits<double>::infinity();

const QColor kNoValidFill(208, 208, 208);
const QColor kNoValidHatch(128, 128, 128);

QString axisName(int axis)
{
    switch (axis) {
    case 0: return QStringLiteral("x");
    case 1: return QStringLiteral("y");
    default: return QStringLiteral("z");
    }
}

/// Cell boundaries around sorted centres: midpoints inside, half the neighbouring gap outside.
std::vector<double> boundaries(const std::vector<double>& centres, double fallbackGap)
{
    std::vector<double> b;
    const std::size_t n = centres.size();
    if (n == 0)
        return {0.0, 1.0};
    const double firstGap = n > 1 ? centres[1] - centres[0] : fallbackGap;
    const double lastGap = n > 1 ? centres[n - 1] - centres[n - 2] : fallbackGap;
    b.push_back(centres[0] - firstGap / 2);
    for (std::size_t i = 1; i < n; ++i)
        b.push_back((centres[i - 1] + centres[i]) / 2);
    b.push_back(centres[n - 1] + lastGap / 2);
    return b;
}

double smallestGap(const std::vector<double>& c)
{
    double gap = kInf;
    for (std::size_t i = 1; i < c.size(); ++i)
        gap = std::min(gap, c[i] - c[i - 1]);
    return gap;
}

} // namespace

HeatMapWidget::HeatMapWidget(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* controls = new QHBoxLayout;
    m_axesLabel = new QLabel(tr("Axes:"), this);
    m_axesBox = new QComboBox(this);
    m_axesBox->addItem(tr("x–y"), QVariant::fromValue(QPoint(0, 1)));
    m_axesBox->addItem(tr("x–z"), QVariant::fromValue(QPoint(0, 2)));
    m_axesBox->addItem(tr("y–z"), QVariant::fromValue(QPoint(1, 2)));
    m_axesBox->setToolTip(tr("The two axes of the hand frame H shown"));
    m_sliceLabel = new QLabel(tr("Slice:"), this);
    m_sliceBox = new QComboBox(this);
    m_sliceBox->setToolTip(tr("The value of the third axis shown"));
    m_orientationLabel = new QLabel(tr("Orientation:"), this);
    m_orientationBox = new QComboBox(this);
    m_orientationBox->setToolTip(tr("One sampled orientation, or the best P over all of them"));
    m_orientationBox->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    controls->addWidget(m_axesLabel);
    controls->addWidget(m_axesBox);
    controls->addWidget(m_sliceLabel);
    controls->addWidget(m_sliceBox);
    controls->addWidget(m_orientationLabel);
    controls->addWidget(m_orientationBox);
    controls->addStretch(1);
    layout->addLayout(controls);
    m_canvas = new HeatMapCanvas(this);
    layout->addWidget(m_canvas, 1);

    connect(m_axesBox, &QComboBox::activated, this, [this](int index) {
        const QPoint axes = m_axesBox->itemData(index).toPoint();
        setAxes(axes.x(), axes.y());
    });
    connect(m_sliceBox, &QComboBox::activated, this, [this](int index) { setSlice(index); });
    connect(m_orientationBox, &QComboBox::activated, this,
            [this](int index) { setOrientation(m_orientationBox->itemData(index).toInt()); });
    refillControls();
}

HeatMapWidget::~HeatMapWidget() = default;

void HeatMapWidget::setResult(std::shared_ptr<const PlanResult> result)
{
    m_result = std::move(result);
    m_selectedPose = -1;
    m_orientation = -1;
    if (m_result && m_result->planar)
        m_axes = {0, 1};
    rebuildCoordinates();
    m_slice = 0;
    // Start on the slice that holds the optimum, so that it is in view.
    if (m_result && m_result->bestPose >= 0 && m_result->bestPose < int(m_poseCoord.size()))
        m_slice = m_poseCoord[std::size_t(m_result->bestPose)][std::size_t(thirdAxis())];
    rebuildView();
    refillControls();
}

void HeatMapWidget::setAxes(int horizontal, int vertical)
{
    if (horizontal == vertical || horizontal < 0 || horizontal > 2 || vertical < 0 || vertical > 2)
        return;
    m_axes = {horizontal, vertical};
    m_slice = 0;
    if (m_result && m_result->bestPose >= 0 && m_result->bestPose < int(m_poseCoord.size()))
        m_slice = m_poseCoord[std::size_t(m_result->bestPose)][std::size_t(thirdAxis())];
    rebuildView();
    refillControls();
}

int HeatMapWidget::sliceCount() const
{
    return int(m_coords[std::size_t(thirdAxis())].size());
}

void HeatMapWidget::setSlice(int slice)
{
    if (slice < 0 || slice >= std::max(1, sliceCount()))
        return;
    m_slice = slice;
    rebuildView();
    refillControls();
}

void HeatMapWidget::setOrientation(int orientation)
{
    if (orientation < -1 || orientation >= orientationCount())
        return;
    m_orientation = orientation;
    rebuildView();
    refillControls();
}

void HeatMapWidget::setSelectedPose(int pose)
{
    m_selectedPose = pose;
    m_canvas->update();
}

void HeatMapWidget::rebuildCoordinates()
{
    for (auto& c : m_coords)
        c.clear();
    m_poseCoord.clear();
    m_orientations.clear();
    m_poseOrientation.clear();
    m_min = m_max = 0.0;
    if (!m_result)
        return;
    const auto& poses = m_result->poses;
    std::array<std::map<long long, int>, 3> keys;
    for (int a = 0; a < 3; ++a) {
        for (const StartPoseResult& p : poses)
            keys[std::size_t(a)].emplace(std::llround(p.position[a] / kPositionQuantum), 0);
        int i = 0;
        for (auto& [key, index] : keys[std::size_t(a)]) {
            index = i++;
            m_coords[std::size_t(a)].push_back(double(key) * kPositionQuantum);
        }
    }
    using Key = std::tuple<long long, long long, long long>;
    std::map<Key, int> orientationKeys;
    auto orientationKey = [](const Vec3& rpy) {
        return Key{std::llround(rpy.x() / kAngleQuantum), std::llround(rpy.y() / kAngleQuantum),
                   std::llround(rpy.z() / kAngleQuantum)};
    };
    for (const StartPoseResult& p : poses)
        orientationKeys.emplace(orientationKey(p.rpy), 0);
    int o = 0;
    for (auto& [key, index] : orientationKeys) {
        index = o++;
        m_orientations.emplace_back(double(std::get<0>(key)) * kAngleQuantum, double(std::get<1>(key)) * kAngleQuantum,
                                    double(std::get<2>(key)) * kAngleQuantum);
    }
    bool any = false;
    for (const StartPoseResult& p : poses) {
        std::array<int, 3> c{};
        for (int a = 0; a < 3; ++a)
            c[std::size_t(a)] = keys[std::size_t(a)].at(std::llround(p.position[a] / kPositionQuantum));
        m_poseCoord.push_back(c);
        m_poseOrientation.push_back(orientationKeys.at(orientationKey(p.rpy)));
        if (std::isfinite(p.bestPenalty)) {
            m_min = any ? std::min(m_min, p.bestPenalty) : p.bestPenalty;
            m_max = any ? std::max(m_max, p.bestPenalty) : p.bestPenalty;
            any = true;
        }
    }
}

void HeatMapWidget::rebuildView()
{
    m_cells.clear();
    m_bestCell = -1;
    if (!m_result)
        return;
    const int h = m_axes[0], v = m_axes[1], t = thirdAxis();
    const int nx = int(m_coords[std::size_t(h)].size());
    const int ny = int(m_coords[std::size_t(v)].size());
    m_cells.assign(std::size_t(nx * ny), Cell{});
    for (int k = 0; k < int(m_result->poses.size()); ++k) {
        const auto& c = m_poseCoord[std::size_t(k)];
        if (c[std::size_t(t)] != m_slice)
            continue;
        if (m_orientation >= 0 && m_poseOrientation[std::size_t(k)] != m_orientation)
            continue;
        if (!m_result->poses[std::size_t(k)].evaluated)
            continue; // a stopped run: nothing is known there yet
        Cell& cell = m_cells[std::size_t(c[std::size_t(h)] * ny + c[std::size_t(v)])];
        const double p = m_result->poses[std::size_t(k)].bestPenalty;
        const double value = std::isfinite(p) ? p : kInf;
        if (cell.pose < 0 || value < cell.penalty) {
            cell.pose = k;
            cell.penalty = value;
        }
    }
    double best = kInf;
    for (int i = 0; i < int(m_cells.size()); ++i) {
        if (m_cells[std::size_t(i)].pose >= 0 && m_cells[std::size_t(i)].penalty < best) {
            best = m_cells[std::size_t(i)].penalty;
            m_bestCell = i;
        }
    }
    m_canvas->update();
}

void HeatMapWidget::refillControls()
{
    const bool planar = m_result && m_result->planar;
    m_axesBox->setCurrentIndex(m_axes[0] == 0 ? (m_axes[1] == 1 ? 0 : 1) : 2);
    m_axesBox->setVisible(!planar);
    m_axesLabel->setVisible(!planar);

    const int t = thirdAxis();
    m_sliceBox->clear();
    for (double c : m_coords[std::size_t(t)])
        m_sliceBox->addItem(tr("%1 = %2 m").arg(axisName(t), ResultText::metres(c)));
    m_sliceBox->setCurrentIndex(m_slice);
    const bool showSlice = !planar && sliceCount() > 1;
    m_sliceBox->setVisible(showSlice);
    m_sliceLabel->setVisible(showSlice);

    m_orientationBox->clear();
    m_orientationBox->addItem(tr("best over orientations"), -1);
    for (int o = 0; o < orientationCount(); ++o) {
        const Vec3& rpy = m_orientations[std::size_t(o)];
        if (planar)
            m_orientationBox->addItem(tr("θ = %1°").arg(ResultText::degreesFromRad(rpy.z())), o);
        else
            m_orientationBox->addItem(tr("roll %1°, pitch %2°, yaw %3°")
                                          .arg(ResultText::degreesFromRad(rpy.x()), ResultText::degreesFromRad(rpy.y()),
                                               ResultText::degreesFromRad(rpy.z())),
                                      o);
    }
    m_orientationBox->setCurrentIndex(m_orientation + 1);
    const bool showOrientation = orientationCount() > 1;
    m_orientationBox->setVisible(showOrientation);
    m_orientationLabel->setVisible(showOrientation);
}

QColor HeatMapWidget::colorAt(double t)
{
    // Viridis, run backwards: the best (lowest) P is the brightest.
    static const std::array<QColor, 9> stops = {
        QColor(253, 231, 37), QColor(170, 220, 50), QColor(92, 200, 99),  QColor(39, 173, 129), QColor(33, 144, 141),
        QColor(44, 113, 142), QColor(59, 81, 139),  QColor(71, 44, 122),  QColor(68, 1, 84)};
    t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0);
    const double x = t * double(stops.size() - 1);
    const int i = std::min(int(x), int(stops.size()) - 2);
    const double f = x - i;
    const QColor& a = stops[std::size_t(i)];
    const QColor& b = stops[std::size_t(i + 1)];
    return QColor(int(std::lround(a.red() + f * (b.red() - a.red()))),
                  int(std::lround(a.green() + f * (b.green() - a.green()))),
                  int(std::lround(a.blue() + f * (b.blue() - a.blue()))));
}

QColor HeatMapWidget::colorForPenalty(double p) const
{
    if (m_max <= m_min)
        return colorAt(0.0);
    return colorAt((p - m_min) / (m_max - m_min));
}

HeatMapWidget::Layout HeatMapWidget::layoutFor(const QSize& size) const
{
    Layout l;
    const QFontMetricsF fm(font());
    const double line = fm.height();
    const double left = fm.horizontalAdvance(QStringLiteral("−0.000")) + line + 16;
    // Room for the colour bar with its labels and title, and for the legend beneath it.
    const double right = std::max(24 + 18 + 6 + fm.horizontalAdvance(QStringLiteral("00.000")) + line + 8,
                                  24 + line + 4 + fm.horizontalAdvance(tr("no valid grasp")) + 8);
    const double top = 2 * line + 14;
    const double bottom = 2 * line + 16;
    const QRectF area(left, top, std::max(10.0, size.width() - left - right), std::max(10.0, size.height() - top - bottom));

    const int h = m_axes[0], v = m_axes[1];
    const auto& cx = m_coords[std::size_t(h)];
    const auto& cy = m_coords[std::size_t(v)];
    double gx = smallestGap(cx), gy = smallestGap(cy);
    if (!std::isfinite(gx))
        gx = std::isfinite(gy) ? gy : 0.01;
    if (!std::isfinite(gy))
        gy = gx;
    const auto bx = boundaries(cx, gx);
    const auto by = boundaries(cy, gy);
    l.x0 = bx.front();
    l.x1 = bx.back();
    l.y0 = by.front();
    l.y1 = by.back();
    // Equal scale on both axes (metres are metres), unless that would leave a sliver.
    const double ex = l.x1 - l.x0, ey = l.y1 - l.y0;
    double w = area.width(), hgt = area.height();
    const double scale = std::min(area.width() / ex, area.height() / ey);
    if (ex * scale > 0.25 * area.width() && ey * scale > 0.25 * area.height()) {
        w = ex * scale;
        hgt = ey * scale;
    }
    // Centre the whole group (tick labels, plot, colour bar) across the width.
    const double groupLeft = (size.width() - (left + w + right)) / 2;
    l.plot = QRectF(std::max(0.0, groupLeft) + left, area.top() + (area.height() - hgt) / 2, w, hgt);
    const double barTop = std::min(l.plot.top(), area.center().y() - 60);
    const double barBottom = std::max(l.plot.bottom(), area.center().y() + 60);
    l.bar = QRectF(l.plot.right() + 24, barTop, 18, barBottom - barTop);
    return l;
}

QRectF HeatMapWidget::cellRect(int i, int j, const Layout& l) const
{
    const auto& cx = m_coords[std::size_t(m_axes[0])];
    const auto& cy = m_coords[std::size_t(m_axes[1])];
    auto toX = [&](double m) { return l.plot.left() + (m - l.x0) / (l.x1 - l.x0) * l.plot.width(); };
    auto toY = [&](double m) { return l.plot.bottom() - (m - l.y0) / (l.y1 - l.y0) * l.plot.height(); };
    double gx = smallestGap(cx), gy = smallestGap(cy);
    if (!std::isfinite(gx))
        gx = std::isfinite(gy) ? gy : 0.01;
    if (!std::isfinite(gy))
        gy = gx;
    const auto bx = boundaries(cx, gx);
    const auto by = boundaries(cy, gy);
    const double left = std::round(toX(bx[std::size_t(i)]));
    const double right = std::round(toX(bx[std::size_t(i + 1)]));
    const double topEdge = std::round(toY(by[std::size_t(j + 1)]));
    const double bottomEdge = std::round(toY(by[std::size_t(j)]));
    return QRectF(QPointF(left, topEdge), QPointF(right, bottomEdge));
}

QRectF HeatMapWidget::cellRectForPose(int pose, const QSize& size) const
{
    if (!m_result || pose < 0 || pose >= int(m_poseCoord.size()))
        return {};
    const auto& c = m_poseCoord[std::size_t(pose)];
    if (c[std::size_t(thirdAxis())] != m_slice)
        return {};
    if (m_orientation >= 0 && m_poseOrientation[std::size_t(pose)] != m_orientation)
        return {};
    return cellRect(c[std::size_t(m_axes[0])], c[std::size_t(m_axes[1])], layoutFor(size));
}

QRectF HeatMapWidget::colorBarRect(const QSize& size) const
{
    return layoutFor(size).bar;
}

int HeatMapWidget::poseAt(const QPointF& point, const QSize& size) const
{
    if (!m_result || m_cells.empty())
        return -1;
    const Layout l = layoutFor(size);
    if (!l.plot.contains(point))
        return -1;
    const int nx = int(m_coords[std::size_t(m_axes[0])].size());
    const int ny = int(m_coords[std::size_t(m_axes[1])].size());
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            if (cellRect(i, j, l).contains(point))
                return m_cells[std::size_t(i * ny + j)].pose;
        }
    }
    return -1;
}

QString HeatMapWidget::tooltipAt(const QPointF& point, const QSize& size) const
{
    const int pose = poseAt(point, size);
    if (pose < 0)
        return {};
    const StartPoseResult& p = m_result->poses[std::size_t(pose)];
    const int h = m_axes[0], v = m_axes[1];
    QString text = tr("%1 = %2 m, %3 = %4 m")
                       .arg(axisName(h), ResultText::metres(p.position[h]), axisName(v), ResultText::metres(p.position[v]));
    if (std::isfinite(p.bestPenalty)) {
        text += QLatin1Char('\n') + tr("P = %1").arg(ResultText::penalty(p.bestPenalty));
        if (p.bestCandidate >= 0 && p.bestCandidate < int(m_result->candidates.size()))
            text += QLatin1Char('\n')
                    + tr("grasp %1").arg(QString::fromStdString(m_result->candidates[std::size_t(p.bestCandidate)].name));
    } else {
        text += QLatin1Char('\n') + tr("no valid grasp (reached %1)").arg(ResultText::poseSetSymbol(p.set));
        if (p.rejection != Rejection::None)
            text += QLatin1Char('\n') + ResultText::rejection(p.rejection);
    }
    if (orientationCount() > 1) {
        text += QLatin1Char('\n')
                + tr("orientation: roll %1°, pitch %2°, yaw %3°")
                      .arg(ResultText::degreesFromRad(p.rpy.x()), ResultText::degreesFromRad(p.rpy.y()),
                           ResultText::degreesFromRad(p.rpy.z()));
    }
    text += QLatin1Char('\n') + tr("start pose #%1").arg(pose);
    return text;
}

void HeatMapWidget::paintMap(QPainter& painter, const QSize& size, bool forExport) const
{
    const QColor background = forExport ? QColor(Qt::white) : palette().color(QPalette::Base);
    const QColor ink = forExport ? QColor(Qt::black) : palette().color(QPalette::Text);
    painter.fillRect(QRect(QPoint(0, 0), size), background);
    painter.setFont(font());
    painter.setPen(ink);
    if (!m_result || m_result->poses.empty()) {
        painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, tr("No start poses to show"));
        return;
    }
    const Layout l = layoutFor(size);
    const QFontMetricsF fm(font());
    const int h = m_axes[0], v = m_axes[1], t = thirdAxis();
    const int nx = int(m_coords[std::size_t(h)].size());
    const int ny = int(m_coords[std::size_t(v)].size());

    // Title: what is shown, and where the optimum of the view is.
    QString title = tr("Best P per start position");
    QStringList where;
    if (!m_result->planar && sliceCount() > 1)
        where << tr("%1 = %2 m").arg(axisName(t), ResultText::metres(m_coords[std::size_t(t)][std::size_t(m_slice)]));
    if (orientationCount() > 1)
        where << (m_orientation < 0 ? tr("best over orientations") : m_orientationBox->itemText(m_orientation + 1));
    if (!where.isEmpty())
        title += QStringLiteral(" (") + where.join(QStringLiteral(", ")) + QLatin1Char(')');
    painter.drawText(QRectF(0, 4, size.width(), fm.height()), Qt::AlignHCenter,
                     fm.elidedText(title, Qt::ElideRight, size.width() - 8));
    QString subtitle;
    if (m_bestCell >= 0 && std::isfinite(m_cells[std::size_t(m_bestCell)].penalty)) {
        const StartPoseResult& best = m_result->poses[std::size_t(m_cells[std::size_t(m_bestCell)].pose)];
        subtitle = tr("○ lowest in view: P = %1 at %2 = %3 m, %4 = %5 m")
                       .arg(ResultText::penalty(best.bestPenalty), axisName(h), ResultText::metres(best.position[h]),
                            axisName(v), ResultText::metres(best.position[v]));
    } else {
        subtitle = tr("no valid grasp in view");
    }
    painter.drawText(QRectF(0, 4 + fm.height(), size.width(), fm.height()), Qt::AlignHCenter,
                     fm.elidedText(subtitle, Qt::ElideRight, size.width() - 8));

    // Cells.
    painter.setRenderHint(QPainter::Antialiasing, false);
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            const Cell& cell = m_cells[std::size_t(i * ny + j)];
            if (cell.pose < 0)
                continue;
            const QRectF r = cellRect(i, j, l);
            if (std::isfinite(cell.penalty)) {
                painter.fillRect(r, colorForPenalty(cell.penalty));
            } else {
                painter.fillRect(r, kNoValidFill);
                painter.fillRect(r, QBrush(kNoValidHatch, Qt::BDiagPattern));
            }
        }
    }
    painter.setPen(QPen(ink, 1));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(l.plot);

    // Axes: ticks in metres.
    auto toX = [&](double m) { return l.plot.left() + (m - l.x0) / (l.x1 - l.x0) * l.plot.width(); };
    auto toY = [&](double m) { return l.plot.bottom() - (m - l.y0) / (l.y1 - l.y0) * l.plot.height(); };
    const auto xt = niceTicks(l.x0, l.x1, std::max(2, int(l.plot.width() / 80)));
    const auto yt = niceTicks(l.y0, l.y1, std::max(2, int(l.plot.height() / 50)));
    const double xs = xt.size() > 1 ? xt[1] - xt[0] : 0.0;
    const double ys = yt.size() > 1 ? yt[1] - yt[0] : 0.0;
    for (double x : xt) {
        const double px = toX(x);
        painter.drawLine(QPointF(px, l.plot.bottom()), QPointF(px, l.plot.bottom() + 5));
        painter.drawText(QRectF(px - 40, l.plot.bottom() + 6, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                         tickLabel(x, xs));
    }
    double widestY = 0.0;
    for (double y : yt)
        widestY = std::max(widestY, fm.horizontalAdvance(tickLabel(y, ys)));
    for (double y : yt) {
        const double py = toY(y);
        painter.drawLine(QPointF(l.plot.left() - 5, py), QPointF(l.plot.left(), py));
        painter.drawText(QRectF(0, py - fm.height() / 2, l.plot.left() - 8, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                         tickLabel(y, ys));
    }
    painter.drawText(QRectF(l.plot.left(), l.plot.bottom() + 8 + fm.height(), l.plot.width(), fm.height()),
                     Qt::AlignHCenter, tr("%1 (m)").arg(axisName(h)));
    painter.save();
    painter.translate(std::max(fm.height() / 2, l.plot.left() - 8 - widestY - 6 - fm.height() / 2), l.plot.center().y());
    painter.rotate(-90);
    painter.drawText(QRectF(-l.plot.height() / 2, -fm.height() / 2, l.plot.height(), fm.height()), Qt::AlignCenter,
                     tr("%1 (m)").arg(axisName(v)));
    painter.restore();

    // The selected pose and the optimum of the view.
    painter.setRenderHint(QPainter::Antialiasing, true);
    if (m_selectedPose >= 0) {
        const QRectF r = cellRectForPose(m_selectedPose, size);
        if (!r.isEmpty()) {
            painter.setPen(QPen(QColor(Qt::white), 4));
            painter.drawRect(r.adjusted(2, 2, -2, -2));
            painter.setPen(QPen(QColor(220, 20, 60), 2));
            painter.drawRect(r.adjusted(2, 2, -2, -2));
        }
    }
    if (m_bestCell >= 0 && std::isfinite(m_cells[std::size_t(m_bestCell)].penalty)) {
        const QRectF r = cellRect(m_bestCell / ny, m_bestCell % ny, l);
        const double radius = std::clamp(0.3 * std::min(r.width(), r.height()), 3.0, 10.0);
        painter.setPen(QPen(QColor(Qt::white), 4));
        painter.drawEllipse(r.center(), radius, radius);
        painter.setPen(QPen(QColor(Qt::black), 2));
        painter.drawEllipse(r.center(), radius, radius);
    }
    painter.setRenderHint(QPainter::Antialiasing, false);

    // Colour bar: low (best) at the bottom, drawn line by line from the same colour map.
    const QRectF bar = l.bar;
    for (int y = int(bar.top()); y < int(bar.bottom()); ++y) {
        const double f = (bar.bottom() - 1 - y) / std::max(1.0, bar.height() - 1);
        painter.setPen(colorAt(f));
        painter.drawLine(QPointF(bar.left(), y), QPointF(bar.right() - 1, y));
    }
    painter.setPen(ink);
    painter.drawRect(bar.adjusted(-0.5, -0.5, -0.5, 0.5));
    double widestBar = 0.0;
    if (m_max > m_min) {
        const auto bt = niceTicks(m_min, m_max, std::max(2, int(bar.height() / 40)));
        const double bs = bt.size() > 1 ? bt[1] - bt[0] : 0.0;
        for (double value : bt)
            widestBar = std::max(widestBar, fm.horizontalAdvance(tickLabel(value, bs)));
        for (double value : bt) {
            const double py = bar.bottom() - (value - m_min) / (m_max - m_min) * bar.height();
            painter.drawLine(QPointF(bar.right(), py), QPointF(bar.right() + 4, py));
            painter.drawText(QRectF(bar.right() + 6, py - fm.height() / 2, 200, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                             tickLabel(value, bs));
        }
    } else if (m_max > 0.0 || m_min > 0.0) {
        painter.drawText(QRectF(bar.right() + 6, bar.bottom() - fm.height(), 200, fm.height()), Qt::AlignLeft,
                         ResultText::penalty(m_min));
        widestBar = fm.horizontalAdvance(ResultText::penalty(m_min));
    }
    painter.save();
    painter.translate(bar.right() + 6 + widestBar + 4 + fm.height() / 2, bar.center().y());
    painter.rotate(-90);
    painter.drawText(QRectF(-bar.height() / 2, -fm.height() / 2, bar.height(), fm.height()), Qt::AlignCenter,
                     tr("P (lower is better)"));
    painter.restore();

    // Legend for the hatched cells.
    const QRectF swatch(l.plot.right() + 24, std::max(l.plot.bottom(), l.bar.bottom()) + 10 + fm.height() * 0.1,
                        fm.height(), fm.height() * 0.8);
    painter.fillRect(swatch, kNoValidFill);
    painter.fillRect(swatch, QBrush(kNoValidHatch, Qt::BDiagPattern));
    painter.drawRect(swatch);
    painter.drawText(QRectF(swatch.right() + 4, swatch.top() - 2, size.width() - swatch.right() - 4, fm.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, tr("no valid grasp"));
}

QImage HeatMapWidget::renderToImage(const QSize& size) const
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    paintMap(painter, size, true);
    return image;
}

} // namespace dexplan::ui
