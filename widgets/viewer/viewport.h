#pragma once

#include <QColor>
#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <QVector3D>

#include <memory>
#include <optional>

class SoCamera;
class SoNode;
class SoSeparator;

namespace dexplan::ui {

/// What a ray from the eye through one pixel hit first.
struct PickHit {
    QVector3D point;   ///< hit point in world coordinates (the hand frame H), m
    QVector3D normal;  ///< unit surface normal there, world coordinates
    QString tag;       ///< name of the innermost named node on the path ("" if none)
    int index = -1;    ///< the point's index in a point set that was hit, else -1
};

/// A Coin3D scene in a QOpenGLWidget: orbit (left drag), pan (middle drag or shift + left drag),
/// zoom (wheel), fit-all, standard views, a 2-D mode and picking. World coordinates are the hand
/// frame H in metres.
class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    /// Standard camera directions; the world's z axis is up except in Top and Bottom.
    enum class StandardView { Front, Back, Left, Right, Top, Bottom, Iso };
    Q_ENUM(StandardView)

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    Viewport(const Viewport&) = delete;
    Viewport& operator=(const Viewport&) = delete;

    /// Installs the default surface format Coin needs (compatibility profile, depth, stencil,
    /// multisampling); call before the QApplication is created.
    static void installDefaultSurfaceFormat(int samples = 4);

    /// Shows a scene (referenced while shown); nullptr shows nothing.
    void setSceneGraph(SoNode* scene);
    SoNode* sceneGraph() const;

    /// The camera in use (perspective, or orthographic in 2-D mode).
    SoCamera* camera() const;

    /// Moves the camera so that the whole scene is in view, keeping its direction.
    void fitAll();

    /// Looks at the scene from a standard direction and fits it (leaves 2-D mode).
    void setStandardView(StandardView view);

    /// 2-D mode: orthographic, looking down −z at the x–y plane with y up; rotation locked.
    void setPlanarMode(bool planar);
    bool planarMode() const { return m_planar; }

    void setBackgroundColor(const QColor& top, const QColor& bottom);

    /// Picks at a widget position (logical pixels); nothing if the ray hits nothing.
    std::optional<PickHit> pickAt(const QPoint& position);

    /// The point under a widget position on the plane z = 0 (2-D mode) or on the focal plane.
    QVector3D worldAt(const QPoint& position) const;

    /// Where a world point appears in the widget (logical pixels).
    QPointF screenPosition(const QVector3D& world) const;

    /// Renders the current view into an image of the widget's size in device pixels.
    QImage grabImage();

    QSize sizeHint() const override { return {800, 600}; }
    QSize minimumSizeHint() const override { return {160, 120}; }

signals:
    /// A click (press and release without dragging) on something in the scene.
    void picked(const dexplan::ui::PickHit& hit, Qt::KeyboardModifiers modifiers);
    /// A click on empty background, with the point on the plane of worldAt().
    void pickedNothing(QVector3D pointOnPlane, Qt::KeyboardModifiers modifiers);
    /// The pointer moved (no button held); point as in worldAt(), tag of what is under it.
    void hovered(QVector3D point, QString tag);
    /// The camera changed (orbit, pan, zoom, view change).
    void cameraChanged();

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    enum class Drag { None, Orbit, Pan };
    struct Coin;

    bool sendToScene(QMouseEvent* event, int kind);
    void orbit(const QPoint& delta);
    void pan(const QPoint& from, const QPoint& to);
    void zoom(double factor, const QPoint& anchor);
    void useCamera(bool orthographic);
    void updateClipping();
    void drawBackground();
    void releaseContext();

    std::unique_ptr<Coin> m_coin;
    bool m_planar = false;
    Drag m_drag = Drag::None;
    QPoint m_pressPosition;
    QPoint m_lastPosition;
    bool m_moved = false;
    bool m_sceneGrabbed = false;
    QColor m_backgroundTop{236, 240, 245};
    QColor m_backgroundBottom{190, 200, 214};
    QMetaObject::Connection m_contextConnection;
};

} // namespace dexplan::ui

Q_DECLARE_METATYPE(dexplan::ui::PickHit)
