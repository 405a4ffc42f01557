#include "widgets/viewer/viewport.h"

#include <Inventor/SbLinear.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <QApplication>
#include <QMainWindow>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <cmath>

using dexplan::ui::Viewport;

namespace {

// A 2 m cube centred at the origin in an exact, unlit colour, named "cube" for picking.
SoSeparator* makeCubeScene(const QColor& colour, bool lit)
{
    auto* root = new SoSeparator;
    if (!lit) {
        auto* model = new SoLightModel;
        model->model = SoLightModel::BASE_COLOR;
        root->addChild(model);
        auto* base = new SoBaseColor;
        base->rgb.setValue(float(colour.redF()), float(colour.greenF()), float(colour.blueF()));
        root->addChild(base);
    } else {
        auto* material = new SoMaterial;
        material->diffuseColor.setValue(float(colour.redF()), float(colour.greenF()), float(colour.blueF()));
        root->addChild(material);
    }
    auto* cubeGroup = new SoSeparator;
    cubeGroup->setName("cube");
    cubeGroup->addChild(new SoCube);
    root->addChild(cubeGroup);
    return root;
}

bool near(QRgb a, const QColor& b, int tolerance)
{
    return std::abs(qRed(a) - b.red()) <= tolerance && std::abs(qGreen(a) - b.green()) <= tolerance
        && std::abs(qBlue(a) - b.blue()) <= tolerance;
}

QString describe(QRgb c)
{
    return QStringLiteral("(%1, %2, %3)").arg(qRed(c)).arg(qGreen(c)).arg(qBlue(c));
}

void sendMouse(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    QMouseEvent event(type, QPointF(at), w->mapToGlobal(QPointF(at)), button, buttons, modifiers);
    QApplication::sendEvent(w, &event);
}

void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    sendMouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
    for (int i = 1; i <= 10; ++i)
        sendMouse(w, QEvent::MouseMove, from + (to - from) * i / 10, Qt::NoButton, Qt::LeftButton, modifiers);
    sendMouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
}

} // namespace

class TestViewport : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void rendersCubeColourAtCentreAndBackgroundAtCorners_data();
    void rendersCubeColourAtCentreAndBackgroundAtCorners();
    void litCubeIsShadedNotBlack();
    void pickReportsPointNormalAndTag();
    void clickEmitsPicked();
    void planarModeLocksRotationAndDragPans();
    void orbitTurnsCameraAroundFocalPoint();
    void wheelZoomsAboutPointer();
    void standardViewsLookAlongAxes_data();
    void standardViewsLookAlongAxes();
    void survivesReparenting();

private:
    QWidget* m_window = nullptr;
    Viewport* m_viewport = nullptr;
};

void TestViewport::init()
{
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("QOpenGLWidget crashes on the offscreen platform; this test runs under Xvfb (xcb)");
    m_window = new QWidget;
    auto* layout = new QVBoxLayout(m_window);
    layout->setContentsMargins(0, 0, 0, 0);
    m_viewport = new Viewport;
    layout->addWidget(m_viewport);
    m_window->resize(320, 240);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
}

void TestViewport::cleanup()
{
    delete m_window;
    m_window = nullptr;
    m_viewport = nullptr;
}

void TestViewport::rendersCubeColourAtCentreAndBackgroundAtCorners_data()
{
    QTest::addColumn<QColor>("cube");
    QTest::addColumn<QColor>("background");
    QTest::addColumn<bool>("planar");
    QTest::newRow("red on grey, 3-D") << QColor(255, 0, 0) << QColor(40, 40, 40) << false;
    QTest::newRow("green on white, 2-D") << QColor(0, 200, 0) << QColor(255, 255, 255) << true;
    QTest::newRow("blue on black, 3-D") << QColor(0, 0, 255) << QColor(0, 0, 0) << false;
}

