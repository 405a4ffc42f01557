#include "core/model/object_model.h"

#include <QTest>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <thread>

using namespace dexplan;

namespace {

constexpr double kPi = std::numbers::pi;
const std::filesystem::path kObjects = std::filesystem::path(DEXPLAN_TEST_DATA_DIR) / "objects";

ObjectSpec primitive(ObjectKind kind)
{
    ObjectSpec s;
    s.kind = kind;
    s.size = Vec3(0.04, 0.06, 0.08);
    s.radius = 0.02;
    s.length = 0.1;
    s.spacing = 0.005;
    return s;
}

// True if a sphere at p_O touches the object's collision geometry (the object at identity). A mesh
// is a surface to fcl: the probe must reach the surface, not merely lie inside.
bool touches(const ObjectModel& object, const Vec3& p_O, double radius = 0.002)
{
    fcl::CollisionObjectd body(object.collisionGeometry(), fcl::Transform3d::Identity());
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.translation() = p_O;
    fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(radius), X);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&body, &probe, request, result);
    return result.isCollision();
}

} // namespace

class TestObjectModel : public QObject {
    Q_OBJECT
private slots:
    void primitives_data();
    void primitives();
    void rectangleIsPlanar();
    void givenMassWins();
    void offCentreMassMovesTheFrame();
    void meshFromFileRepairsWinding();
    void sampleMeshIsClosed();
    void meshVolumeMatchesPrimitive();
    void openMeshNeedsMass();
    void openMeshWithMassUsesSurfaceCentroid();
    void collisionGeometryIsInO();
    void copiesShareAndCloneIsPrivate();
    void concurrentReadersAgree();
    void specErrors_data();
    void specErrors();
    void kindNamesRoundTrip();
    void badMeshesInMemory();
};

void TestObjectModel::primitives_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<double>("volume");
    QTest::addColumn<double>("maxRadiusBound");
    QTest::newRow("box") << int(ObjectKind::Box) << 0.04 * 0.06 * 0.08 << std::sqrt(0.02 * 0.02 + 0.03 * 0.03 + 0.04 * 0.04);
    QTest::newRow("sphere") << int(ObjectKind::Sphere) << 4.0 / 3.0 * kPi * 0.02 * 0.02 * 0.02 << 0.02;
    QTest::newRow("cylinder") << int(ObjectKind::Cylinder) << kPi * 0.02 * 0.02 * 0.1 << std::hypot(0.02, 0.05);
}

void TestObjectModel::primitives()
{
    QFETCH(int, kind);
    QFETCH(double, volume);
    QFETCH(double, maxRadiusBound);
    const auto object = ObjectModel::create(primitive(ObjectKind(kind)));
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    QCOMPARE(object->volume(), volume);
    QCOMPARE(object->mass(), 1000.0 * volume);
    QVERIFY(object->volumeReliable());
    QVERIFY(object->X_MO().isApprox(Pose::Identity(), 0.0));
    QVERIFY(!object->planar());
    QVERIFY(object->shell().size() > 50);
    QVERIFY(object->maxRadius() <= maxRadiusBound + 1e-15);
    QVERIFY(object->maxRadius() > 0.8 * maxRadiusBound);

    // The drawing surface is closed, outward wound, and encloses (nearly) the primitive's volume.
    const TriangleMesh& surface = object->surface();
    QCOMPARE(surface.boundaryOrNonManifoldEdges(), std::size_t(0));
    QVERIFY(surface.signedVolume() > 0.97 * volume && surface.signedVolume() <= volume * (1 + 1e-12));
    QVERIFY(object->bounds().contains(Vec3::Zero()));

    // Centred primitives collide as exact fcl shapes.
    const auto* geometry = object->collisionGeometry().get();
    switch (ObjectKind(kind)) {
    case ObjectKind::Box: QVERIFY(dynamic_cast<const fcl::Boxd*>(geometry)); break;
    case ObjectKind::Sphere: QVERIFY(dynamic_cast<const fcl::Sphered*>(geometry)); break;
    default: QVERIFY(dynamic_cast<const fcl::Cylinderd*>(geometry)); break;
    }
}

