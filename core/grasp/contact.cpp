#include "core/grasp/contact.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace dexplan {

int frictionConeEdgeCount(const FrictionModel& model)
{
    if (model.planar)
        return 2;
    return model.edges > 0 ? model.edges : 0;
}

void frictionConeEdges(const Vec3& n, const FrictionModel& model, std::span<Vec3> out)
{
    const int count = frictionConeEdgeCount(model);
    assert(out.size() >= static_cast<std::size_t>(count));
    const Vec3 unitN = n.normalized();
    if (model.planar) {
        const Vec3 t = Vec3::UnitZ().cross(unitN);
        out[0] = (unitN + model.mu * t).normalized();
        out[1] = (unitN - model.mu * t).normalized();
        return;
    }
    // The axis least aligned with n; on a tie the first of x, y, z (strict comparison).
    int axis = 0;
    for (int k = 1; k < 3; ++k) {
        if (std::abs(unitN[k]) < std::abs(unitN[axis]))
            axis = k;
    }
    const Vec3 t1 = unitN.cross(Vec3::Unit(axis)).normalized();
    const Vec3 t2 = unitN.cross(t1);
    for (int l = 0; l < count; ++l) {
        const double phi = 2.0 * std::numbers::pi * l / count;
        out[static_cast<std::size_t>(l)] =
            (unitN + model.mu * (std::cos(phi) * t1 + std::sin(phi) * t2)).normalized();
    }
}

std::vector<Vec3> frictionConeEdges(const Vec3& n, const FrictionModel& model)
{
    std::vector<Vec3> edges(static_cast<std::size_t>(frictionConeEdgeCount(model)));
    frictionConeEdges(n, model, edges);
    return edges;
}

} // namespace dexplan
