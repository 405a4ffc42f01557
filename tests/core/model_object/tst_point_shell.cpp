#include "core/model/object_mesh.h"
#include "core/model/object_model.h"
#include "core/model/point_shell.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

using namespace dexplan;

namespace {

// Distance from p to the surface of a box of full extents `size` centred at the origin.
double boxSurfaceDistance(const Vec3& size, const Vec3& p)
{
    const Vec3 h = 0.5 * size;
    const Vec3 d = p.cwiseAbs() - h;
    const double outside = d.cwiseMax(0.0).norm();
    const double inside = std::min(d.maxCoeff(), 0.0);
    return std::abs(outside + inside);
}

// Inward normal of the box face a surface point lies on (the face whose plane it is closest to).
Vec3 boxInwardNormal(const Vec3& size, const Vec3& p)
{
    const Vec3 d = (p.cwiseAbs() - 0.5 * size).cwiseAbs();
    Eigen::Index axis = 0;
    d.minCoeff(&axis);
    Vec3 n = Vec3::Zero();
    n[axis] = p[axis] > 0 ? -1.0 : 1.0;
    return n;
}

bool allUnit(const PointShell& s)
{
    return std::all_of(s.normals.begin(), s.normals.end(), [](const Vec3& n) { return std::abs(n.norm() - 1.0) < 1e-12; });
}

// Smallest distance between two samples facing the same way (normals less than 90° apart).
double minSameFacingDistance(const PointShell& s)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j)
            if (s.normals[i].dot(s.normals[j]) > 0.0)
                best = std::min(best, (s.points[i] - s.points[j]).norm());
    return best;
}

double meanNearestNeighbour(const PointShell& s)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < s.size(); ++j)
            if (j != i)
                best = std::min(best, (s.points[i] - s.points[j]).norm());
        sum += best;
    }
    return sum / static_cast<double>(s.size());
}

TriangleMesh flippedEvery(TriangleMesh m, int k)
{
    for (std::size_t t = 0; t < m.triangles.size(); t += static_cast<std::size_t>(k))
        std::swap(m.triangles[t][1], m.triangles[t][2]);
    return m;
}

} // namespace

class TestPointShell : public QObject {
    Q_OBJECT
private slots:
    void boxShellOnFacesWithInwardNormals();
    void rectangleShellIsPlanar();
    void sphereShellIsEven();
    void cylinderShellCoversSideAndCaps();
    void primitiveCounts_data();
    void primitiveCounts();
    void primitiveCapGrowsSpacing();
    void meshShellOnSurfaceWithInwardNormals();
    void meshShellKeepsSpacing();
    void meshShellCoversSurface();
    void meshShellIsDeterministic();
    void meshShellIgnoresWinding_data();
    void meshShellIgnoresWinding();
    void meshShellCapGrowsSpacing();
    void meshShellDropsSamplesInsideOtherPieces();
    void orientOutwardRepairsMixedWinding();
    void weldClosesSeams();
    void insideClosedMeshByParity();
};

void TestPointShell::boxShellOnFacesWithInwardNormals()
{
    const Vec3 size(0.1, 0.2, 0.3);
    const PointShell s = sampleBoxSurface(size, 0.02, 100000);
    QVERIFY(s.size() > 0);
    QCOMPARE(s.normals.size(), s.size());
    QVERIFY(allUnit(s));
    for (std::size_t i = 0; i < s.size(); ++i) {
        QVERIFY(boxSurfaceDistance(size, s.points[i]) < 1e-12);
        QVERIFY((s.normals[i] - boxInwardNormal(size, s.points[i])).norm() < 1e-12);
    }
}

void TestPointShell::rectangleShellIsPlanar()
{
    const PointShell s = sampleRectangleSides(0.5, 1.0, 0.01, 100000);
    QCOMPARE(s.size(), std::size_t(300));
    QVERIFY(allUnit(s));
    for (std::size_t i = 0; i < s.size(); ++i) {
        QCOMPARE(s.points[i].z(), 0.0);
        QCOMPARE(s.normals[i].z(), 0.0);
        QVERIFY(boxSurfaceDistance(Vec3(0.5, 1.0, 1.0), s.points[i]) < 1e-12);
        // The inward normal points from the side toward the centre.
        QVERIFY(s.normals[i].dot(-s.points[i]) > 0.0);
    }
}

