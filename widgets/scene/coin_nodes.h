#pragma once

// Small builders of Coin nodes from core geometry. Every function returns a new node with a
// reference count of zero (the caller adds it to a group or refs it). Positions are in metres.

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"

#include <Inventor/SbColor.h>
#include <Inventor/SbLinear.h>

#include <QColor>

#include <string_view>
#include <vector>

class SoNode;
class SoSeparator;
class SoTransform;
class SoMaterial;

namespace dexplan::ui {

SbVec3f toSb(const Vec3& v);
Vec3 fromSb(const SbVec3f& v);
SbRotation toSbRotation(const Mat3& R);
SbColor toSbColor(const QColor& colour);

/// Names a node for picking: the tag is made a valid Coin name (letters, digits, '_').
void setTag(SoNode* node, std::string_view tag);

/// The tag as setTag() stores it.
std::string coinName(std::string_view tag);

/// A transform node holding a pose (rotation, then translation).
SoTransform* makeTransform(const Pose& X);

/// Sets a transform node to a pose.
void setPose(SoTransform* transform, const Pose& X);

/// A material of one diffuse colour (alpha below 1 is transparency), with a little specular.
SoMaterial* makeMaterial(const QColor& colour, float shininess = 0.3f);

/// A triangle mesh as an indexed face set with smooth shading below 40° creases; drawn two-sided
/// so that meshes of either winding look right.
SoSeparator* makeMesh(const TriangleMesh& mesh, const QColor& colour);

/// A sphere at p.
SoSeparator* makeSphere(const Vec3& p, double radius, const QColor& colour);

/// A cylinder from a to b.
SoSeparator* makeCylinder(const Vec3& a, const Vec3& b, double radius, const QColor& colour);

/// An arrow from `from` along `vector` (its length is the arrow's length), shaft radius r.
SoSeparator* makeArrow(const Vec3& from, const Vec3& vector, double radius, const QColor& colour);

/// A cone with its apex at `apex`, axis along the unit `axis` (pointing from base to apex),
/// half-angle `halfAngle` (rad) and the given height; open base, translucent.
SoSeparator* makeCone(const Vec3& apex, const Vec3& axis, double halfAngle, double height, const QColor& colour);

/// An unlit polyline through points.
SoSeparator* makePolyline(const std::vector<Vec3>& points, const QColor& colour, float width);

/// Unlit points, one colour each (colours.size() == points.size()) or one for all.
SoSeparator* makePoints(const std::vector<Vec3>& points, const std::vector<QColor>& colours, float size);

/// Unlit line segments a[i]–b[i].
SoSeparator* makeSegments(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const QColor& colour,
                          float width);

/// An axis-aligned box from lo to hi: translucent faces and opaque edges.
SoSeparator* makeBox(const Vec3& lo, const Vec3& hi, const QColor& colour, float edgeWidth);

/// A frame triad (x red, y green, z blue) of the given axis length at pose X.
SoSeparator* makeTriad(const Pose& X, double length);

/// Colour for a penalty value in [lo, hi] on the heat map's colour bar (lo is best).
QColor penaltyColour(double value, double lo, double hi);

/// A distinct colour per finger index.
QColor fingerColour(int finger);

} // namespace dexplan::ui
