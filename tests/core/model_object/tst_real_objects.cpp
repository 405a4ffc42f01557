// Real meshes from the shared data folder (see its SOURCES.md): YCB visual and V-HACD collision
// meshes and a mesh with repeated faces and a hole. Skipped when the folder is absent.
#include "core/model/object_mesh.h"
#include "core/model/object_model.h"

#include <QTest>

#include <cmath>
#include <filesystem>

using namespace dexplan;

namespace {

const std::filesystem::path kShared = DEXPLAN_SHARED_DATA_DIR;
const std::filesystem::path kYcb = kShared / "objects/ycb_eleramp/pybullet_object_models/ycb_objects";

ObjectSpec meshSpec(const std::filesystem::path& file, double mass = 0.0)
{
    ObjectSpec s;
    s.kind = ObjectKind::Mesh;
    s.mesh = file;
    s.mass = mass;
    s.spacing = 0.004;
    return s;
}

} // namespace

class TestRealObjects : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void extentsMatchTheTable_data();
    void extentsMatchTheTable();
    void visualAndCollisionVolumesAgree_data();
    void visualAndCollisionVolumesAgree();
    void decompositionShellStaysOnTheSurface_data();
    void decompositionShellStaysOnTheSurface();
    void meshWithHoleNeedsMass();
};

void TestRealObjects::initTestCase()
{
    if (!std::filesystem::exists(kShared / "objects"))
        QSKIP("the shared data folder is absent");
}

void TestRealObjects::extentsMatchTheTable_data()
{
    // Extents from SOURCES.md; the V-HACD hulls are a few millimetres off the visual surface.
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("z");
    QTest::addColumn<double>("tolerance");
    QTest::addColumn<bool>("closed");
    const struct {
        const char* name;
        double x, y, z;
    } table[] = {{"YcbTomatoSoupCan", 0.068, 0.068, 0.102}, {"YcbMasterChefCan", 0.102, 0.102, 0.140},
                 {"YcbGelatinBox", 0.072, 0.067, 0.089},    {"YcbMustardBottle", 0.096, 0.058, 0.192},
                 {"YcbBanana", 0.196, 0.079, 0.038}};
    for (const auto& row : table) {
        const QString dir = QString::fromStdString((kYcb / row.name).string());
        QTest::newRow((std::string(row.name) + " visual").c_str())
            << dir + "/textured_simple_reoriented.obj" << row.x << row.y << row.z << 0.002 << true;
        QTest::newRow((std::string(row.name) + " collision").c_str())
            << dir + "/collision_vhacd.obj" << row.x << row.y << row.z << 0.005 << true;
    }
    QTest::newRow("YcbTennisBall collision") << QString::fromStdString((kYcb / "YcbTennisBall/collision_vhacd.obj").string())
                                             << 0.063 << 0.063 << 0.063 << 0.002 << true;
    QTest::newRow("Co_clean") << QString::fromStdString((kShared / "objects/Co_clean.obj").string()) << 0.052 << 0.050
                              << 0.128 << 0.001 << false;
}

void TestRealObjects::extentsMatchTheTable()
{
    QFETCH(QString, file);
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, z);
    QFETCH(double, tolerance);
    QFETCH(bool, closed);
    const auto object = ObjectModel::create(meshSpec(file.toStdString(), closed ? 0.0 : 0.1));
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    const Vec3 extent = object->bounds().sizes();
    QVERIFY2((extent - Vec3(x, y, z)).cwiseAbs().maxCoeff() <= tolerance,
             qPrintable(QString("%1 × %2 × %3").arg(extent.x()).arg(extent.y()).arg(extent.z())));
    QCOMPARE(object->volumeReliable(), closed);
    QCOMPARE(object->repairReport().closed(), closed);
    if (closed) {
        QVERIFY(object->volume() > 0.0 && object->volume() < extent.prod());
        QCOMPARE(object->mass(), 1000.0 * object->volume());
    }
    // The CM lies within the object's box and the shell covers the surface.
    QVERIFY(object->bounds().contains(Vec3::Zero()));
    QVERIFY(object->shell().size() > 100);
    for (std::size_t i = 0; i < object->shell().size(); ++i) {
        QVERIFY(std::abs(object->shell().normals[i].norm() - 1.0) < 1e-12);
        QVERIFY(object->bounds().exteriorDistance(object->shell().points[i]) < 1e-12);
    }
}