void TestPointShell::sphereShellIsEven()
{
    const double r = 0.02, spacing = 0.002;
    const PointShell s = sampleSphereSurface(r, spacing, 100000);
    QVERIFY(allUnit(s));
    for (std::size_t i = 0; i < s.size(); ++i) {
        QVERIFY(std::abs(s.points[i].norm() - r) < 1e-15);
        QVERIFY((s.normals[i] + s.points[i] / r).norm() < 1e-12);
    }
    // A Fibonacci lattice of one point per spacing² has neighbours about 1.07 spacing apart.
    const double nn = meanNearestNeighbour(s);
    QVERIFY2(nn > 0.9 * spacing && nn < 1.2 * spacing, qPrintable(QString::number(nn)));
    // No hemisphere is favoured.
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : s.points)
        centroid += p;
    QVERIFY((centroid / static_cast<double>(s.size())).norm() < 1e-3 * r);
}

void TestPointShell::cylinderShellCoversSideAndCaps()
{
    const double r = 0.01, length = 0.04;
    const PointShell s = sampleCylinderSurface(r, length, 0.005, 100000);
    QVERIFY(allUnit(s));
    std::size_t side = 0, top = 0, bottom = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec3& p = s.points[i];
        const Vec3& n = s.normals[i];
        if (std::abs(std::abs(p.z()) - 0.5 * length) < 1e-15) {
            QVERIFY(std::hypot(p.x(), p.y()) < r);
            QCOMPARE(n.z(), p.z() > 0 ? -1.0 : 1.0);
            (p.z() > 0 ? top : bottom) += 1;
        } else {
            QVERIFY(std::abs(std::hypot(p.x(), p.y()) - r) < 1e-15);
            QVERIFY(std::abs(p.z()) < 0.5 * length);
            QVERIFY((n + Vec3(p.x(), p.y(), 0.0) / r).norm() < 1e-12);
            ++side;
        }
    }
    QCOMPARE(side, std::size_t(8 * 13));
    QCOMPARE(top, std::size_t(12));
    QCOMPARE(bottom, top);
}

void TestPointShell::primitiveCounts_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<double>("spacing");
    QTest::addColumn<int>("count");
    // Box 0.1 × 0.2 × 0.3 at 0.05: 2 (2·4 + 4·6 + 2·6) cells.
    QTest::newRow("box") << 0 << 0.05 << 88;
    // Rectangle 0.5 × 1 at 0.01: 2 (50 + 100) along the sides.
    QTest::newRow("rectangle") << 1 << 0.01 << 300;
    // Sphere r = 0.02 at 0.004: 4π r² / s² = 314.16.
    QTest::newRow("sphere") << 2 << 0.004 << 314;
    // A primitive smaller than the spacing still gets samples on every face.
    QTest::newRow("tiny box") << 0 << 1.0 << 6;
    QTest::newRow("tiny sphere") << 2 << 1.0 << 12;
}

void TestPointShell::primitiveCounts()
{
    QFETCH(int, kind);
    QFETCH(double, spacing);
    QFETCH(int, count);
    PointShell s;
    if (kind == 0)
        s = sampleBoxSurface(Vec3(0.1, 0.2, 0.3), spacing, 100000);
    else if (kind == 1)
        s = sampleRectangleSides(0.5, 1.0, spacing, 100000);
    else
        s = sampleSphereSurface(0.02, spacing, 100000);
    QCOMPARE(int(s.size()), count);
    QCOMPARE(s.spacing, spacing);
    QVERIFY(!s.capped);
}

void TestPointShell::primitiveCapGrowsSpacing()
{
    const std::size_t cap = 500;
    const PointShell sphere = sampleSphereSurface(0.1, 0.001, cap);
    QVERIFY(sphere.size() <= cap);
    QVERIFY(sphere.size() > cap * 8 / 10);
    QVERIFY(sphere.capped);
    QVERIFY(sphere.spacing > 0.001);
    const PointShell box = sampleBoxSurface(Vec3(0.1, 0.1, 0.1), 0.001, cap);
    QVERIFY(box.size() <= cap);
    QVERIFY(box.capped);
    const PointShell cylinder = sampleCylinderSurface(0.05, 0.2, 0.001, cap);
    QVERIFY(cylinder.size() <= cap);
    QVERIFY(cylinder.capped);
}

