#include "core/collision/hand_collision.h"
#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"

#include <QTest>

#include <fcl/fcl.h>

#include <random>
#include <set>
#include <string>

using namespace dexplan;

namespace {

const std::string kSamples = DEXPLAN_SAMPLES_DIR "/hands/";

HandModel loadOrDie(const std::string& path)
{
    auto h = HandModel::load(path);
    if (!h)
        qFatal("%s", h.error().toString().c_str());
    return std::move(*h);
}

std::shared_ptr<fcl::CollisionGeometryd> geometryOf(const Shape& shape)
{
    switch (shape.kind) {
    case ShapeKind::Box: return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case ShapeKind::Cylinder: return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
    case ShapeKind::Sphere: return std::make_shared<fcl::Sphered>(shape.size.x());
    case ShapeKind::Mesh: break;
    }
    return nullptr; // the sample hands have primitive shapes only
}

/// Straight FCL on every shape pair of two link bodies, without any pre-test.
bool bodiesTouch(const LinkBody& a, const Pose& X_HA, const LinkBody& b, const Pose& X_HB)
{
    for (const Shape& sa : a.collision)
        for (const Shape& sb : b.collision) {
            const auto ga = geometryOf(sa), gb = geometryOf(sb);
            if (!ga || !gb)
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::collide(ga.get(), X_HA * sa.X_LS, gb.get(), X_HB * sb.X_LS, request, result);
            if (result.isCollision())
                return true;
        }
    return false;
}

LinkBody sphereBody(double radius)
{
    Shape shape;
    shape.kind = ShapeKind::Sphere;
    shape.size = Vec3(radius, 0, 0);
    LinkBody body;
    body.collision.push_back(shape);
    return body;
}

Pose bodyPose(const LinkBody& body, const std::vector<Pose>& links)
{
    return body.chainIndex < 0 ? body.X_HL_fixed : links[static_cast<std::size_t>(body.chainIndex)];
}

Eigen::VectorXd randomQ(const Finger& f, std::mt19937& rng)
{
    Eigen::VectorXd q(f.dofCount());
    for (int i = 0; i < f.dofCount(); ++i)
        q[i] = std::uniform_real_distribution<double>(f.lower()[i], f.upper()[i])(rng);
    return q;
}

} // namespace

class TestHandCollision : public QObject {
    Q_OBJECT
private slots:
    void palmVsObjectMatchesPlainFcl();
    void fingerVsFingerMatchesPlainFcl_data();
    void fingerVsFingerMatchesPlainFcl();
    void grazingContactIsFound();
};

void TestHandCollision::palmVsObjectMatchesPlainFcl()
{
    const HandModel hand = loadOrDie(kSamples + "dlr_hit2/dlr_hit2.profile.json");
    const HandCollisionModel model = HandCollisionModel::build(hand);
    auto sphere = std::make_shared<fcl::Sphered>(0.02);
    sphere->computeLocalAABB();
    // Palm bodies as the model counts them: links fixed in H, a finger's base link included.
    std::vector<const LinkBody*> palm;
    for (const LinkBody& b : hand.bodies())
        if (b.chainIndex < 0 && !b.collision.empty())
            palm.push_back(&b);
    QVERIFY(!palm.empty());
    Eigen::AlignedBox3d box;
    for (const LinkBody* b : palm)
        box.extend(b->X_HL_fixed.translation());
    std::mt19937 rng(7);
    int hits = 0, misses = 0;
    for (int k = 0; k < 2000; ++k) {
        Pose X_HO = Pose::Identity();
        for (int a = 0; a < 3; ++a)
            X_HO.translation()[a] = std::uniform_real_distribution<double>(box.min()[a] - 0.08, box.max()[a] + 0.08)(rng);
        bool expected = false;
        const LinkBody object = sphereBody(0.02);
        for (const LinkBody* b : palm)
            expected = expected || bodiesTouch(*b, b->X_HL_fixed, object, X_HO);
        const bool got = model.palmVsObject(*sphere, X_HO).has_value();
        QCOMPARE(got, expected);
        (expected ? hits : misses)++;
    }
    // Both answers were exercised.
    QVERIFY(hits > 50);
    QVERIFY(misses > 50);
}

void TestHandCollision::fingerVsFingerMatchesPlainFcl_data()
{
    QTest::addColumn<QString>("profile");
    QTest::newRow("DLR/HIT II") << "dlr_hit2/dlr_hit2.profile.json";
    QTest::newRow("planar") << "planar2d/planar2d.profile.json";
}