void TestRealObjects::visualAndCollisionVolumesAgree_data()
{
    QTest::addColumn<QString>("name");
    for (const char* name : {"YcbTomatoSoupCan", "YcbMasterChefCan", "YcbGelatinBox", "YcbMustardBottle", "YcbBanana"})
        QTest::newRow(name) << name;
}

void TestRealObjects::visualAndCollisionVolumesAgree()
{
    // Two routes to one object's volume: the welded visual surface and the convex decomposition.
    QFETCH(QString, name);
    const auto dir = kYcb / name.toStdString();
    const auto visual = ObjectModel::create(meshSpec(dir / "textured_simple_reoriented.obj"));
    const auto collision = ObjectModel::create(meshSpec(dir / "collision_vhacd.obj"));
    QVERIFY(visual && collision);
    QVERIFY2(std::abs(visual->volume() / collision->volume() - 1.0) < 0.1,
             qPrintable(QString("%1 vs %2").arg(visual->volume()).arg(collision->volume())));
    QVERIFY((visual->X_MO().translation() - collision->X_MO().translation()).norm() < 0.003);
    // The seams of the textured mesh were welded shut.
    QVERIFY(visual->repairReport().weldedVertices > 0);
}

void TestRealObjects::decompositionShellStaysOnTheSurface_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("pieces");
    QTest::newRow("banana") << "YcbBanana" << 6;
    QTest::newRow("mustard bottle") << "YcbMustardBottle" << 4;
}

void TestRealObjects::decompositionShellStaysOnTheSurface()
{
    QFETCH(QString, name);
    QFETCH(int, pieces);
    const auto object = ObjectModel::create(meshSpec(kYcb / name.toStdString() / "collision_vhacd.obj"));
    QVERIFY(object);
    QCOMPARE(int(object->repairReport().pieces), pieces);
    // Split the surface into its pieces; no sample may lie inside a piece (nudged off its face).
    const TriangleMesh& surface = object->surface();
    int count = 0;
    const std::vector<int> piece = meshPieces(surface, &count);
    QCOMPARE(count, pieces);
    std::vector<TriangleMesh> parts(static_cast<std::size_t>(count));
    for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
        TriangleMesh& part = parts[static_cast<std::size_t>(piece[t])];
        const int base = static_cast<int>(part.vertices.size());
        for (int k = 0; k < 3; ++k)
            part.vertices.push_back(surface.vertices[static_cast<std::size_t>(surface.triangles[t][k])]);
        part.triangles.emplace_back(base, base + 1, base + 2);
    }
    for (std::size_t i = 0; i < object->shell().size(); ++i) {
        const Vec3 outside = object->shell().points[i] - 1e-5 * object->shell().normals[i];
        for (const TriangleMesh& part : parts)
            QVERIFY(!insideClosedMesh(part, outside));
    }
}

void TestRealObjects::meshWithHoleNeedsMass()
{
    // Co_clean.obj lists every triangle three times and has a hole of 19 edges.
    const auto file = kShared / "objects/Co_clean.obj";
    const auto without = ObjectModel::create(meshSpec(file));
    QVERIFY(!without);
    QCOMPARE(without.error().file, file.string());
    QCOMPARE(without.error().place, std::string("object.mass"));
    QCOMPARE(without.error().message,
             std::string("the mesh is not closed (19 boundary or non-manifold edges), so its volume is unreliable: give the mass"));
    const auto with = ObjectModel::create(meshSpec(file, 0.1));
    QVERIFY(with);
    QCOMPARE(with->repairReport().duplicateTriangles, std::size_t(986));
    QCOMPARE(with->surface().triangles.size(), std::size_t(493));
}

QTEST_APPLESS_MAIN(TestRealObjects)
#include "tst_real_objects.moc"