void TestPointShell::meshShellOnSurfaceWithInwardNormals()
{
    const Vec3 size(0.1, 0.2, 0.3);
    const PointShell s = sampleMeshSurface(boxSurface(size), 0.01, 100000);
    QVERIFY(s.size() > 0);
    QVERIFY(allUnit(s));
    for (std::size_t i = 0; i < s.size(); ++i) {
        QVERIFY(boxSurfaceDistance(size, s.points[i]) < 1e-12);
        QVERIFY((s.normals[i] - boxInwardNormal(size, s.points[i])).norm() < 1e-12);
    }
    // Area 0.22 m² at about 0.7 samples per spacing².
    const double perArea = static_cast<double>(s.size()) / (0.22 / (0.01 * 0.01));
    QVERIFY2(perArea > 0.5 && perArea < 0.9, qPrintable(QString::number(perArea)));
}

void TestPointShell::meshShellKeepsSpacing()
{
    const double spacing = 0.01;
    const PointShell s = sampleMeshSurface(boxSurface(Vec3(0.1, 0.1, 0.1)), spacing, 100000);
    QVERIFY(minSameFacingDistance(s) >= spacing);
    const double nn = meanNearestNeighbour(s);
    QVERIFY2(nn > spacing * 0.9 && nn < spacing * 1.6, qPrintable(QString::number(nn)));
}

void TestPointShell::meshShellCoversSurface()
{
    // Every point of a face has a sample within twice the spacing: no holes in the shell.
    const double spacing = 0.01;
    const PointShell s = sampleMeshSurface(boxSurface(Vec3(0.1, 0.1, 0.1)), spacing, 100000);
    double worst = 0.0;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j) {
            const Vec3 q(-0.05 + 0.005 * i, -0.05 + 0.005 * j, 0.05);
            double best = std::numeric_limits<double>::infinity();
            for (const Vec3& p : s.points)
                best = std::min(best, (p - q).norm());
            worst = std::max(worst, best);
        }
    QVERIFY2(worst < 2.0 * spacing, qPrintable(QString::number(worst)));
}

void TestPointShell::meshShellIsDeterministic()
{
    const TriangleMesh mesh = sphereSurface(0.05, 24);
    const PointShell a = sampleMeshSurface(mesh, 0.005, 100000);
    const PointShell b = sampleMeshSurface(mesh, 0.005, 100000);
    QCOMPARE(a.size(), b.size());
    QVERIFY(a.points == b.points);
    QVERIFY(a.normals == b.normals);
}

void TestPointShell::meshShellIgnoresWinding_data()
{
    QTest::addColumn<int>("flipEvery");
    QTest::newRow("consistent") << 0;
    QTest::newRow("all inverted") << 1;
    QTest::newRow("every second inverted") << 2;
    QTest::newRow("every third inverted") << 3;
}

void TestPointShell::meshShellIgnoresWinding()
{
    QFETCH(int, flipEvery);
    const Vec3 size(0.1, 0.2, 0.3);
    TriangleMesh mesh = boxSurface(size);
    if (flipEvery > 0)
        mesh = flippedEvery(mesh, flipEvery);
    const PointShell s = sampleMeshSurface(mesh, 0.02, 100000);
    QVERIFY(s.size() > 0);
    for (std::size_t i = 0; i < s.size(); ++i)
        QVERIFY((s.normals[i] - boxInwardNormal(size, s.points[i])).norm() < 1e-12);
}

void TestPointShell::meshShellCapGrowsSpacing()
{
    const std::size_t cap = 1000;
    const PointShell s = sampleMeshSurface(boxSurface(Vec3(0.1, 0.2, 0.3)), 0.001, cap);
    QVERIFY(s.size() <= cap);
    QVERIFY2(s.size() > cap / 2, qPrintable(QString::number(s.size())));
    QVERIFY(s.capped);
    QVERIFY(s.spacing > 0.001);
    QVERIFY(minSameFacingDistance(s) >= s.spacing);
}