void TestObjectModel::rectangleIsPlanar()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Rectangle;
    spec.size = Vec3(0.5, 1.0, 0.05);
    spec.mass = 0.05;
    const auto object = ObjectModel::create(spec);
    QVERIFY(object);
    QVERIFY(object->planar());
    QCOMPARE(object->shell().size(), std::size_t(300));
    for (std::size_t i = 0; i < object->shell().size(); ++i) {
        QCOMPARE(object->shell().points[i].z(), 0.0);
        QCOMPARE(object->shell().normals[i].z(), 0.0);
    }
    QCOMPARE(object->mass(), 0.05);
    QVERIFY(object->bounds().sizes().isApprox(Vec3(0.5, 1.0, 0.05), 1e-15));
    // The largest shell radius is a sample near a corner: just under the half-diagonal.
    QVERIFY(object->maxRadius() < std::hypot(0.25, 0.5) && object->maxRadius() > std::hypot(0.245, 0.5) - 1e-12);
}

void TestObjectModel::givenMassWins()
{
    ObjectSpec spec = primitive(ObjectKind::Sphere);
    spec.mass = 0.08;
    spec.density = 1.0;
    const auto object = ObjectModel::create(spec);
    QVERIFY(object);
    QCOMPARE(object->mass(), 0.08);
}

void TestObjectModel::offCentreMassMovesTheFrame()
{
    ObjectSpec spec = primitive(ObjectKind::Box);
    spec.centerOfMass = Vec3(0.01, 0.0, -0.02);
    const auto object = ObjectModel::create(spec);
    QVERIFY(object);
    QVERIFY(object->X_MO().translation().isApprox(Vec3(0.01, 0.0, -0.02), 0.0));
    // In O the box spans x from -0.03 to 0.01 and z from -0.02 to 0.06.
    QVERIFY(object->bounds().min().isApprox(Vec3(-0.03, -0.03, -0.02), 1e-15));
    QVERIFY(object->bounds().max().isApprox(Vec3(0.01, 0.03, 0.06), 1e-15));
    for (const Vec3& p : object->shell().points)
        QVERIFY(object->bounds().exteriorDistance(p) < 1e-15);
    // The collision geometry is the box's surface, also in O.
    QVERIFY(dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(object->collisionGeometry().get()));
    QVERIFY(touches(*object, Vec3(0.0, 0.0, 0.059)));
    QVERIFY(touches(*object, Vec3(0.009, 0.0, 0.0)));
    QVERIFY(!touches(*object, Vec3(0.0, 0.0, 0.063)));
    QVERIFY(!touches(*object, Vec3(0.013, 0.0, 0.0)));
    QVERIFY(!touches(*object, Vec3(0.0, 0.0, -0.023)));
}

void TestObjectModel::meshFromFileRepairsWinding()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = kObjects / "cube_mixed_winding.obj";
    spec.spacing = 0.002;
    const auto object = ObjectModel::create(spec);
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    QCOMPARE(object->repairReport().flippedTriangles, std::size_t(4));
    QVERIFY(object->repairReport().closed());
    QVERIFY(object->volumeReliable());
    // assimp reads coordinates as single precision.
    QVERIFY(std::abs(object->volume() / 8e-6 - 1.0) < 1e-6);
    QCOMPARE(object->mass(), 1000.0 * object->volume());
    QVERIFY(object->X_MO().translation().norm() < 1e-9);
    for (std::size_t i = 0; i < object->shell().size(); ++i) {
        const Vec3& p = object->shell().points[i];
        const Vec3& n = object->shell().normals[i];
        Eigen::Index axis = 0;
        (p.cwiseAbs() - Vec3::Constant(0.01)).cwiseAbs().minCoeff(&axis);
        QVERIFY(std::abs(std::abs(p[axis]) - 0.01) < 1e-8);
        QCOMPARE(n[axis], p[axis] > 0 ? -1.0 : 1.0);
    }
}

void TestObjectModel::sampleMeshIsClosed()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = std::filesystem::path(DEXPLAN_SAMPLES_DIR) / "objects/hex_prism.obj";
    spec.spacing = 0.003;
    const auto object = ObjectModel::create(spec);
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    QVERIFY(object->repairReport().closed());
    QCOMPARE(object->repairReport().flippedTriangles, std::size_t(0));
    // A regular hexagon of side a: area 3√3/2 a²; the prism is 0.04 tall.
    const double volume = 3.0 * std::sqrt(3.0) / 2.0 * 0.015 * 0.015 * 0.04;
    QVERIFY(std::abs(object->volume() / volume - 1.0) < 1e-6);
    QVERIFY(object->X_MO().translation().norm() < 1e-9);
    QVERIFY((object->bounds().sizes() - Vec3(0.03, 0.015 * std::sqrt(3.0), 0.04)).norm() < 1e-8);
    for (std::size_t i = 0; i < object->shell().size(); ++i) {
        const Vec3& p = object->shell().points[i];
        const Vec3& n = object->shell().normals[i];
        if (std::abs(std::abs(p.z()) - 0.02) < 1e-8)
            QVERIFY(std::abs(n.z() + (p.z() > 0 ? 1.0 : -1.0)) < 1e-6);
        else
            QVERIFY(std::abs(n.z()) < 1e-6 && n.dot(Vec3(p.x(), p.y(), 0.0)) < 0.0);
    }
}

