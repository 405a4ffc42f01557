#include "widgets/scene/coin_nodes.h"

#include "widgets/plots/heat_map_widget.h"

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoIndexedLineSet.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoPointSet.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoTransform.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace dexplan::ui {

SbVec3f toSb(const Vec3& v)
{
    return {float(v.x()), float(v.y()), float(v.z())};
}

Vec3 fromSb(const SbVec3f& v)
{
    return {double(v[0]), double(v[1]), double(v[2])};
}

SbRotation toSbRotation(const Mat3& R)
{
    const Eigen::Quaterniond q(R);
    return SbRotation(float(q.x()), float(q.y()), float(q.z()), float(q.w()));
}

SbColor toSbColor(const QColor& colour)
{
    return {float(colour.redF()), float(colour.greenF()), float(colour.blueF())};
}

std::string coinName(std::string_view tag)
{
    std::string name;
    name.reserve(tag.size() + 1);
    for (const char ch : tag) {
        const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
        name += ok ? ch : '_';
    }
    if (!name.empty() && name.front() >= '0' && name.front() <= '9')
        name.insert(name.begin(), '_');
    return name;
}

void setTag(SoNode* node, std::string_view tag)
{
    node->setName(SbName(coinName(tag).c_str()));
}

SoTransform* makeTransform(const Pose& X)
{
    auto* transform = new SoTransform;
    setPose(transform, X);
    return transform;
}

void setPose(SoTransform* transform, const Pose& X)
{
    transform->translation.setValue(toSb(X.translation()));
    transform->rotation.setValue(toSbRotation(X.linear()));
}

SoMaterial* makeMaterial(const QColor& colour, float shininess)
{
    auto* material = new SoMaterial;
    material->diffuseColor.setValue(toSbColor(colour));
    material->ambientColor.setValue(toSbColor(colour) * 0.35f);
    material->specularColor.setValue(0.25f, 0.25f, 0.25f);
    material->shininess.setValue(shininess);
    material->transparency.setValue(float(1.0 - colour.alphaF()));
    return material;
}

SoSeparator* makeMesh(const TriangleMesh& mesh, const QColor& colour)
{
    auto* root = new SoSeparator;
    root->addChild(makeMaterial(colour));
    auto* hints = new SoShapeHints;
    hints->vertexOrdering = SoShapeHints::COUNTERCLOCKWISE;
    hints->shapeType = SoShapeHints::UNKNOWN_SHAPE_TYPE; // two-sided lighting
    hints->creaseAngle = float(40.0 * M_PI / 180.0);
    root->addChild(hints);
    auto* coords = new SoCoordinate3;
    coords->point.setNum(int(mesh.vertices.size()));
    SbVec3f* points = coords->point.startEditing();
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        points[i] = toSb(mesh.vertices[i]);
    coords->point.finishEditing();
    root->addChild(coords);
    auto* faces = new SoIndexedFaceSet;
    faces->coordIndex.setNum(int(mesh.triangles.size() * 4));
    int32_t* index = faces->coordIndex.startEditing();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        index[4 * t + 0] = mesh.triangles[t][0];
        index[4 * t + 1] = mesh.triangles[t][1];
        index[4 * t + 2] = mesh.triangles[t][2];
        index[4 * t + 3] = SO_END_FACE_INDEX;
    }
    faces->coordIndex.finishEditing();
    root->addChild(faces);
    return root;
}

SoSeparator* makeSphere(const Vec3& p, double radius, const QColor& colour)
{
    auto* root = new SoSeparator;
    root->addChild(makeMaterial(colour, 0.6f));
    root->addChild(makeTransform(Pose(Eigen::Translation3d(p))));
    auto* sphere = new SoSphere;
    sphere->radius = float(radius);
    root->addChild(sphere);
    return root;
}