void TestPointShell::meshShellDropsSamplesInsideOtherPieces()
{
    // Two overlapping cubes, as a convex decomposition would give: the part of each cube's surface
    // inside the other is not on the object.
    TriangleMesh a = boxSurface(Vec3(0.1, 0.1, 0.1));
    TriangleMesh b = a.transformed(Pose(Eigen::Translation3d(0.05, 0.0, 0.0)));
    TriangleMesh both = a;
    both.append(b);
    const PointShell s = sampleMeshSurface(both, 0.01, 100000);
    QVERIFY(s.size() > 0);
    std::size_t onUnion = 0;
    for (const Vec3& p : s.points) {
        const bool insideA = (p.cwiseAbs().array() < 0.05 - 1e-9).all();
        const bool insideB = ((p - Vec3(0.05, 0, 0)).cwiseAbs().array() < 0.05 - 1e-9).all();
        QVERIFY(!insideA && !insideB);
        onUnion += boxSurfaceDistance(Vec3(0.15, 0.1, 0.1), p - Vec3(0.025, 0, 0)) < 1e-12 ? 1 : 0;
    }
    QCOMPARE(onUnion, s.size());
    // Where both cubes share a face plane (bottom, top, front, back), that face keeps its samples.
    const auto sharedBottom = std::count_if(s.points.begin(), s.points.end(), [](const Vec3& p) {
        return std::abs(p.z() + 0.05) < 1e-12 && p.x() > 0.005 && p.x() < 0.045;
    });
    QVERIFY(sharedBottom > 5);
}

void TestPointShell::orientOutwardRepairsMixedWinding()
{
    TriangleMesh mesh = flippedEvery(boxSurface(Vec3(0.1, 0.2, 0.3)), 3);
    QVERIFY(std::abs(mesh.signedVolume() - 0.006) > 1e-6);
    const std::size_t flipped = orientOutward(mesh);
    QCOMPARE(flipped, std::size_t(4)); // every third of 12 triangles
    QVERIFY(std::abs(mesh.signedVolume() - 0.006) < 1e-15);
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Vec3 a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Vec3 n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
        const Vec3 centre = (a + mesh.vertices[static_cast<std::size_t>(t[1])] + mesh.vertices[static_cast<std::size_t>(t[2])]) / 3.0;
        QVERIFY(n.dot(centre) > 0.0);
    }
}

void TestPointShell::weldClosesSeams()
{
    // A box whose faces each have their own vertices, as textured meshes split them at seams.
    const TriangleMesh box = boxSurface(Vec3(0.1, 0.1, 0.1));
    TriangleMesh split;
    for (const Eigen::Vector3i& t : box.triangles) {
        const int base = static_cast<int>(split.vertices.size());
        for (int k = 0; k < 3; ++k)
            split.vertices.push_back(box.vertices[static_cast<std::size_t>(t[k])]);
        split.triangles.emplace_back(base, base + 1, base + 2);
    }
    QCOMPARE(split.boundaryOrNonManifoldEdges(), std::size_t(36));
    MeshRepairReport report;
    const TriangleMesh repaired = repairObjectMesh(split, report);
    QVERIFY(report.closed());
    QCOMPARE(report.weldedVertices, std::size_t(36 - 8));
    QCOMPARE(repaired.vertices.size(), std::size_t(8));
    QCOMPARE(report.pieces, std::size_t(1));
    QVERIFY(std::abs(report.volume - 0.001) < 1e-15);
}

void TestPointShell::insideClosedMeshByParity()
{
    const TriangleMesh box = boxSurface(Vec3(0.1, 0.2, 0.3));
    QVERIFY(insideClosedMesh(box, Vec3::Zero()));
    QVERIFY(insideClosedMesh(box, Vec3(0.049, 0.099, 0.149)));
    QVERIFY(!insideClosedMesh(box, Vec3(0.051, 0.0, 0.0)));
    QVERIFY(!insideClosedMesh(box, Vec3(0.0, 0.0, -0.2)));
}

QTEST_APPLESS_MAIN(TestPointShell)
#include "tst_point_shell.moc"
