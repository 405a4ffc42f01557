#pragma once

// Contacts and the linearised Coulomb friction cone (method.md, "The four penalties", item 3).

#include "core/geometry/pose.h"

#include <span>
#include <vector>

namespace dexplan {

/// A point contact: the point and the INWARD unit normal of the object surface, in one frame
/// (O, relative to the CM, for grasp quality; H for contact forces).
struct Contact {
    Vec3 p = Vec3::Zero(); ///< contact point, m
    Vec3 n = Vec3::UnitX(); ///< inward unit normal (pointing into the object)
};

/// The friction model shared by grasp quality and contact forces.
struct FrictionModel {
    double mu = 0.5;         ///< Coulomb friction coefficient μ (≥ 0)
    int edges = 8;           ///< s, cone edges in space (planar: always 2)
    double torqueScale = 1;  ///< ρ, m: the torque part of a primitive wrench is divided by ρ (> 0)
    bool planar = false;     ///< wrench space (fx, fy, τz) and contacts in the x–y plane
};

/// Number of cone edges the model gives each contact: 2 when planar, else max(edges, 0).
int frictionConeEdgeCount(const FrictionModel& model);

/// Unit edge directions of the linearised friction cone at one contact (method.md: f_l = unit(n + μ(cos φ_l t1 + sin φ_l t2)),
/// φ_l = 2πl/s, t1 = unit(n × a) with a the axis of x,y,z with the smallest |n·a| (first on a tie), t2 = n × t1;
/// planar: unit(n ± μ t), t = ẑ × n, in that order: +, −). n is normalised first.
std::vector<Vec3> frictionConeEdges(const Vec3& n, const FrictionModel& model);

/// The same edges written into out, which must hold frictionConeEdgeCount(model) vectors (no allocation).
void frictionConeEdges(const Vec3& n, const FrictionModel& model, std::span<Vec3> out);

} // namespace dexplan
