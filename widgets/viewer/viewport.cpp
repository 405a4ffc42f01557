#include "widgets/viewer/viewport.h"

#include "widgets/viewer/coin_init.h"

#include <Inventor/SbLinear.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoPath.h>
#include <Inventor/SoPickedPoint.h>
#include <Inventor/SoRenderManager.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/actions/SoRayPickAction.h>
#include <Inventor/details/SoPointDetail.h>
#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/misc/SoContextHandler.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoRotation.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTransformSeparator.h>

#include <GL/gl.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dexplan::ui {
namespace {

constexpr int kPressEvent = 0;
constexpr int kMoveEvent = 1;
constexpr int kReleaseEvent = 2;
constexpr int kClickSlackPixels = 4;

void renderCallback(void* userData, SoRenderManager*)
{
    static_cast<Viewport*>(userData)->update();
}

SbVec3f toSb(const QVector3D& v)
{
    return {v.x(), v.y(), v.z()};
}

QVector3D toQt(const SbVec3f& v)
{
    return {v[0], v[1], v[2]};
}

} // namespace

// The Coin side: the super-scene (camera, headlight, user scene), the render manager and the
// event action. Kept out of the header so that users of the widget need no Coin headers.
struct Viewport::Coin {
    SoSeparator* root = nullptr;        // camera, headlight, scene
    SoPerspectiveCamera* perspective = nullptr;
    SoOrthographicCamera* orthographic = nullptr;
    SoCamera* camera = nullptr;         // the one of the two in root
    SoRotation* headlightRotation = nullptr;
    SoSeparator* sceneHolder = nullptr; // holds the user scene as its only child
    SoNode* scene = nullptr;
    std::unique_ptr<SoRenderManager> renderManager;
    std::unique_ptr<SoHandleEventAction> eventAction;
    uint32_t cacheContext = 0;
    bool hasContext = false;

    SbViewportRegion region(const Viewport& w) const
    {
        const double dpr = w.devicePixelRatioF();
        return SbViewportRegion(short(std::max(1, int(std::lround(w.width() * dpr)))),
                                short(std::max(1, int(std::lround(w.height() * dpr)))));
    }
};

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent), m_coin(std::make_unique<Coin>())
{
    ensureCoin();
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);

    Coin& c = *m_coin;
    c.root = new SoSeparator;
    c.root->ref();
    c.perspective = new SoPerspectiveCamera;
    c.perspective->ref();
    c.orthographic = new SoOrthographicCamera;
    c.orthographic->ref();
    c.camera = c.perspective;
    c.root->addChild(c.camera);

    // A headlight: a directional light along the view direction, turned with the camera. The
    // transform separator keeps the rotation local while the light stays on for the scene.
    auto* headlight = new SoTransformSeparator;
    c.headlightRotation = new SoRotation;
    c.headlightRotation->rotation.connectFrom(&c.camera->orientation);
    auto* light = new SoDirectionalLight;
    light->direction.setValue(0.2f, -0.3f, -1.0f);
    headlight->addChild(c.headlightRotation);
    headlight->addChild(light);
    c.root->addChild(headlight);

    c.sceneHolder = new SoSeparator;
    c.root->addChild(c.sceneHolder);

    c.renderManager = std::make_unique<SoRenderManager>();
    c.renderManager->setSceneGraph(c.root);
    c.renderManager->setCamera(c.camera);
    c.renderManager->setAutoClipping(SoRenderManager::NO_AUTO_CLIPPING); // see updateClipping()
    c.renderManager->setRenderCallback(&renderCallback, this);
    c.renderManager->getGLRenderAction()->setTransparencyType(SoGLRenderAction::SORTED_OBJECT_BLEND);
    c.renderManager->activate();
    c.eventAction = std::make_unique<SoHandleEventAction>(c.region(*this));
}

Viewport::~Viewport()
{
    disconnect(m_contextConnection);
    makeCurrent();
    releaseContext();
    doneCurrent();
    Coin& c = *m_coin;
    c.renderManager->deactivate();
    c.renderManager->setSceneGraph(nullptr);
    c.renderManager.reset();
    c.eventAction.reset();
    c.headlightRotation->rotation.disconnect();
    if (c.scene)
        c.scene->unref();
    c.root->unref();
    c.perspective->unref();
    c.orthographic->unref();
}