namespace {

// A transform putting a y-aligned Coin primitive (cylinder, cone) centred at `centre` along `axis`.
SoTransform* alongY(const Vec3& centre, const Vec3& axis)
{
    auto* transform = new SoTransform;
    transform->translation.setValue(toSb(centre));
    if (axis.norm() > 0)
        transform->rotation.setValue(SbRotation(SbVec3f(0, 1, 0), toSb(axis.normalized())));
    return transform;
}

SoSeparator* unlit(const QColor& colour)
{
    auto* root = new SoSeparator;
    auto* model = new SoLightModel;
    model->model = SoLightModel::BASE_COLOR;
    root->addChild(model);
    auto* base = new SoBaseColor;
    base->rgb.setValue(toSbColor(colour));
    root->addChild(base);
    return root;
}

} // namespace

SoSeparator* makeCylinder(const Vec3& a, const Vec3& b, double radius, const QColor& colour)
{
    auto* root = new SoSeparator;
    root->addChild(makeMaterial(colour));
    root->addChild(alongY((a + b) / 2, b - a));
    auto* cylinder = new SoCylinder;
    cylinder->radius = float(radius);
    cylinder->height = float((b - a).norm());
    root->addChild(cylinder);
    return root;
}

SoSeparator* makeArrow(const Vec3& from, const Vec3& vector, double radius, const QColor& colour)
{
    auto* root = new SoSeparator;
    const double length = vector.norm();
    if (length <= 0)
        return root;
    const Vec3 axis = vector / length;
    const double headLength = std::min(length * 0.35, radius * 6.0);
    const Vec3 headBase = from + axis * (length - headLength);
    root->addChild(makeMaterial(colour, 0.5f));
    auto* shaft = new SoSeparator;
    shaft->addChild(alongY((from + headBase) / 2, axis));
    auto* cylinder = new SoCylinder;
    cylinder->radius = float(radius);
    cylinder->height = float((headBase - from).norm());
    shaft->addChild(cylinder);
    root->addChild(shaft);
    auto* head = new SoSeparator;
    head->addChild(alongY(headBase + axis * (headLength / 2), axis));
    auto* cone = new SoCone;
    cone->bottomRadius = float(radius * 2.5);
    cone->height = float(headLength);
    head->addChild(cone);
    root->addChild(head);
    return root;
}

SoSeparator* makeCone(const Vec3& apex, const Vec3& axis, double halfAngle, double height, const QColor& colour)
{
    auto* root = new SoSeparator;
    root->addChild(makeMaterial(colour, 0.2f));
    auto* hints = new SoShapeHints;
    hints->vertexOrdering = SoShapeHints::COUNTERCLOCKWISE;
    hints->shapeType = SoShapeHints::UNKNOWN_SHAPE_TYPE;
    root->addChild(hints);
    const Vec3 a = axis.normalized();
    root->addChild(alongY(apex - a * (height / 2), a));
    auto* cone = new SoCone;
    cone->parts = SoCone::SIDES;
    cone->bottomRadius = float(height * std::tan(halfAngle));
    cone->height = float(height);
    root->addChild(cone);
    return root;
}

