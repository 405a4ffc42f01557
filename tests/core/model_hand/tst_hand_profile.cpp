#include "core/model/hand_model.h"
#include "core/model/hand_profile.h"

#include <QTest>

#include <numbers>
#include <string>

using namespace dexplan;

namespace {

const std::string kDir = DEXPLAN_TEST_DATA_DIR "/hands/";

std::string minimalProfile(const std::string& fingerExtra = "", const std::string& topExtra = "")
{
    return R"({"format": "dexplan-hand-profile", "version": 1, "name": "h", "urdf": "h.urdf", "planar": true,)" + topExtra
           + R"( "palm_links": ["palm"], "fingers": [{"name": "a", "tip_link": "t", "tip_center": [1, 2, 3],
               "tip_radius": 0.5, "pad_normal": [0, 0, 3], "contact_angle_deg": 90)"
           + fingerExtra + "}]}";
}

} // namespace

class TestHandProfile : public QObject {
    Q_OBJECT
private slots:
    void parsesEveryField();
    void optionalFields();
    void badProfiles_data();
    void badProfiles();
    void badTextIsReportedWithItsPlace_data();
    void badTextIsReportedWithItsPlace();
};

void TestHandProfile::parsesEveryField()
{
    const auto p = parseHandProfile(minimalProfile(), "/base/dir", "mem.json");
    QVERIFY2(p.has_value(), p ? "" : p.error().toString().c_str());
    QCOMPARE(p->name, std::string("h"));
    QCOMPARE(p->urdf, std::filesystem::path("/base/dir/h.urdf"));
    QVERIFY(p->planar);
    QCOMPARE(p->palmLinks.size(), std::size_t(1));
    QCOMPARE(p->fingers.size(), std::size_t(1));
    const FingerProfile& f = p->fingers.front();
    QCOMPARE(f.tipLink, std::string("t"));
    QVERIFY((f.tipCenter_L - Vec3(1, 2, 3)).norm() < 1e-15);
    QCOMPARE(f.tipRadius, 0.5);
    QVERIFY((f.padNormal_L - Vec3::UnitZ()).norm() < 1e-15); // normalised
    QVERIFY(std::abs(f.contactAngle - std::numbers::pi / 2) < 1e-15);
    QVERIFY(p->packagePaths.empty());
    QVERIFY(p->baseJointValues.empty());
}

void TestHandProfile::optionalFields()
{
    const auto p = parseHandProfile(
        minimalProfile("", R"( "description": "d", "package_paths": ["pkgs", "/abs"], "base_joint_values": {"w": -0.25},)"),
        "/base", "mem.json");
    QVERIFY2(p.has_value(), p ? "" : p.error().toString().c_str());
    QCOMPARE(p->description, std::string("d"));
    QCOMPARE(p->packagePaths.size(), std::size_t(2));
    QCOMPARE(p->packagePaths[0], std::filesystem::path("/base/pkgs"));
    QCOMPARE(p->packagePaths[1], std::filesystem::path("/abs"));
    QCOMPARE(p->baseJointValues.at("w"), -0.25);
}