void Viewport::installDefaultSurfaceFormat(int samples)
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(2, 1);
    format.setProfile(QSurfaceFormat::CompatibilityProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(samples);
    QSurfaceFormat::setDefaultFormat(format);
}

void Viewport::setSceneGraph(SoNode* scene)
{
    Coin& c = *m_coin;
    if (scene == c.scene)
        return;
    if (scene)
        scene->ref();
    c.sceneHolder->removeAllChildren();
    if (c.scene)
        c.scene->unref();
    c.scene = scene;
    if (scene)
        c.sceneHolder->addChild(scene);
    update();
}

SoNode* Viewport::sceneGraph() const
{
    return m_coin->scene;
}

SoCamera* Viewport::camera() const
{
    return m_coin->camera;
}

void Viewport::useCamera(bool orthographic)
{
    Coin& c = *m_coin;
    SoCamera* next = orthographic ? static_cast<SoCamera*>(c.orthographic)
                                  : static_cast<SoCamera*>(c.perspective);
    if (next == c.camera)
        return;
    next->position = c.camera->position.getValue();
    next->orientation = c.camera->orientation.getValue();
    next->focalDistance = c.camera->focalDistance.getValue();
    const float fd = c.camera->focalDistance.getValue();
    if (orthographic)
        c.orthographic->height = 2.0f * fd * std::tan(c.perspective->heightAngle.getValue() / 2.0f);
    c.root->replaceChild(c.camera, next);
    c.camera = next;
    c.headlightRotation->rotation.connectFrom(&c.camera->orientation);
    c.renderManager->setCamera(c.camera);
}

void Viewport::updateClipping()
{
    // Near and far planes from the scene's bounds along the view direction, so that nothing
    // the camera faces is clipped; picking uses the same planes.
    Coin& c = *m_coin;
    SoGetBoundingBoxAction bbox(c.region(*this));
    bbox.apply(c.sceneHolder);
    const SbBox3f box = bbox.getBoundingBox();
    SoCamera& camera = *c.camera;
    if (box.isEmpty()) {
        camera.nearDistance = 0.01f;
        camera.farDistance = 100.0f;
        return;
    }
    SbVec3f direction;
    camera.orientation.getValue().multVec(SbVec3f(0, 0, -1), direction);
    const SbVec3f eye = camera.position.getValue();
    float nearest = std::numeric_limits<float>::max();
    float farthest = -std::numeric_limits<float>::max();
    const SbVec3f lo = box.getMin();
    const SbVec3f hi = box.getMax();
    for (int i = 0; i < 8; ++i) {
        const SbVec3f corner((i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]);
        const float d = (corner - eye).dot(direction);
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
    }
    const float depth = std::max(farthest - nearest, 1e-4f);
    farthest += 0.02f * depth;
    nearest -= 0.02f * depth;
    if (camera.isOfType(SoPerspectiveCamera::getClassTypeId()))
        nearest = std::max(nearest, farthest * 1e-4f);
    camera.nearDistance = nearest;
    camera.farDistance = farthest;
}

void Viewport::fitAll()
{
    Coin& c = *m_coin;
    const SbViewportRegion region = c.region(*this);
    c.camera->viewAll(c.sceneHolder, region, 1.1f);
    if (m_planar) {
        // Keep the camera straight above the plane, at a positive z beyond the scene.
        SbVec3f p = c.camera->position.getValue();
        SoGetBoundingBoxAction bbox(region);
        bbox.apply(c.sceneHolder);
        const SbBox3f box = bbox.getBoundingBox();
        if (!box.isEmpty()) {
            float dx = 0, dy = 0, dz = 0;
            box.getSize(dx, dy, dz);
            const SbVec3f centre = box.getCenter();
            const float distance = std::max({dx, dy, dz, 1e-3f}) * 2.0f;
            p = SbVec3f(centre[0], centre[1], box.getMax()[2] + distance);
            c.camera->position = p;
            c.camera->focalDistance = p[2] - centre[2];
        }
    }
    update();
    emit cameraChanged();
}