void TestObjectModel::meshVolumeMatchesPrimitive()
{
    // Two routes to the same solid: the sphere primitive and its tessellation as a mesh.
    const TriangleMesh mesh = sphereSurface(0.02, 96);
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.spacing = 0.002;
    const auto fromMesh = ObjectModel::fromMesh(mesh, spec);
    const auto exact = ObjectModel::create(primitive(ObjectKind::Sphere));
    QVERIFY(fromMesh && exact);
    QVERIFY(std::abs(fromMesh->volume() / exact->volume() - 1.0) < 2e-3);
    QVERIFY(fromMesh->X_MO().translation().norm() < 1e-12);
    QVERIFY(std::abs(fromMesh->maxRadius() - 0.02) < 1e-4);
}

void TestObjectModel::openMeshNeedsMass()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = kObjects / "open_box.obj";
    const auto object = ObjectModel::create(spec);
    QVERIFY(!object);
    QCOMPARE(object.error().file, spec.mesh.string());
    QCOMPARE(object.error().place, std::string("object.mass"));
}

void TestObjectModel::openMeshWithMassUsesSurfaceCentroid()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = kObjects / "open_box.obj";
    spec.mass = 0.1;
    spec.spacing = 0.002;
    const auto object = ObjectModel::create(spec);
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    QVERIFY(!object->volumeReliable());
    QCOMPARE(object->volume(), 0.0);
    QCOMPARE(object->mass(), 0.1);
    QCOMPARE(object->repairReport().openEdges, std::size_t(4));
    // Five faces of area 4e-4: the bottom at z = -0.01, four sides centred at z = 0.
    QVERIFY((object->X_MO().translation() - Vec3(0.0, 0.0, -0.002)).norm() < 1e-9);
}

void TestObjectModel::collisionGeometryIsInO()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.spacing = 0.005;
    // A box mesh shifted in its file frame: O is at its centre, so the geometry is centred there.
    const TriangleMesh shifted = boxSurface(Vec3(0.04, 0.04, 0.04)).transformed(Pose(Eigen::Translation3d(1.0, 2.0, 3.0)));
    const auto object = ObjectModel::fromMesh(shifted, spec);
    QVERIFY(object);
    QVERIFY(object->X_MO().translation().isApprox(Vec3(1.0, 2.0, 3.0), 1e-12));
    QVERIFY(touches(*object, Vec3(0.0, 0.0, 0.019)));
    QVERIFY(touches(*object, Vec3(-0.021, 0.0, 0.0)));
    QVERIFY(!touches(*object, Vec3(0.0, 0.0, 0.023)));
    QVERIFY(!touches(*object, Vec3(1.0, 2.0, 3.0)));
}

void TestObjectModel::copiesShareAndCloneIsPrivate()
{
    const auto object = ObjectModel::create(primitive(ObjectKind::Sphere));
    QVERIFY(object);
    const ObjectModel copy = *object;
    QCOMPARE(&copy.shell(), &object->shell());
    QCOMPARE(copy.collisionGeometry().get(), object->collisionGeometry().get());
    const auto clone = object->cloneCollisionGeometry();
    QVERIFY(clone.get() != object->collisionGeometry().get());
    const auto* sphere = dynamic_cast<const fcl::Sphered*>(clone.get());
    QVERIFY(sphere);
    QCOMPARE(sphere->radius, 0.02);
}

void TestObjectModel::concurrentReadersAgree()
{
    const auto object = ObjectModel::create(primitive(ObjectKind::Cylinder));
    QVERIFY(object);
    double sums[4] = {};
    std::thread threads[4];
    for (int i = 0; i < 4; ++i)
        threads[i] = std::thread([&, i] {
            double s = 0.0;
            for (const Vec3& p : object->shell().points)
                s += p.norm();
            sums[i] = s + object->maxRadius();
        });
    for (std::thread& t : threads)
        t.join();
    QCOMPARE(sums[1], sums[0]);
    QCOMPARE(sums[2], sums[0]);
    QCOMPARE(sums[3], sums[0]);
}