SoSeparator* makePolyline(const std::vector<Vec3>& points, const QColor& colour, float width)
{
    SoSeparator* root = unlit(colour);
    auto* style = new SoDrawStyle;
    style->lineWidth = width;
    root->addChild(style);
    auto* coords = new SoCoordinate3;
    coords->point.setNum(int(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
        coords->point.set1Value(int(i), toSb(points[i]));
    root->addChild(coords);
    auto* line = new SoLineSet;
    line->numVertices.setValue(int(points.size()));
    root->addChild(line);
    return root;
}

SoSeparator* makePoints(const std::vector<Vec3>& points, const std::vector<QColor>& colours, float size)
{
    SoSeparator* root = unlit(colours.empty() ? QColor(Qt::black) : colours.front());
    auto* style = new SoDrawStyle;
    style->pointSize = size;
    root->addChild(style);
    if (colours.size() == points.size() && points.size() > 1) {
        auto* base = new SoBaseColor;
        base->rgb.setNum(int(points.size()));
        SbColor* rgb = base->rgb.startEditing();
        for (std::size_t i = 0; i < points.size(); ++i)
            rgb[i] = toSbColor(colours[i]);
        base->rgb.finishEditing();
        root->addChild(base);
        auto* binding = new SoMaterialBinding;
        binding->value = SoMaterialBinding::PER_VERTEX;
        root->addChild(binding);
    }
    auto* coords = new SoCoordinate3;
    coords->point.setNum(int(points.size()));
    SbVec3f* p = coords->point.startEditing();
    for (std::size_t i = 0; i < points.size(); ++i)
        p[i] = toSb(points[i]);
    coords->point.finishEditing();
    root->addChild(coords);
    auto* set = new SoPointSet;
    set->numPoints = int(points.size());
    root->addChild(set);
    return root;
}

SoSeparator* makeSegments(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const QColor& colour,
                          float width)
{
    SoSeparator* root = unlit(colour);
    auto* style = new SoDrawStyle;
    style->lineWidth = width;
    root->addChild(style);
    const std::size_t n = std::min(a.size(), b.size());
    auto* coords = new SoCoordinate3;
    coords->point.setNum(int(2 * n));
    SbVec3f* p = coords->point.startEditing();
    for (std::size_t i = 0; i < n; ++i) {
        p[2 * i] = toSb(a[i]);
        p[2 * i + 1] = toSb(b[i]);
    }
    coords->point.finishEditing();
    root->addChild(coords);
    auto* lines = new SoLineSet;
    lines->numVertices.setNum(int(n));
    int32_t* counts = lines->numVertices.startEditing();
    for (std::size_t i = 0; i < n; ++i)
        counts[i] = 2;
    lines->numVertices.finishEditing();
    root->addChild(lines);
    return root;
}

SoSeparator* makeBox(const Vec3& lo, const Vec3& hi, const QColor& colour, float edgeWidth)
{
    auto* root = new SoSeparator;
    const Vec3 size = (hi - lo).cwiseMax(Vec3::Constant(1e-6));
    auto* faces = new SoSeparator;
    QColor translucent = colour;
    translucent.setAlphaF(0.12f);
    faces->addChild(makeMaterial(translucent, 0.0f));
    faces->addChild(makeTransform(Pose(Eigen::Translation3d((lo + hi) / 2))));
    auto* cube = new SoCube;
    cube->width = float(size.x());
    cube->height = float(size.y());
    cube->depth = float(size.z());
    faces->addChild(cube);
    root->addChild(faces);
    // The twelve edges.
    std::vector<Vec3> a, b;
    for (int axis = 0; axis < 3; ++axis) {
        for (int k = 0; k < 4; ++k) {
            Vec3 p = lo;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            if (k & 1)
                p[u] = hi[u];
            if (k & 2)
                p[v] = hi[v];
            Vec3 q = p;
            q[axis] = hi[axis];
            a.push_back(p);
            b.push_back(q);
        }
    }
    root->addChild(makeSegments(a, b, colour.darker(140), edgeWidth));
    return root;
}

SoSeparator* makeTriad(const Pose& X, double length)
{
    auto* root = new SoSeparator;
    const Vec3 o = X.translation();
    const double r = length * 0.04;
    root->addChild(makeArrow(o, X.linear().col(0) * length, r, QColor(220, 50, 47)));
    root->addChild(makeArrow(o, X.linear().col(1) * length, r, QColor(60, 170, 60)));
    root->addChild(makeArrow(o, X.linear().col(2) * length, r, QColor(38, 110, 210)));
    return root;
}

QColor penaltyColour(double value, double lo, double hi)
{
    const double t = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.0;
    // The heat map's colour bar, so that the view and the plot read alike.
    return HeatMapWidget::colorAt(t);
}

QColor fingerColour(int finger)
{
    static const QColor palette[] = {
        QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44), QColor(214, 39, 40),
        QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(23, 190, 207),
    };
    const int n = int(std::size(palette));
    return palette[((finger % n) + n) % n];
}

} // namespace dexplan::ui
