#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"

#include <QTest>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace dexplan;

namespace {

/// Counts <collision> elements in the URDF text: a second route to what the loader should find.
int collisionElements(const std::filesystem::path& urdf)
{
    std::ifstream in(urdf);
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    int n = 0;
    for (std::size_t at = text.find("<collision"); at != std::string::npos; at = text.find("<collision", at + 1)) {
        const char next = text[at + 10];
        n += (next == '>' || next == ' ') ? 1 : 0;
    }
    return n;
}

} // namespace

class TestRealHands : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void loads_data();
    void loads();
    void barrettMimicJoints();
};

void TestRealHands::initTestCase()
{
    if (!std::filesystem::is_directory(DEXPLAN_SHARED_DATA_DIR "/hands"))
        QSKIP("the shared hand models are not available");
}

void TestRealHands::loads_data()
{
    QTest::addColumn<QString>("profile");
    QTest::addColumn<QString>("dofs");       // DOFs per finger, in profile order
    QTest::addColumn<int>("meshCollisions"); // collision shapes that are meshes
    QTest::newRow("allegro") << "allegro" << "4444" << 4;
    QTest::newRow("barrett") << "barrett" << "221" << 10;
    QTest::newRow("shadow") << "shadow" << "54445" << 12;
    QTest::newRow("leap") << "leap" << "4444" << 4;
}

void TestRealHands::loads()
{
    QFETCH(QString, profile);
    QFETCH(QString, dofs);
    QFETCH(int, meshCollisions);
    const std::string path = DEXPLAN_SAMPLES_DIR "/hands/real/" + profile.toStdString() + ".profile.json";
    const auto h = HandModel::load(path);
    QVERIFY2(h.has_value(), h ? "" : h.error().toString().c_str());
    QCOMPARE(h->fingers().size(), static_cast<std::size_t>(dofs.size()));
    for (std::size_t i = 0; i < h->fingers().size(); ++i)
        QCOMPARE(h->fingers()[i].dofCount(), dofs[static_cast<qsizetype>(i)].digitValue());

    int collisions = 0, meshes = 0;
    for (const LinkBody& b : h->bodies()) {
        for (const Shape& s : b.collision) {
            ++collisions;
            if (s.kind == ShapeKind::Mesh) {
                ++meshes;
                QVERIFY(s.mesh && !s.mesh->empty());
                // Millimetre meshes are scaled to metres: no hand part is larger than 0.3 m.
                QVERIFY2(s.mesh->bounds().sizes().maxCoeff() < 0.3, s.source.c_str());
            }
        }
    }
    QCOMPARE(collisions, collisionElements(h->urdfPath()));
    QCOMPARE(meshes, meshCollisions);

    // FK sanity: at the middle of the ranges every fingertip is a finger's length from its base,
    // and the fingertips are apart from each other.
    std::vector<Vec3> tips;
    for (const Finger& f : h->fingers()) {
        const FingertipState s = fingertip(f, f.middle());
        const double d = (s.center - f.X_HB.translation()).norm();
        QVERIFY2(d > 0.04 && d < 0.25, f.name.c_str());
        QVERIFY(std::abs(s.padNormal.norm() - 1) < 1e-12);
        tips.push_back(s.center);
    }
    for (std::size_t i = 0; i < tips.size(); ++i)
        for (std::size_t j = i + 1; j < tips.size(); ++j)
            QVERIFY((tips[i] - tips[j]).norm() > 0.01);
}

void TestRealHands::barrettMimicJoints()
{
    const auto h = HandModel::load(DEXPLAN_SAMPLES_DIR "/hands/real/barrett.profile.json");
    QVERIFY2(h.has_value(), h ? "" : h.error().toString().c_str());
    QVERIFY(!h->warnings().empty()); // the undefined material "Black"
    const Finger& f1 = h->fingers()[0];
    QCOMPARE(f1.chain.size(), std::size_t(3));
    QCOMPARE(f1.chain[2].name, std::string("bh_j13_joint"));
    QCOMPARE(f1.chain[2].dof, 1);
    QCOMPARE(f1.chain[2].multiplier, 0.344262295082);
    const Eigen::VectorXd v = jointValues(f1, Eigen::Vector2d(0.4, 2.0));
    QCOMPARE(v[2], 0.344262295082 * 2.0);
    // The DOF range is cut so that the mimic joint stays within its own limit (0.84).
    QVERIFY(f1.upper()[1] * 0.344262295082 <= 0.84 + 1e-12);
    // bh_j21 mimics bh_j11 on another finger: it is finger 2's own DOF.
    const Finger& f2 = h->fingers()[1];
    QCOMPARE(f2.dofs[0].joint, std::string("bh_j21_joint"));
    QCOMPARE(f2.dofs[0].mimicOf, std::string("bh_j11_joint"));
    // Finger 3 has a fixed knuckle and one DOF driving two joints.
    const Finger& f3 = h->fingers()[2];
    QCOMPARE(f3.chain[0].type, JointType::Fixed);
    QCOMPARE(f3.dofCount(), 1);
    QCOMPARE(f3.jointCount(), 2);
}

QTEST_APPLESS_MAIN(TestRealHands)
#include "tst_real_hands.moc"