void TestViewport::rendersCubeColourAtCentreAndBackgroundAtCorners()
{
    QFETCH(QColor, cube);
    QFETCH(QColor, background);
    QFETCH(bool, planar);
    m_viewport->setBackgroundColor(background, background);
    m_viewport->setSceneGraph(makeCubeScene(cube, false));
    m_viewport->setPlanarMode(planar);
    if (!planar)
        m_viewport->setStandardView(Viewport::StandardView::Front);
    m_viewport->fitAll();
    const QImage image = m_viewport->grabImage();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), m_viewport->size() * m_viewport->devicePixelRatioF());
    const QRgb centre = image.pixel(image.width() / 2, image.height() / 2);
    QVERIFY2(near(centre, cube, 2), qPrintable(describe(centre)));
    for (const QPoint corner : {QPoint(1, 1), QPoint(image.width() - 2, 1), QPoint(1, image.height() - 2),
                                QPoint(image.width() - 2, image.height() - 2)}) {
        const QRgb c = image.pixel(corner);
        QVERIFY2(near(c, background, 2), qPrintable(describe(c)));
    }
}

void TestViewport::litCubeIsShadedNotBlack()
{
    m_viewport->setBackgroundColor(Qt::black, Qt::black);
    m_viewport->setSceneGraph(makeCubeScene(QColor(255, 255, 0), true));
    m_viewport->setStandardView(Viewport::StandardView::Iso);
    const QImage image = m_viewport->grabImage();
    const QRgb centre = image.pixel(image.width() / 2, image.height() / 2);
    // Lit by the headlight: clearly yellow (red and green well above blue), not black.
    QVERIFY2(qRed(centre) > 60 && qGreen(centre) > 60 && qBlue(centre) < 30, qPrintable(describe(centre)));
}

void TestViewport::pickReportsPointNormalAndTag()
{
    m_viewport->setSceneGraph(makeCubeScene(Qt::red, false));
    m_viewport->setPlanarMode(true); // looking down −z: the top face z = 1 faces the camera
    const auto hit = m_viewport->pickAt(QPoint(m_viewport->width() / 2, m_viewport->height() / 2));
    QVERIFY(hit.has_value());
    QCOMPARE(hit->tag, QStringLiteral("cube"));
    QVERIFY(std::abs(hit->point.z() - 1.0f) < 1e-4f);
    QVERIFY(std::abs(hit->point.x()) < 0.05f && std::abs(hit->point.y()) < 0.05f);
    QVERIFY((hit->normal - QVector3D(0, 0, 1)).length() < 1e-4f);
    QVERIFY(!m_viewport->pickAt(QPoint(1, 1)).has_value());
}