void TestHandProfile::badProfiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown tip link") << "unknown_tip_link" << "fingers[0].tip_link" << "link 'fingertip' is not in the URDF";
    QTest::newRow("unknown palm link") << "unknown_palm_link" << "palm_links[0]" << "link 'hand' is not in the URDF";
    QTest::newRow("wrong type") << "wrong_type" << "fingers[0].tip_radius" << "expected a number, found a string";
    QTest::newRow("wrong vector") << "wrong_vector" << "fingers[0].tip_center" << "expected an array of 3 numbers";
    QTest::newRow("NaN") << "nan" << "line 9, column" << "not valid JSON";
    QTest::newRow("overflow") << "overflow" << "line 9" << "expected a finite number";
    QTest::newRow("missing field") << "missing_field" << "fingers[0].pad_normal" << "missing field";
    QTest::newRow("unknown field") << "unknown_field" << "fingers[0].tip_radious" << "unknown field";
    QTest::newRow("unknown top-level field") << "unknown_top_field" << "fingertips" << "unknown field";
    QTest::newRow("duplicate field") << "duplicate_field" << "line 6" << "duplicate field 'planar'";
    QTest::newRow("angle out of range") << "bad_angle" << "fingers[0].contact_angle_deg" << "[0, 180] degrees, found 270";
    QTest::newRow("zero pad normal") << "zero_pad_normal" << "fingers[0].pad_normal" << "non-zero direction";
    QTest::newRow("newer version") << "newer_version" << "version" << "expected version 1, found 2";
    QTest::newRow("wrong format") << "wrong_format" << "format" << "found 'dexplan-task'";
    QTest::newRow("missing URDF") << "missing_urdf" << "urdf" << "not_there.urdf' not found";
    QTest::newRow("unknown base joint") << "unknown_base_joint" << "base_joint_values.wrist" << "is not in the URDF";
    QTest::newRow("base joint on a finger") << "base_joint_on_finger" << "base_joint_values.j1" << "lies on the chain of finger 'f'";
}

void TestHandProfile::badProfiles()
{
    QFETCH(QString, file);
    QFETCH(QString, place);
    QFETCH(QString, message);
    const std::string path = kDir + file.toStdString() + ".profile.json";
    const auto hand = HandModel::load(path);
    QVERIFY(!hand.has_value());
    const Error& e = hand.error();
    QCOMPARE(QString::fromStdString(e.file), QString::fromStdString(path));
    QVERIFY2(QString::fromStdString(e.place).startsWith(place), e.toString().c_str());
    QVERIFY2(QString::fromStdString(e.message).contains(message), e.toString().c_str());
}

void TestHandProfile::badTextIsReportedWithItsPlace_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    QTest::newRow("not an object") << "[1, 2]" << "" << "expected a JSON object";
    QTest::newRow("empty fingers")
        << R"({"format": "dexplan-hand-profile", "version": 1, "name": "h", "urdf": "h.urdf", "planar": true, "palm_links": ["p"], "fingers": []})"
        << "fingers" << "non-empty array";
    QTest::newRow("planar not a boolean") << QString::fromStdString(minimalProfile()).replace("\"planar\": true", "\"planar\": 1")
                                          << "planar" << "expected true or false, found a number";
    QTest::newRow("negative radius") << QString::fromStdString(minimalProfile()).replace("\"tip_radius\": 0.5", "\"tip_radius\": -1")
                                     << "fingers[0].tip_radius" << "radius > 0";
    QTest::newRow("duplicate finger") << QString::fromStdString(minimalProfile())
                                             .replace("}]}", "}, {\"name\": \"a\", \"tip_link\": \"u\", \"tip_center\": [0, 0, 0], "
                                                             "\"tip_radius\": 1, \"pad_normal\": [1, 0, 0], \"contact_angle_deg\": 0}]}")
                                      << "fingers[1].name" << "used twice";
    QTest::newRow("palm link twice") << QString::fromStdString(minimalProfile()).replace("[\"palm\"]", "[\"palm\", \"palm\"]")
                                     << "palm_links[1]" << "listed twice";
    QTest::newRow("version not an integer") << QString::fromStdString(minimalProfile()).replace("\"version\": 1", "\"version\": 1.5")
                                            << "version" << "expected an integer";
    QTest::newRow("truncated") << QString::fromStdString(minimalProfile()).left(60) << "line 1" << "not valid JSON";
}

void TestHandProfile::badTextIsReportedWithItsPlace()
{
    QFETCH(QString, text);
    QFETCH(QString, place);
    QFETCH(QString, message);
    const auto p = parseHandProfile(text.toStdString(), "/x", "mem.json");
    QVERIFY(!p.has_value());
    QCOMPARE(p.error().file, std::string("mem.json"));
    QVERIFY2(QString::fromStdString(p.error().place).startsWith(place), p.error().toString().c_str());
    QVERIFY2(QString::fromStdString(p.error().message).contains(message), p.error().toString().c_str());
}

QTEST_APPLESS_MAIN(TestHandProfile)
#include "tst_hand_profile.moc"