void Viewport::setStandardView(StandardView view)
{
    setPlanarMode(false);
    Coin& c = *m_coin;
    SbVec3f towardsCamera(0, 0, 1);
    SbVec3f up(0, 0, 1);
    switch (view) {
    case StandardView::Front: towardsCamera.setValue(0, -1, 0); break;
    case StandardView::Back: towardsCamera.setValue(0, 1, 0); break;
    case StandardView::Left: towardsCamera.setValue(-1, 0, 0); break;
    case StandardView::Right: towardsCamera.setValue(1, 0, 0); break;
    case StandardView::Top:
        towardsCamera.setValue(0, 0, 1);
        up.setValue(0, 1, 0);
        break;
    case StandardView::Bottom:
        towardsCamera.setValue(0, 0, -1);
        up.setValue(0, 1, 0);
        break;
    case StandardView::Iso:
        towardsCamera.setValue(1, -1, 1);
        towardsCamera.normalize();
        break;
    }
    c.camera->position = towardsCamera * 10.0f;
    c.camera->pointAt(SbVec3f(0, 0, 0), up);
    fitAll();
}

void Viewport::setPlanarMode(bool planar)
{
    if (planar == m_planar)
        return;
    m_planar = planar;
    useCamera(planar);
    if (planar) {
        Coin& c = *m_coin;
        c.camera->orientation = SbRotation::identity();
        fitAll();
    }
    update();
    emit cameraChanged();
}

void Viewport::setBackgroundColor(const QColor& top, const QColor& bottom)
{
    m_backgroundTop = top;
    m_backgroundBottom = bottom;
    update();
}

std::optional<PickHit> Viewport::pickAt(const QPoint& position)
{
    Coin& c = *m_coin;
    const SbViewportRegion region = c.region(*this);
    const double dpr = devicePixelRatioF();
    updateClipping();
    SoRayPickAction pick(region);
    pick.setPoint(SbVec2s(short(std::lround(position.x() * dpr)),
                          short(std::lround((height() - 1 - position.y()) * dpr))));
    pick.setRadius(float(3.0 * dpr));
    pick.apply(c.root);
    const SoPickedPoint* hit = pick.getPickedPoint();
    if (!hit)
        return std::nullopt;
    PickHit result;
    result.point = toQt(hit->getPoint());
    SbVec3f n = hit->getNormal();
    if (n.length() > 0)
        n.normalize();
    result.normal = toQt(n);
    if (const SoDetail* detail = hit->getDetail(); detail && detail->isOfType(SoPointDetail::getClassTypeId()))
        result.index = static_cast<const SoPointDetail*>(detail)->getCoordinateIndex();
    if (const SoPath* path = hit->getPath()) {
        for (int i = path->getLength() - 1; i >= 0; --i) {
            const SbName name = path->getNode(i)->getName();
            if (name.getLength() > 0) {
                result.tag = QString::fromLatin1(name.getString());
                break;
            }
        }
    }
    return result;
}

QVector3D Viewport::worldAt(const QPoint& position) const
{
    const Coin& c = *m_coin;
    const float w = float(std::max(1, width()));
    const float h = float(std::max(1, height()));
    const SbVec2f normalized(float(position.x()) / w, 1.0f - float(position.y()) / h);
    const SbViewVolume volume = c.camera->getViewVolume(w / h);
    if (m_planar) {
        SbLine line;
        volume.projectPointToLine(normalized, line);
        const SbVec3f origin = line.getPosition();
        const SbVec3f direction = line.getDirection();
        if (std::abs(direction[2]) > 1e-9f) {
            const float t = -origin[2] / direction[2];
            return toQt(origin + direction * t);
        }
    }
    return toQt(volume.getPlanePoint(c.camera->focalDistance.getValue(), normalized));
}

QPointF Viewport::screenPosition(const QVector3D& world) const
{
    const Coin& c = *m_coin;
    const float w = float(std::max(1, width()));
    const float h = float(std::max(1, height()));
    SbVec3f screen;
    c.camera->getViewVolume(w / h).projectToScreen(toSb(world), screen);
    return {double(screen[0] * w), double((1.0f - screen[1]) * h)};
}

QImage Viewport::grabImage()
{
    return grabFramebuffer();
}

