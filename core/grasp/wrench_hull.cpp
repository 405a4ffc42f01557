// C++17 translation unit (see wrench_hull.h): the only place that includes Qhull's headers.
#include "core/grasp/wrench_hull.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>

#include <algorithm>
#include <limits>
#include <ostream>

namespace dexplan::detail {

namespace {

enum class Pass { Exact, Merged };

// One Qhull object per hull: a Qhull runs once, and separate objects share nothing, so
// concurrent calls from many threads need no lock.
bool runPass(const double* points, int dim, int count, double tolerance, Pass pass,
             HullDistance& result)
{
    orgQhull::Qhull qhull;
    // A stream without a buffer swallows everything; Qhull must never print from the library.
    std::ostream discard(nullptr);
    qhull.setOutputStream(&discard);
    qhull.setErrorStream(&discard);
    try {
        qhull.runQhull("", dim, count, points, pass == Pass::Exact ? "Q0" : "");
    } catch (const orgQhull::QhullError&) {
        return false;
    } catch (...) {
        return false;
    }
    qhT* qh = qhull.qh();
    double minDistance = std::numeric_limits<double>::infinity();
    int facets = 0;
    for (facetT* facet = qh->facet_list; facet && facet->next; facet = facet->next) {
        if (facet->visible)
            continue;
        if (pass == Pass::Exact) {
            // Without merging a precision problem can leave a facet that some input point
            // lies above; such a hull is rejected and the merging pass decides.
            if (facet->flipped)
                return false;
            for (int i = 0; i < count; ++i) {
                const double* x = points + static_cast<long>(i) * dim;
                double distance = facet->offset;
                for (int k = 0; k < dim; ++k)
                    distance += facet->normal[k] * x[k];
                if (distance > tolerance)
                    return false;
            }
        }
        minDistance = std::min(minDistance, -facet->offset);
        ++facets;
    }
    if (facets == 0)
        return false;
    result.outcome = HullOutcome::Built;
    result.minDistance = minDistance;
    result.facets = facets;
    result.merged = pass == Pass::Merged;
    return true;
}

} // namespace

HullDistance hullOriginDistance(const double* points, int dim, int count, double tolerance)
{
    HullDistance result;
    if (dim < 2 || count <= dim)
        return result;
    if (runPass(points, dim, count, tolerance, Pass::Exact, result))
        return result;
    if (runPass(points, dim, count, tolerance, Pass::Merged, result))
        return result;
    return HullDistance{};
}

} // namespace dexplan::detail