void TestObjectModel::specErrors_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("field");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    QTest::newRow("sphere radius 0") << int(ObjectKind::Sphere) << "radius" << 0.0 << "object.radius"
                                     << "expected a radius > 0 m, found 0";
    QTest::newRow("cylinder length NaN") << int(ObjectKind::Cylinder) << "length" << std::nan("") << "object.length"
                                         << "expected a length > 0 m, found nan";
    QTest::newRow("box size negative") << int(ObjectKind::Box) << "size.y" << -0.01 << "object.size"
                                       << "expected three extents > 0 m, found [0.04, -0.01, 0.08]";
    QTest::newRow("rectangle thickness 0") << int(ObjectKind::Rectangle) << "size.z" << 0.0 << "object.size"
                                           << "expected width, height and thickness > 0 m, found [0.04, 0.06, 0]";
    QTest::newRow("spacing 0") << int(ObjectKind::Sphere) << "spacing" << 0.0 << "object.spacing"
                               << "expected a spacing > 0 m, found 0";
    QTest::newRow("negative mass") << int(ObjectKind::Sphere) << "mass" << -1.0 << "object.mass"
                                   << "expected a mass >= 0 kg (0: from the volume), found -1";
    QTest::newRow("density 0") << int(ObjectKind::Box) << "density" << 0.0 << "object.density"
                               << "expected a density > 0 kg/m³, found 0";
    QTest::newRow("rectangle CM off its plane") << int(ObjectKind::Rectangle) << "cm.z" << 0.01 << "object.center_of_mass"
                                                << "a rectangle's centre of mass must lie on its mid-plane (z = 0), found z = 0.01";
    QTest::newRow("mesh without path") << int(ObjectKind::Mesh) << "" << 0.0 << "object.file"
                                       << "expected the path of a mesh file, found an empty path";
}

void TestObjectModel::specErrors()
{
    QFETCH(int, kind);
    QFETCH(QString, field);
    QFETCH(double, value);
    QFETCH(QString, place);
    QFETCH(QString, message);
    ObjectSpec spec = primitive(ObjectKind(kind));
    if (field == "radius")
        spec.radius = value;
    else if (field == "length")
        spec.length = value;
    else if (field == "size.y")
        spec.size.y() = value;
    else if (field == "size.z")
        spec.size.z() = value;
    else if (field == "spacing")
        spec.spacing = value;
    else if (field == "mass")
        spec.mass = value;
    else if (field == "density")
        spec.density = value;
    else if (field == "cm.z")
        spec.centerOfMass = Vec3(0.0, 0.0, value);
    const auto object = ObjectModel::create(spec);
    QVERIFY(!object);
    QCOMPARE(QString::fromStdString(object.error().place), place);
    QCOMPARE(QString::fromStdString(object.error().message), message);
}

void TestObjectModel::kindNamesRoundTrip()
{
    for (ObjectKind k : {ObjectKind::Mesh, ObjectKind::Box, ObjectKind::Rectangle, ObjectKind::Sphere, ObjectKind::Cylinder})
        QCOMPARE(objectKindFromName(objectKindName(k)), std::optional<ObjectKind>(k));
    QVERIFY(!objectKindFromName("torus"));
}

void TestObjectModel::badMeshesInMemory()
{
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = "in-memory";
    spec.mass = 1.0;
    TriangleMesh mesh = boxSurface(Vec3(0.1, 0.1, 0.1));
    mesh.triangles[3][1] = 8;
    auto object = ObjectModel::fromMesh(mesh, spec);
    QVERIFY(!object);
    QCOMPARE(object.error().toString(), std::string("in-memory: triangle 3 refers to a vertex the mesh does not have (it has 8)"));
    mesh = boxSurface(Vec3(0.1, 0.1, 0.1));
    mesh.vertices[2].x() = std::nan("");
    object = ObjectModel::fromMesh(mesh, spec);
    QVERIFY(!object);
    QCOMPARE(object.error().toString(), std::string("in-memory: mesh has a vertex that is not a finite number"));
    object = ObjectModel::fromMesh(TriangleMesh{}, spec);
    QVERIFY(!object);
    QCOMPARE(object.error().toString(), std::string("in-memory: mesh has no triangles"));
    // All vertices at one point: every triangle is degenerate.
    mesh = boxSurface(Vec3::Zero());
    object = ObjectModel::fromMesh(mesh, spec);
    QVERIFY(!object);
    QCOMPARE(object.error().toString(), std::string("in-memory: mesh has no triangles of non-zero area"));
}

QTEST_APPLESS_MAIN(TestObjectModel)
#include "tst_object_model.moc"