void Viewport::initializeGL()
{
    Coin& c = *m_coin;
    if (c.hasContext)
        releaseContext();
    c.cacheContext = SoGLCacheContextElement::getUniqueCacheContext();
    c.renderManager->getGLRenderAction()->setCacheContext(c.cacheContext);
    c.hasContext = true;
    // A re-parented widget gets a new context; Coin's caches of the old one must go with it.
    disconnect(m_contextConnection);
    m_contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseContext();
        doneCurrent();
    }, Qt::DirectConnection);
    glEnable(GL_DEPTH_TEST);
}

void Viewport::releaseContext()
{
    Coin& c = *m_coin;
    if (!c.hasContext)
        return;
    SoContextHandler::destructingContext(c.cacheContext);
    c.hasContext = false;
}

void Viewport::resizeGL(int, int)
{
    Coin& c = *m_coin;
    const SbViewportRegion region = c.region(*this);
    c.renderManager->setWindowSize(region.getWindowSize());
    c.renderManager->setSize(region.getWindowSize());
    c.renderManager->setViewportRegion(region);
    c.eventAction->setViewportRegion(region);
}

void Viewport::drawBackground()
{
    const SbVec2s size = m_coin->region(*this).getWindowSize();
    glViewport(0, 0, size[0], size[1]);
    glClearColor(m_backgroundBottom.redF(), m_backgroundBottom.greenF(), m_backgroundBottom.blueF(), 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (m_backgroundTop == m_backgroundBottom)
        return;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(m_backgroundBottom.redF(), m_backgroundBottom.greenF(), m_backgroundBottom.blueF());
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glColor3f(m_backgroundTop.redF(), m_backgroundTop.greenF(), m_backgroundTop.blueF());
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
}

void Viewport::paintGL()
{
    Coin& c = *m_coin;
    resizeGL(width(), height());
    drawBackground();
    // Our own GL calls ran since Coin's last frame: Coin must not trust its cached state.
    c.renderManager->getGLRenderAction()->invalidateState();
    updateClipping();
    glEnable(GL_DEPTH_TEST);
    c.renderManager->render(FALSE, TRUE);
    // Blending leaves alpha below 1 where translucent shapes were drawn; the widget is composited
    // with its alpha, so make every pixel opaque again.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

bool Viewport::sendToScene(QMouseEvent* event, int kind)
{
    Coin& c = *m_coin;
    const double dpr = devicePixelRatioF();
    const SbVec2s position(short(std::lround(event->position().x() * dpr)),
                           short(std::lround((height() - 1 - event->position().y()) * dpr)));
    c.eventAction->setViewportRegion(c.region(*this));
    if (kind == kMoveEvent) {
        SoLocation2Event move;
        move.setPosition(position);
        move.setShiftDown(event->modifiers() & Qt::ShiftModifier);
        move.setCtrlDown(event->modifiers() & Qt::ControlModifier);
        move.setAltDown(event->modifiers() & Qt::AltModifier);
        move.setTime(SbTime::getTimeOfDay());
        c.eventAction->setEvent(&move);
        c.eventAction->apply(c.root);
    } else {
        SoMouseButtonEvent button;
        button.setPosition(position);
        button.setShiftDown(event->modifiers() & Qt::ShiftModifier);
        button.setCtrlDown(event->modifiers() & Qt::ControlModifier);
        button.setAltDown(event->modifiers() & Qt::AltModifier);
        button.setTime(SbTime::getTimeOfDay());
        switch (event->button()) {
        case Qt::LeftButton: button.setButton(SoMouseButtonEvent::BUTTON1); break;
        case Qt::MiddleButton: button.setButton(SoMouseButtonEvent::BUTTON3); break;
        case Qt::RightButton: button.setButton(SoMouseButtonEvent::BUTTON2); break;
        default: return false;
        }
        button.setState(kind == kPressEvent ? SoButtonEvent::DOWN : SoButtonEvent::UP);
        c.eventAction->setEvent(&button);
        c.eventAction->apply(c.root);
    }
    return c.eventAction->isHandled() || c.eventAction->getGrabber() != nullptr;
}

void Viewport::mousePressEvent(QMouseEvent* event)
{
    m_pressPosition = event->position().toPoint();
    m_lastPosition = m_pressPosition;
    m_moved = false;
    if (event->button() == Qt::LeftButton && sendToScene(event, kPressEvent)) {
        m_sceneGrabbed = true;
        m_drag = Drag::None;
        return;
    }
    if (event->button() == Qt::MiddleButton
        || (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier))
        || (event->button() == Qt::LeftButton && m_planar))
        m_drag = Drag::Pan;
    else if (event->button() == Qt::LeftButton)
        m_drag = Drag::Orbit;
    else
        m_drag = Drag::None;
}

void Viewport::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint position = event->position().toPoint();
    if ((position - m_pressPosition).manhattanLength() > kClickSlackPixels)
        m_moved = true;
    if (m_sceneGrabbed) {
        sendToScene(event, kMoveEvent);
        m_lastPosition = position;
        return;
    }
    switch (m_drag) {
    case Drag::Orbit:
        if (m_moved)
            orbit(position - m_lastPosition);
        break;
    case Drag::Pan:
        if (m_moved)
            pan(m_lastPosition, position);
        break;
    case Drag::None:
        if (event->buttons() == Qt::NoButton) {
            sendToScene(event, kMoveEvent);
            const auto hit = pickAt(position);
            emit hovered(hit ? hit->point : worldAt(position), hit ? hit->tag : QString());
        }
        break;
    }
    m_lastPosition = position;
}

