#pragma once

// An independent, slow route to the wrench-space quality for tests: every d-subset of the points
// that spans a hyperplane with all points on one side is a facet (d affinely independent points
// on a supporting hyperplane lie on a facet), so the signed distance of the origin to the hull
// boundary is the minimum of the facets' offsets. No Qhull, no early exits.

#include <Eigen/Dense>

#include <algorithm>
#include <limits>
#include <vector>

namespace dexplan::test {

/// Min over facets of the origin's signed distance inside the hull of the columns of W
/// (> 0: strictly inside). Also returns the number of facet-spanning subsets found.
inline double bruteForceSignedDistance(const Eigen::MatrixXd& W, int* facetSubsets = nullptr)
{
    const int d = static_cast<int>(W.rows());
    const int N = static_cast<int>(W.cols());
    double best = std::numeric_limits<double>::infinity();
    int found = 0;
    std::vector<int> pick(static_cast<std::size_t>(d));
    for (int k = 0; k < d; ++k)
        pick[static_cast<std::size_t>(k)] = k;
    Eigen::MatrixXd A(d, d + 1);
    while (true) {
        // Hyperplane n·x = c through the picked points: the kernel of [wᵀ −1].
        for (int k = 0; k < d; ++k) {
            A.row(k).head(d) = W.col(pick[static_cast<std::size_t>(k)]).transpose();
            A(k, d) = -1.0;
        }
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
        if (lu.rank() == d) {
            Eigen::VectorXd h = lu.kernel().col(0);
            const double nn = h.head(d).norm();
            if (nn > 1e-12) {
                h /= nn;
                const Eigen::VectorXd side = W.transpose() * h.head(d) - Eigen::VectorXd::Constant(N, h[d]);
                const double tol = 1e-11;
                if (side.maxCoeff() <= tol || side.minCoeff() >= -tol) {
                    const double c = side.maxCoeff() <= tol ? h[d] : -h[d];
                    best = std::min(best, c);
                    ++found;
                }
            }
        }
        // Next combination in lexicographic order.
        int k = d - 1;
        while (k >= 0 && pick[static_cast<std::size_t>(k)] == N - d + k)
            --k;
        if (k < 0)
            break;
        ++pick[static_cast<std::size_t>(k)];
        for (int j = k + 1; j < d; ++j)
            pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j) - 1] + 1;
    }
    if (facetSubsets)
        *facetSubsets = found;
    return best;
}

} // namespace dexplan::test