void TestHandCollision::fingerVsFingerMatchesPlainFcl()
{
    QFETCH(QString, profile);
    const HandModel hand = loadOrDie(kSamples + profile.toStdString());
    const HandCollisionModel model = HandCollisionModel::build(hand);
    const auto fingers = hand.fingers();
    QVERIFY(fingers.size() >= 2);
    // The pairs the model leaves out: those touching with every finger at mid-range.
    std::vector<std::vector<Pose>> mid;
    for (const Finger& f : fingers)
        mid.push_back(linkPoses(f, f.middle()));
    auto bodiesOf = [&](std::size_t f) {
        std::vector<const LinkBody*> out;
        for (const LinkBody& b : hand.bodies())
            if (b.finger == static_cast<int>(f) && b.chainIndex >= 0 && !b.collision.empty())
                out.push_back(&b);
        return out;
    };
    std::set<std::pair<const LinkBody*, const LinkBody*>> disabled;
    for (std::size_t fa = 0; fa < fingers.size(); ++fa)
        for (std::size_t fb = fa + 1; fb < fingers.size(); ++fb)
            for (const LinkBody* a : bodiesOf(fa))
                for (const LinkBody* b : bodiesOf(fb))
                    if (bodiesTouch(*a, bodyPose(*a, mid[fa]), *b, bodyPose(*b, mid[fb])))
                        disabled.insert({a, b});

    std::mt19937 rng(11);
    int hits = 0, misses = 0;
    for (int k = 0; k < 3000; ++k) {
        const std::size_t fa = 0, fb = 1 + static_cast<std::size_t>(k) % (fingers.size() - 1);
        const std::vector<Pose> la = linkPoses(fingers[fa], randomQ(fingers[fa], rng));
        const std::vector<Pose> lb = linkPoses(fingers[fb], randomQ(fingers[fb], rng));
        bool expected = false;
        for (const LinkBody* a : bodiesOf(fa))
            for (const LinkBody* b : bodiesOf(fb))
                if (!disabled.count({a, b}))
                    expected = expected || bodiesTouch(*a, bodyPose(*a, la), *b, bodyPose(*b, lb));
        const bool got = model.fingerVsFinger(static_cast<int>(fa), la, static_cast<int>(fb), lb).has_value();
        QCOMPARE(got, expected);
        (expected ? hits : misses)++;
    }
    qInfo("%d colliding, %d free configurations", hits, misses);
    QVERIFY(misses > 100);
    QVERIFY(hits > 0);
}

void TestHandCollision::grazingContactIsFound()
{
    // A sphere moved toward the palm in 1 µm steps: the model reports contact at the same step as
    // FCL alone (the bounding-sphere pre-test never rules out a touching pair).
    const HandModel hand = loadOrDie(kSamples + "dlr_hit2/dlr_hit2.profile.json");
    const HandCollisionModel model = HandCollisionModel::build(hand);
    const LinkBody* palm = nullptr;
    for (const LinkBody& b : hand.bodies())
        if (b.chainIndex < 0 && !b.collision.empty())
            palm = palm ? palm : &b;
    QVERIFY(palm);
    auto sphere = std::make_shared<fcl::Sphered>(0.005);
    sphere->computeLocalAABB();
    const LinkBody object = sphereBody(0.005);
    const Vec3 centre = palm->X_HL_fixed * palm->collision.front().X_LS.translation();
    auto at = [&](const Vec3& dir, double d) {
        Pose X_HO = Pose::Identity();
        X_HO.translation() = centre + dir * d;
        return X_HO;
    };
    auto fclTouches = [&](const Pose& X_HO) {
        for (const LinkBody& b : hand.bodies())
            if (b.chainIndex < 0 && !b.collision.empty() && bodiesTouch(b, b.X_HL_fixed, object, X_HO))
                return true;
        return false;
    };
    for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, 1, -1).normalized()}) {
        // Coarse, in 0.1 mm, to the first contact; then the last 0.1 mm again in 1 µm steps.
        double d = 0.15;
        while (d > 0 && !fclTouches(at(dir, d)))
            d -= 1e-4;
        QVERIFY(d > 0);
        int contacts = 0;
        for (int step = 0; step <= 100; ++step) {
            const Pose X_HO = at(dir, d + 1e-4 - 1e-6 * step);
            const bool expected = fclTouches(X_HO);
            QCOMPARE(model.palmVsObject(*sphere, X_HO).has_value(), expected);
            contacts += expected;
        }
        QVERIFY(contacts > 0 && contacts <= 100); // the fine steps crossed the boundary
    }
}

QTEST_APPLESS_MAIN(TestHandCollision)
#include "tst_hand_collision.moc"
