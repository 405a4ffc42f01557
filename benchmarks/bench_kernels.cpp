// Kernel costs: IK per query, ε per grasp, collision per via point, contact forces per grasp.

#include "core/collision/hand_collision.h"
#include "core/grasp/contact_forces.h"
#include "core/grasp/grasp_quality.h"
#include "core/kinematics/finger_kinematics.h"
#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"

#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <cmath>
#include <random>

using namespace dexplan;

namespace {

const HandModel& hand(const char* name)
{
    static std::map<std::string, HandModel> hands;
    auto it = hands.find(name);
    if (it == hands.end()) {
        const auto path = std::filesystem::path(DEXPLAN_SAMPLES_DIR) / "hands" / name / (std::string(name) + ".profile.json");
        auto h = HandModel::load(path);
        if (!h) {
            std::fprintf(stderr, "%s\n", h.error().toString().c_str());
            std::abort();
        }
        it = hands.emplace(name, std::move(*h)).first;
    }
    return it->second;
}

Eigen::VectorXd randomQ(const Finger& f, std::mt19937& rng)
{
    Eigen::VectorXd q(f.dofCount());
    for (int j = 0; j < f.dofCount(); ++j) {
        std::uniform_real_distribution<double> u(f.dofs[static_cast<std::size_t>(j)].lower, f.dofs[static_cast<std::size_t>(j)].upper);
        q[j] = u(rng);
    }
    return q;
}

void ikPerQuery(benchmark::State& state, const char* handName)
{
    const Finger& f = hand(handName).fingers()[1];
    std::mt19937 rng(7);
    std::vector<Vec3> targets;
    std::vector<Eigen::VectorXd> seeds;
    for (int i = 0; i < 256; ++i) {
        const Eigen::VectorXd q = randomQ(f, rng);
        targets.push_back(fingertip(f, q).center);
        // A seed nearby, as the map's nearest sample would give.
        seeds.push_back((q + 0.05 * Eigen::VectorXd::Ones(q.size())).cwiseMin(f.upper()).cwiseMax(f.lower()));
    }
    std::size_t i = 0;
    int converged = 0;
    for (auto _ : state) {
        const IkResult r = solveFingertipIk(f, targets[i], seeds[i]);
        converged += r.converged;
        benchmark::DoNotOptimize(r.q.data());
        i = (i + 1) % targets.size();
    }
    state.counters["converged"] = double(converged) / double(state.iterations());
}
BENCHMARK_CAPTURE(ikPerQuery, planar2d, "planar2d");
BENCHMARK_CAPTURE(ikPerQuery, dlr_hit2, "dlr_hit2");

void qualityPerGrasp(benchmark::State& state, bool planar)
{
    std::vector<Contact> contacts;
    FrictionModel model;
    model.mu = 0.5;
    model.planar = planar;
    model.edges = planar ? 2 : 8;
    model.torqueScale = planar ? 0.5 : 0.02;
    if (planar) {
        contacts = {{Vec3(-0.25, 0.1, 0), Vec3(1, 0, 0)}, {Vec3(0.25, -0.1, 0), Vec3(-1, 0, 0)}};
    } else {
        for (int k = 0; k < 3; ++k) {
            const double a = 2 * M_PI * k / 3 + 0.1;
            const Vec3 p(0.02 * std::cos(a), 0.02 * std::sin(a), 0.003 * k);
            contacts.push_back({p, -p.normalized()});
        }
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(graspQuality(contacts, model).epsilon);
}
BENCHMARK_CAPTURE(qualityPerGrasp, planar_2_contacts, true);
BENCHMARK_CAPTURE(qualityPerGrasp, spatial_3_contacts_8_edges, false);

void forcesPerGrasp(benchmark::State& state, bool friction)
{
    ForceProblem p;
    p.friction.mu = 0.5;
    p.friction.edges = 8;
    p.forceExt = Vec3(0, 0, -0.8);
    for (int k = 0; k < 3; ++k) {
        const double a = 2 * M_PI * k / 3;
        const Vec3 x(0.02 * std::cos(a), 0.02 * std::sin(a), 0.0);
        p.p.push_back(x);
        p.n.push_back(-x.normalized());
        p.J.push_back(Eigen::MatrixXd::Random(3, 3) * 0.05);
        p.tauMax.push_back(Eigen::VectorXd::Constant(3, 2.4));
    }
    for (auto _ : state) {
        const ForceSolution s = friction ? solveFrictionForces(p) : solveMinNormForces(p);
        benchmark::DoNotOptimize(s.ratio.data());
    }
}
BENCHMARK_CAPTURE(forcesPerGrasp, min_norm, false);
BENCHMARK_CAPTURE(forcesPerGrasp, friction_lp, true);

void collisionPerViaPoint(benchmark::State& state)
{
    const HandModel& h = hand("dlr_hit2");
    const HandCollisionModel collision = HandCollisionModel::build(h);
    ObjectSpec spec;
    spec.kind = ObjectKind::Sphere;
    spec.radius = 0.02;
    spec.mass = 0.08;
    auto object = ObjectModel::create(spec);
    if (!object)
        std::abort();
    const auto geometry = object->collisionGeometry();
    std::mt19937 rng(3);
    std::vector<std::vector<Pose>> poses;
    for (int i = 0; i < 3; ++i)
        poses.push_back(linkPoses(h.fingers()[static_cast<std::size_t>(i)], randomQ(h.fingers()[static_cast<std::size_t>(i)], rng)));
    const Pose X_HO = makePose(Vec3(0.05, 0.05, 0.18));
    for (auto _ : state) {
        // One via point of a three-finger candidate: palm, each finger against the object, finger pairs.
        bool hit = collision.palmVsObject(*geometry, X_HO).has_value();
        for (int i = 0; i < 3; ++i) {
            const FingertipState tip = fingertip(h.fingers()[static_cast<std::size_t>(i)], h.fingers()[static_cast<std::size_t>(i)].middle());
            hit |= collision.fingerVsObject(i, poses[static_cast<std::size_t>(i)], *geometry, X_HO, tip.center, 0.011, 1e-4).has_value();
        }
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j)
                hit |= collision.fingerVsFinger(i, poses[static_cast<std::size_t>(i)], j, poses[static_cast<std::size_t>(j)]).has_value();
        benchmark::DoNotOptimize(hit);
    }
}
BENCHMARK(collisionPerViaPoint);

} // namespace

BENCHMARK_MAIN();