void Viewport::mouseReleaseEvent(QMouseEvent* event)
{
    const QPoint position = event->position().toPoint();
    if (m_sceneGrabbed) {
        sendToScene(event, kReleaseEvent);
        m_sceneGrabbed = false;
        // A click on a dragger (without dragging it) still selects what it belongs to.
        if (!m_moved && event->button() == Qt::LeftButton)
            if (const auto hit = pickAt(position))
                emit picked(*hit, event->modifiers());
        return;
    }
    const bool click = !m_moved && event->button() == Qt::LeftButton;
    m_drag = Drag::None;
    if (!click)
        return;
    if (const auto hit = pickAt(position))
        emit picked(*hit, event->modifiers());
    else
        emit pickedNothing(worldAt(position), event->modifiers());
}

void Viewport::orbit(const QPoint& delta)
{
    if (m_planar)
        return;
    Coin& c = *m_coin;
    SoCamera& camera = *c.camera;
    const SbRotation orientation = camera.orientation.getValue();
    SbVec3f direction, up, right;
    orientation.multVec(SbVec3f(0, 0, -1), direction);
    orientation.multVec(SbVec3f(0, 1, 0), up);
    orientation.multVec(SbVec3f(1, 0, 0), right);
    const float fd = camera.focalDistance.getValue();
    const SbVec3f focal = camera.position.getValue() + direction * fd;
    constexpr float kRadiansPerPixel = 0.008f;
    const SbRotation turn = SbRotation(up, -kRadiansPerPixel * float(delta.x()))
                            * SbRotation(right, -kRadiansPerPixel * float(delta.y()));
    const SbRotation next = orientation * turn;
    SbVec3f nextDirection;
    next.multVec(SbVec3f(0, 0, -1), nextDirection);
    camera.orientation = next;
    camera.position = focal - nextDirection * fd;
    update();
    emit cameraChanged();
}

void Viewport::pan(const QPoint& from, const QPoint& to)
{
    Coin& c = *m_coin;
    const QVector3D a = worldAt(from);
    const QVector3D b = worldAt(to);
    c.camera->position = c.camera->position.getValue() - toSb(b - a);
    update();
    emit cameraChanged();
}

void Viewport::zoom(double factor, const QPoint& anchor)
{
    Coin& c = *m_coin;
    const QVector3D before = worldAt(anchor);
    if (c.camera == c.orthographic) {
        c.orthographic->height = float(c.orthographic->height.getValue() * factor);
    } else {
        SbVec3f direction;
        c.camera->orientation.getValue().multVec(SbVec3f(0, 0, -1), direction);
        const float fd = c.camera->focalDistance.getValue();
        const float next = std::max(1e-4f, float(fd * factor));
        c.camera->position = c.camera->position.getValue() + direction * (fd - next);
        c.camera->focalDistance = next;
    }
    // Keep the point under the pointer where it was.
    const QVector3D after = worldAt(anchor);
    c.camera->position = c.camera->position.getValue() + toSb(before - after);
    update();
    emit cameraChanged();
}

void Viewport::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0)
        return;
    zoom(std::pow(1.15, -steps), event->position().toPoint());
    event->accept();
}

} // namespace dexplan::ui
