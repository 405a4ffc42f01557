#include "core/grasp/grasp_quality.h"

#include "core/grasp/wrench_hull.h"

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace dexplan {

namespace {

constexpr int kMaxEdges = 64;

// Column-major dim × count wrenches, point after point: the layout Qhull reads.
using WrenchMap = Eigen::Map<Eigen::MatrixXd>;

bool validModel(const FrictionModel& model)
{
    return std::isfinite(model.mu) && model.mu >= 0.0 && std::isfinite(model.torqueScale)
        && model.torqueScale > 0.0;
}

// Writes the primitive wrenches into out (dim × count, column-major). Returns false if any
// is not finite.
bool fillWrenches(std::span<const Contact> contacts, const FrictionModel& model, int dim,
                  double* out)
{
    const int perContact = frictionConeEdgeCount(model);
    std::array<Vec3, kMaxEdges> edgeBuffer;
    std::vector<Vec3> edgeHeap;
    std::span<Vec3> edges;
    if (perContact <= kMaxEdges) {
        edges = std::span<Vec3>(edgeBuffer.data(), static_cast<std::size_t>(perContact));
    } else {
        edgeHeap.resize(static_cast<std::size_t>(perContact));
        edges = edgeHeap;
    }
    const double invRho = 1.0 / model.torqueScale;
    bool finite = true;
    double* w = out;
    for (const Contact& contact : contacts) {
        frictionConeEdges(contact.n, model, edges);
        for (const Vec3& f : edges) {
            const Vec3 tau = contact.p.cross(f) * invRho;
            if (dim == 6) {
                w[0] = f.x(); w[1] = f.y(); w[2] = f.z();
                w[3] = tau.x(); w[4] = tau.y(); w[5] = tau.z();
            } else {
                w[0] = f.x(); w[1] = f.y(); w[2] = tau.z();
            }
            for (int k = 0; k < dim; ++k)
                finite = finite && std::isfinite(w[k]);
            w += dim;
        }
    }
    return finite;
}

// Full affine rank: the centred points span all dim directions.
bool fullAffineRank(const WrenchMap& wrenches)
{
    const Eigen::VectorXd centroid = wrenches.rowwise().mean();
    const Eigen::MatrixXd centred = (wrenches.colwise() - centroid).transpose();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(centred);
    qr.setThreshold(kWrenchRankTolerance);
    return qr.rank() == wrenches.rows();
}

// Gilbert's algorithm for the point of the hull nearest the origin, stopped early: it proves
// that the origin is outside when it meets a direction x with w·x > 0 for every wrench w (a
// hyperplane through the origin with all wrenches strictly on one side). Such a grasp is not
// force closure whatever the hull says within tolerance, so the hull is skipped. Inconclusive
// after the iteration budget: the hull decides.
bool provablyOutside(const WrenchMap& wrenches)
{
    constexpr int kIterations = 128;
    using Small = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>; // on the stack
    const Eigen::Index count = wrenches.cols();
    Small x = wrenches.rowwise().mean();
    for (int iteration = 0; iteration < kIterations; ++iteration) {
        Eigen::Index support = 0;
        double lowest = wrenches.col(0).dot(x);
        for (Eigen::Index c = 1; c < count; ++c) {
            const double value = wrenches.col(c).dot(x);
            if (value < lowest) {
                lowest = value;
                support = c;
            }
        }
        if (lowest > 0.0)
            return true;
        const Small step = x - wrenches.col(support);
        const double stepNorm2 = step.squaredNorm();
        if (stepNorm2 <= 0.0)
            return false;
        const double t = std::clamp(x.dot(step) / stepNorm2, 0.0, 1.0);
        if (t <= 0.0)
            return false; // x reached the origin: the origin is in the hull
        x -= t * step;
    }
    return false;
}

} // namespace

Eigen::MatrixXd primitiveWrenches(std::span<const Contact> contacts, const FrictionModel& model)
{
    const int dim = model.planar ? 3 : 6;
    const auto count = static_cast<Eigen::Index>(contacts.size())
        * frictionConeEdgeCount(model);
    Eigen::MatrixXd wrenches(dim, count);
    if (count > 0)
        fillWrenches(contacts, model, dim, wrenches.data());
    return wrenches;
}

GraspQuality graspQuality(std::span<const Contact> contacts, const FrictionModel& model)
{
    GraspQuality result;
    const int dim = model.planar ? 3 : 6;
    const long count = static_cast<long>(contacts.size()) * frictionConeEdgeCount(model);
    if (!validModel(model) || count <= dim)
        return result;
    try {
        std::vector<double> buffer(static_cast<std::size_t>(count * dim));
        if (!fillWrenches(contacts, model, dim, buffer.data()))
            return result;
        const WrenchMap wrenches(buffer.data(), dim, count);
        const double scale = wrenches.colwise().norm().maxCoeff();
        if (!(scale > 0.0) || !fullAffineRank(wrenches))
            return result;
        if (provablyOutside(wrenches)) {
            result.status = QualityStatus::NotForceClosure;
            return result;
        }
        const double tolerance = kForceClosureTolerance * scale;
        const detail::HullDistance hull = detail::hullOriginDistance(
            buffer.data(), dim, static_cast<int>(count), tolerance);
        if (hull.outcome != detail::HullOutcome::Built)
            return result;
        if (hull.minDistance > tolerance) {
            result.status = QualityStatus::ForceClosure;
            result.epsilon = hull.minDistance;
        } else {
            result.status = QualityStatus::NotForceClosure;
        }
    } catch (...) {
        // Out of memory in a scratch buffer: report no quality rather than throw.
        return GraspQuality{};
    }
    return result;
}

} // namespace dexplan