void TestViewport::clickEmitsPicked()
{
    m_viewport->setSceneGraph(makeCubeScene(Qt::red, false));
    m_viewport->setPlanarMode(true);
    QSignalSpy hits(m_viewport, &Viewport::picked);
    QSignalSpy misses(m_viewport, &Viewport::pickedNothing);
    const QPoint centre(m_viewport->width() / 2, m_viewport->height() / 2);
    sendMouse(m_viewport, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
    sendMouse(m_viewport, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
    QCOMPARE(hits.count(), 1);
    QCOMPARE(hits.at(0).at(0).value<dexplan::ui::PickHit>().tag, QStringLiteral("cube"));
    sendMouse(m_viewport, QEvent::MouseButtonPress, QPoint(2, 2), Qt::LeftButton, Qt::LeftButton);
    sendMouse(m_viewport, QEvent::MouseButtonRelease, QPoint(2, 2), Qt::LeftButton, Qt::NoButton);
    QCOMPARE(misses.count(), 1);
    // The miss reports a point on z = 0, up and left of the cube.
    const auto onPlane = misses.at(0).at(0).value<QVector3D>();
    QVERIFY(std::abs(onPlane.z()) < 1e-5f);
    QVERIFY(onPlane.x() < -1.0f && onPlane.y() > 1.0f);
}

void TestViewport::planarModeLocksRotationAndDragPans()
{
    m_viewport->setSceneGraph(makeCubeScene(Qt::red, false));
    m_viewport->setPlanarMode(true);
    SoCamera* camera = m_viewport->camera();
    QVERIFY(camera->isOfType(SoOrthographicCamera::getClassTypeId()));
    const SbRotation before = camera->orientation.getValue();
    const SbVec3f position = camera->position.getValue();
    drag(m_viewport, QPoint(100, 100), QPoint(160, 130));
    QVERIFY(camera->orientation.getValue().equals(before, 1e-6f));
    // Dragging right moves the scene right: the camera moves left (−x), and up (+y) for a drag down.
    QVERIFY(camera->position.getValue()[0] < position[0] - 1e-3f);
    QVERIFY(camera->position.getValue()[1] > position[1] + 1e-3f);
}

void TestViewport::orbitTurnsCameraAroundFocalPoint()
{
    m_viewport->setSceneGraph(makeCubeScene(Qt::red, false));
    m_viewport->setStandardView(Viewport::StandardView::Front);
    SoCamera* camera = m_viewport->camera();
    auto focal = [camera] {
        SbVec3f d;
        camera->orientation.getValue().multVec(SbVec3f(0, 0, -1), d);
        return camera->position.getValue() + d * camera->focalDistance.getValue();
    };
    const SbVec3f focalBefore = focal();
    const SbRotation before = camera->orientation.getValue();
    drag(m_viewport, QPoint(100, 100), QPoint(180, 100));
    QVERIFY(!camera->orientation.getValue().equals(before, 1e-3f));
    QVERIFY((focal() - focalBefore).length() < 1e-3f);
}

void TestViewport::wheelZoomsAboutPointer()
{
    m_viewport->setSceneGraph(makeCubeScene(Qt::red, false));
    m_viewport->setPlanarMode(true);
    auto* camera = static_cast<SoOrthographicCamera*>(m_viewport->camera());
    const float height = camera->height.getValue();
    const QPoint anchor(60, 50);
    const QVector3D under = m_viewport->worldAt(anchor);
    QWheelEvent wheel(QPointF(anchor), m_viewport->mapToGlobal(QPointF(anchor)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(m_viewport, &wheel);
    QVERIFY(camera->height.getValue() < height * 0.95f);
    QVERIFY((m_viewport->worldAt(anchor) - under).length() < 1e-3f * height);
}

void TestViewport::standardViewsLookAlongAxes_data()
{
    QTest::addColumn<int>("view");
    QTest::addColumn<QVector3D>("direction");
    QTest::newRow("front") << int(Viewport::StandardView::Front) << QVector3D(0, 1, 0);
    QTest::newRow("top") << int(Viewport::StandardView::Top) << QVector3D(0, 0, -1);
    QTest::newRow("right") << int(Viewport::StandardView::Right) << QVector3D(-1, 0, 0);
    QTest::newRow("iso") << int(Viewport::StandardView::Iso) << QVector3D(-1, 1, -1).normalized();
}

void TestViewport::standardViewsLookAlongAxes()
{
    QFETCH(int, view);
    QFETCH(QVector3D, direction);
    m_viewport->setSceneGraph(makeCubeScene(Qt::red, false));
    m_viewport->setStandardView(Viewport::StandardView(view));
    SbVec3f d;
    m_viewport->camera()->orientation.getValue().multVec(SbVec3f(0, 0, -1), d);
    QVERIFY((QVector3D(d[0], d[1], d[2]) - direction).length() < 1e-4f);
    // Fitted: the cube fills the centre of the view.
    const QImage image = m_viewport->grabImage();
    m_viewport->setBackgroundColor(Qt::black, Qt::black);
    const QRgb centre = m_viewport->grabImage().pixel(image.width() / 2, image.height() / 2);
    QVERIFY2(qRed(centre) > 200, qPrintable(describe(centre)));
}

void TestViewport::survivesReparenting()
{
    m_viewport->setBackgroundColor(Qt::black, Qt::black);
    m_viewport->setSceneGraph(makeCubeScene(QColor(255, 0, 255), false));
    m_viewport->setPlanarMode(true);
    QVERIFY(near(m_viewport->grabImage().pixel(m_viewport->width() / 2, m_viewport->height() / 2),
                 QColor(255, 0, 255), 2));
    QMainWindow other;
    other.setCentralWidget(m_viewport);
    other.resize(300, 200);
    other.show();
    QVERIFY(QTest::qWaitForWindowExposed(&other));
    const QImage image = m_viewport->grabImage();
    QVERIFY(near(image.pixel(image.width() / 2, image.height() / 2), QColor(255, 0, 255), 2));
    m_viewport->setParent(m_window);
    m_window->layout()->addWidget(m_viewport);
}

int main(int argc, char** argv)
{
    Viewport::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestViewport test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_viewport.moc"
