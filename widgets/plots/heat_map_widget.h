#pragma once

#include "core/planning/plan_result.h"

#include <QColor>
#include <QImage>
#include <QRectF>
#include <QWidget>

#include <array>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QPainter;

namespace dexplan::ui {

class HeatMapCanvas;

/// The best P of every sampled start position over two chosen axes of H (like the paper's
/// Fig. 12): one cell per position, coloured along a colour bar (low P is best), cells without a
/// valid grasp hatched grey, the lowest cell in view marked; poses a stopped run did not reach
/// are left blank. For spatial results a slice of the
/// third axis and one orientation (or the best over all orientations) are chosen. The colour
/// scale spans the whole result, so that slices compare.
class HeatMapWidget : public QWidget {
    Q_OBJECT
public:
    explicit HeatMapWidget(QWidget* parent = nullptr);
    ~HeatMapWidget() override;

    /// Shows a result (or nothing for nullptr); keeps the axes, resets slice and orientation.
    void setResult(std::shared_ptr<const PlanResult> result);
    const std::shared_ptr<const PlanResult>& result() const { return m_result; }

    /// Axes of H shown horizontally and vertically (0 x, 1 y, 2 z), different; default x–y.
    void setAxes(int horizontal, int vertical);
    int horizontalAxis() const { return m_axes[0]; }
    int verticalAxis() const { return m_axes[1]; }

    /// Number of distinct values of the third axis and the one shown (index into them).
    int sliceCount() const;
    void setSlice(int slice);
    int slice() const { return m_slice; }

    /// Number of distinct orientations and the one shown, -1 for the best over orientations.
    int orientationCount() const { return int(m_orientations.size()); }
    void setOrientation(int orientation);
    int orientation() const { return m_orientation; }

    /// Outlines the cell of a start pose (index into PlanResult::poses), -1 for none.
    void setSelectedPose(int pose);

    /// The current view drawn into an image of the given size (white background), for export.
    QImage renderToImage(const QSize& size) const;

    /// Colour of a position t in [0, 1] along the colour bar: 0 is the lowest (best) P.
    static QColor colorAt(double t);
    /// Colour of a penalty value on this result's scale.
    QColor colorForPenalty(double p) const;
    /// Lowest and highest finite best P in the whole result (0, 0 when none).
    double minPenalty() const { return m_min; }
    double maxPenalty() const { return m_max; }

    /// Where the cell of a start pose lies in a drawing of the given size (empty if not in view).
    QRectF cellRectForPose(int pose, const QSize& size) const;
    /// The colour bar's rectangle in a drawing of the given size (low values at the bottom).
    QRectF colorBarRect(const QSize& size) const;
    /// The start pose drawn at a point of a drawing of the given size, -1 if none.
    int poseAt(const QPointF& point, const QSize& size) const;

signals:
    /// A cell was clicked: the start pose with the lowest P in that cell (or the first sampled).
    void poseClicked(int pose);

private:
    friend class HeatMapCanvas;

    struct Cell {
        int pose = -1;                 ///< best pose of the cell, -1 if nothing sampled there
        double penalty = 0.0;          ///< lowest best P, +inf if no valid grasp
    };
    struct Layout {
        QRectF plot;                   ///< the cells' area
        QRectF bar;                    ///< the colour bar
        double x0 = 0, x1 = 1, y0 = 0, y1 = 1; ///< metres at the plot's edges
    };

    void rebuildCoordinates();
    void rebuildView();
    void refillControls();
    Layout layoutFor(const QSize& size) const;
    QRectF cellRect(int i, int j, const Layout& layout) const;
    void paintMap(QPainter& painter, const QSize& size, bool forExport) const;
    QString tooltipAt(const QPointF& point, const QSize& size) const;
    int thirdAxis() const { return 3 - m_axes[0] - m_axes[1]; }

    std::shared_ptr<const PlanResult> m_result;
    std::array<int, 2> m_axes{0, 1};
    int m_slice = 0;
    int m_orientation = -1;
    int m_selectedPose = -1;
    double m_min = 0.0, m_max = 0.0;

    std::array<std::vector<double>, 3> m_coords;        ///< distinct coordinates per axis of H (m)
    std::vector<std::array<int, 3>> m_poseCoord;         ///< per pose: index into m_coords per axis
    std::vector<Vec3> m_orientations;                    ///< distinct rpy (rad)
    std::vector<int> m_poseOrientation;                  ///< per pose: index into m_orientations
    std::vector<Cell> m_cells;                           ///< current view, i-major (i along horizontal)
    int m_bestCell = -1;                                 ///< lowest finite cell in view

    QComboBox* m_axesBox = nullptr;
    QComboBox* m_sliceBox = nullptr;
    QComboBox* m_orientationBox = nullptr;
    QLabel* m_sliceLabel = nullptr;
    QLabel* m_orientationLabel = nullptr;
    QLabel* m_axesLabel = nullptr;
    HeatMapCanvas* m_canvas = nullptr;
};

} // namespace dexplan::ui
