#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"
#include "widgets/scene/coin_nodes.h"
#include "widgets/scene/hand_scene.h"

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoGetMatrixAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoSeparator.h>

#include <QTest>

#include <numbers>
#include <optional>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

SoPath* findTagged(SoNode* root, const std::string& tag)
{
    SoSearchAction search;
    search.setName(SbName(coinName(tag).c_str()));
    search.setInterest(SoSearchAction::FIRST);
    search.apply(root);
    SoPath* path = search.getPath();
    if (path)
        path->ref();
    return path;
}

// The centre of the bounding box of what the tagged node draws, in H.
std::optional<Vec3> drawnCentre(SoNode* root, const std::string& tag)
{
    SoPath* path = findTagged(root, tag);
    if (!path)
        return std::nullopt;
    SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
    bbox.apply(path);
    path->unref();
    return fromSb(bbox.getXfBoundingBox().project().getCenter());
}

// The model matrix in effect inside the tagged node, below its first (transform) child.
std::optional<Pose> frameOf(SoNode* root, const std::string& tag)
{
    SoPath* path = findTagged(root, tag);
    if (!path)
        return std::nullopt;
    auto* separator = static_cast<SoSeparator*>(path->getTail());
    path->append(separator->getChild(0));
    SoGetMatrixAction matrix(SbViewportRegion(100, 100));
    matrix.apply(path);
    path->unref();
    const SbMatrix& m = matrix.getMatrix();
    Pose X = Pose::Identity();
    // Coin matrices act on row vectors: the transpose of ours.
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            X.linear()(r, c) = m[c][r];
        X.translation()[r] = m[3][r];
    }
    return X;
}

} // namespace

class TestHandScene : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void nodesSitAtForwardKinematics_data();
    void nodesSitAtForwardKinematics();
    void tipSpheresAreVisibleAndNamedPerFinger();
    void skeletonFollowsConfiguration();
    void wrongSizedConfigurationFallsBackToMiddle();

private:
    std::optional<HandModel> m_hand;
};

void TestHandScene::initTestCase()
{
    auto hand = HandModel::load(DEXPLAN_SAMPLES_DIR "/hands/planar2d/planar2d.profile.json");
    QVERIFY2(hand.has_value(), hand ? "" : hand.error().toString().c_str());
    m_hand = std::move(*hand);
    QCOMPARE(m_hand->fingers().size(), std::size_t(2));
}

void TestHandScene::nodesSitAtForwardKinematics_data()
{
    QTest::addColumn<double>("q1");
    QTest::addColumn<double>("q2");
    const double pi = std::numbers::pi;
    QTest::newRow("straight out") << 0.0 << 0.0;
    QTest::newRow("up, bent") << pi / 2 << pi / 4;
    QTest::newRow("folded") << 2.5 << 1.2;
    QTest::newRow("limits") << pi << pi;
}

void TestHandScene::nodesSitAtForwardKinematics()
{
    QFETCH(double, q1);
    QFETCH(double, q2);
    HandScene scene(*m_hand);
    std::vector<Eigen::VectorXd> q;
    for (std::size_t f = 0; f < m_hand->fingers().size(); ++f)
        q.push_back(Eigen::Vector2d(q1, q2 * (f == 0 ? 1.0 : 0.5)));
    scene.setConfiguration(q);
    for (std::size_t f = 0; f < m_hand->fingers().size(); ++f) {
        const Finger& finger = m_hand->fingers()[f];
        // Fingertip: the drawn sphere is centred on the FK fingertip centre.
        const auto centre = drawnCentre(scene.root(), "tip_" + finger.name);
        QVERIFY(centre.has_value());
        const Vec3 expected = fingertipCenter(finger, q[f]);
        QVERIFY2((*centre - expected).norm() < 1e-5,
                 qPrintable(QStringLiteral("%1: drawn (%2, %3), FK (%4, %5)").arg(QString::fromStdString(finger.name))
                                .arg(centre->x()).arg(centre->y()).arg(expected.x()).arg(expected.y())));
        // Every link of the finger: its frame in the scene is the FK link pose.
        const std::vector<Pose> poses = linkPoses(finger, q[f]);
        for (std::size_t k = 0; k < finger.chain.size(); ++k) {
            const auto frame = frameOf(scene.root(), "link_" + finger.chain[k].childLink);
            QVERIFY2(frame.has_value(), finger.chain[k].childLink.c_str());
            QVERIFY((frame->translation() - poses[k].translation()).norm() < 1e-5);
            QVERIFY((frame->linear() - poses[k].linear()).norm() < 1e-5);
            QVERIFY((scene.linkPose(finger.chain[k].childLink).translation() - poses[k].translation()).norm() < 1e-12);
        }
    }
}

void TestHandScene::tipSpheresAreVisibleAndNamedPerFinger()
{
    HandScene scene(*m_hand);
    for (int f = 0; f < 2; ++f) {
        // The sample's fingertips are 1 mm spheres on 1 m links: drawn larger so they can be seen.
        QVERIFY(scene.displayTipRadius(f) >= 0.01 * scene.scale());
        QVERIFY(scene.displayTipRadius(f) > m_hand->fingers()[std::size_t(f)].tipRadius);
    }
    QVERIFY(scene.scale() > 2.4 && scene.scale() < 2.6); // base 0.5 from the palm origin, links 1 and 1
    QVERIFY(drawnCentre(scene.root(), "tip_left").has_value());
    QVERIFY(drawnCentre(scene.root(), "tip_right").has_value());
    QVERIFY(!drawnCentre(scene.root(), "tip_thumb").has_value());
}

void TestHandScene::skeletonFollowsConfiguration()
{
    HandSceneOptions options;
    options.skeleton = true;
    HandScene scene(*m_hand, options);
    const Finger& right = m_hand->fingers()[1];
    const Eigen::Vector2d q(std::numbers::pi / 2, 0.0); // pointing straight up from x = 0.5
    scene.setFingerConfiguration(1, q);
    // The skeleton of the right finger spans from its base joint to its fingertip.
    SoPath* path = findTagged(scene.root(), "link_" + right.name);
    QVERIFY(path);
    SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
    bbox.apply(path);
    path->unref();
    const SbBox3f box = bbox.getBoundingBox();
    const Vec3 tip = fingertipCenter(right, q);
    QVERIFY(std::abs(tip.y() - 2.0) < 1e-9);
    QVERIFY(box.getMax()[1] > 1.95f && box.getMax()[1] < 2.05f);
    QVERIFY(box.getMin()[1] > -0.05f);
    QVERIFY(std::abs(box.getCenter()[0] - 0.5f) < 0.01f);
}

void TestHandScene::wrongSizedConfigurationFallsBackToMiddle()
{
    HandScene scene(*m_hand);
    scene.setConfiguration({Eigen::VectorXd::Zero(3)});
    QVERIFY((scene.fingerConfiguration(0) - m_hand->fingers()[0].middle()).norm() < 1e-15);
    QVERIFY((scene.fingerConfiguration(1) - m_hand->fingers()[1].middle()).norm() < 1e-15);
}

QTEST_APPLESS_MAIN(TestHandScene)
#include "tst_hand_scene.moc"
