// Ranking of candidates once the run's max Q is known, shared by planning and merging.

#include "core/planning/planner_internal.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace dexplan::detail {

namespace {

/// Marks the valid candidates that fewer than k others beat for every max Q ≥ the current one:
/// y beats x for all such max Q iff y is no worse both without the quality part and with it.
std::vector<char> undominated(const std::vector<CandidateResult>& c, int viaCount, double maxQ, int k)
{
    std::vector<int> valid;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i].valid())
            valid.push_back(static_cast<int>(i));
    const double slope = maxQ > 0.0 ? viaCount / maxQ : 0.0;
    auto key1 = [&](int i) { return c[static_cast<std::size_t>(i)].penaltyWithoutFc; };
    auto key2 = [&](int i) {
        return c[static_cast<std::size_t>(i)].penaltyWithoutFc - slope * c[static_cast<std::size_t>(i)].qualityEpsilon;
    };
    std::sort(valid.begin(), valid.end(), [&](int a, int b) { return key1(a) != key1(b) ? key1(a) < key1(b) : a < b; });
    // Fenwick tree over the ranks of key2: how many earlier candidates have key2 <= this one's.
    std::vector<double> keys;
    keys.reserve(valid.size());
    for (int i : valid)
        keys.push_back(key2(i));
    std::vector<double> sorted = keys;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> tree(sorted.size() + 1, 0);
    std::vector<char> keep(c.size(), 0);
    for (std::size_t j = 0; j < valid.size(); ++j) {
        const auto rank = static_cast<std::size_t>(std::upper_bound(sorted.begin(), sorted.end(), keys[j]) - sorted.begin());
        int beaten = 0;
        for (std::size_t r = rank; r > 0; r -= r & (~r + 1))
            beaten += tree[r];
        if (beaten < k)
            keep[static_cast<std::size_t>(valid[j])] = 1;
        for (std::size_t r = rank; r < tree.size(); r += r & (~r + 1))
            ++tree[r];
    }
    return keep;
}

/// The Pareto front per pose of (low P without fc, high Q): every candidate that could be a
/// pose's best for some max Q ≥ the current one.
std::vector<char> paretoPerPose(const std::vector<CandidateResult>& c)
{
    std::vector<int> valid;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i].valid())
            valid.push_back(static_cast<int>(i));
    std::sort(valid.begin(), valid.end(), [&](int a, int b) {
        const CandidateResult &x = c[static_cast<std::size_t>(a)], &y = c[static_cast<std::size_t>(b)];
        if (x.startPose != y.startPose)
            return x.startPose < y.startPose;
        if (x.penaltyWithoutFc != y.penaltyWithoutFc)
            return x.penaltyWithoutFc < y.penaltyWithoutFc;
        return a < b;
    });
    std::vector<char> keep(c.size(), 0);
    int pose = -1;
    double bestQ = -1.0;
    for (int i : valid) {
        const CandidateResult& x = c[static_cast<std::size_t>(i)];
        if (x.startPose != pose) {
            pose = x.startPose;
            bestQ = -1.0;
        }
        if (x.qualityEpsilon > bestQ)
            keep[static_cast<std::size_t>(i)] = 1;
        bestQ = std::max(bestQ, x.qualityEpsilon);
    }
    return keep;
}

} // namespace

void finish(int viaCount, std::vector<CandidateResult>& candidates, PlanResult& r, int topK, bool keepAll,
            bool forMerge, std::vector<int>* keptFrom)
{
    r.maxQuality = 0.0;
    for (const CandidateResult& c : candidates)
        if (c.valid())
            r.maxQuality = std::max(r.maxQuality, c.qualityEpsilon);
    for (CandidateResult& c : candidates)
        applyQualityPenalty(viaCount, r.maxQuality, c);

    // Ranked by the sort keys alone, gathered first: a search may pass 10⁵ candidates and more,
    // of which only a few are kept.
    struct Key {
        bool valid;
        double penalty;
        int startPose;
    };
    std::vector<Key> keys;
    keys.reserve(candidates.size());
    for (const CandidateResult& c : candidates)
        keys.push_back({c.valid(), c.valid() ? c.penalty() : 0.0, c.startPose});
    std::vector<int> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const Key& x = keys[static_cast<std::size_t>(a)];
        const Key& y = keys[static_cast<std::size_t>(b)];
        if (x.valid != y.valid)
            return x.valid;
        if (x.valid && x.penalty != y.penalty)
            return x.penalty < y.penalty;
        if (x.startPose != y.startPose)
            return x.startPose < y.startPose;
        return a < b;
    });

    std::vector<int> bestOfPose(r.poses.size(), -1);
    for (int i : order) {
        const CandidateResult& c = candidates[static_cast<std::size_t>(i)];
        if (c.valid() && bestOfPose[static_cast<std::size_t>(c.startPose)] < 0)
            bestOfPose[static_cast<std::size_t>(c.startPose)] = i;
    }
    std::vector<char> extra;
    if (forMerge) {
        extra = undominated(candidates, viaCount, r.maxQuality, topK);
        const std::vector<char> front = paretoPerPose(candidates);
        for (std::size_t i = 0; i < extra.size(); ++i)
            extra[i] = extra[i] || front[i];
    }

    std::vector<int> keep;
    int validTaken = 0;
    for (int i : order) {
        const CandidateResult& c = candidates[static_cast<std::size_t>(i)];
        const bool best = bestOfPose[static_cast<std::size_t>(c.startPose)] == i;
        if (keepAll || best || (c.valid() && validTaken < topK) || (forMerge && extra[static_cast<std::size_t>(i)]))
            keep.push_back(i);
        if (c.valid())
            ++validTaken;
    }
    std::vector<CandidateResult> out;
    out.reserve(keep.size());
    std::vector<int> newIndex(candidates.size(), -1);
    for (int i : keep) {
        newIndex[static_cast<std::size_t>(i)] = static_cast<int>(out.size());
        out.push_back(std::move(candidates[static_cast<std::size_t>(i)]));
    }
    if (keptFrom)
        *keptFrom = std::move(keep);
    r.bestPose = -1;
    double bestP = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < r.poses.size(); ++p) {
        StartPoseResult& pose = r.poses[p];
        pose.bestCandidate = -1;
        pose.bestPenalty = std::numeric_limits<double>::infinity();
        const int b = bestOfPose[p];
        if (b < 0)
            continue;
        pose.bestCandidate = newIndex[static_cast<std::size_t>(b)];
        pose.bestPenalty = out[static_cast<std::size_t>(pose.bestCandidate)].penalty();
        pose.set = PoseSet::XFinal;
        if (pose.bestPenalty < bestP) {
            bestP = pose.bestPenalty;
            r.bestPose = static_cast<int>(p);
        }
    }
    r.candidates = std::move(out);
}

} // namespace dexplan::detail
