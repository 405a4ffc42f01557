#include "app/cli/heatmap.h"

#include "app/cli/png_image.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

namespace dexplan::cli {

namespace {

/// A perceptual blue → green → yellow ramp for t in [0, 1] (low P is dark blue: best).
std::uint32_t ramp(double t)
{
    static const double stops[][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const int i = std::min(3, static_cast<int>(t));
    const double f = t - i;
    std::uint32_t rgb = 0;
    for (int c = 0; c < 3; ++c) {
        const double v = stops[i][c] * (1 - f) + stops[i + 1][c] * f;
        rgb = (rgb << 8) | static_cast<std::uint32_t>(std::lround(v));
    }
    return rgb;
}

} // namespace

std::string writeHeatMap(const PlanResult& result, const std::filesystem::path& file, int axisU, int axisV)
{
    if (result.poses.empty())
        return "no start poses to draw";
    if (result.problem == 1)
        return "problem 1 has a list of start poses, not a region: there is no heat map to draw";
    // Cells keyed by grid index along the two axes.
    struct Cell {
        double u = 0, v = 0;
        double best = std::numeric_limits<double>::infinity();
        bool evaluated = false;
    };
    std::map<std::pair<int, int>, Cell> cells;
    int maxI = 0, maxJ = 0;
    for (const StartPoseResult& p : result.poses) {
        const int i = p.gridIndex[static_cast<std::size_t>(axisU)];
        const int j = p.gridIndex[static_cast<std::size_t>(axisV)];
        Cell& c = cells[{i, j}];
        c.u = p.position[axisU];
        c.v = p.position[axisV];
        c.evaluated = c.evaluated || p.evaluated;
        c.best = std::min(c.best, p.bestPenalty);
        maxI = std::max(maxI, i);
        maxJ = std::max(maxJ, j);
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& [key, c] : cells)
        if (std::isfinite(c.best)) {
            lo = std::min(lo, c.best);
            hi = std::max(hi, c.best);
        }
    const int nu = maxI + 1, nv = maxJ + 1;
    const int cell = std::clamp(600 / std::max(nu, nv), 4, 40);
    const int left = 96, top = 40, bottom = 50, barWidth = 20, right = 110;
    const std::string title = fmt::format("MIN P PER START POSITION ({}-{})", "xyz"[axisU], "xyz"[axisV]);
    const int w = std::max(left + nu * cell + right, left + RgbImage::textWidth(title, 2) + 10);
    const int h = top + nv * cell + bottom;
    RgbImage img(w, h, 0xffffff);
    const char* names = "xyz";
    img.text(left, 12, title, 0x202020, 2);

    const std::pair<int, int> bestKey = [&] {
        if (result.bestPose < 0)
            return std::pair<int, int>{-1, -1};
        const StartPoseResult& b = result.poses[static_cast<std::size_t>(result.bestPose)];
        return std::pair<int, int>{b.gridIndex[static_cast<std::size_t>(axisU)], b.gridIndex[static_cast<std::size_t>(axisV)]};
    }();
    for (const auto& [key, c] : cells) {
        const int x = left + key.first * cell;
        const int y = top + (nv - 1 - key.second) * cell; // v grows upwards
        std::uint32_t colour = 0xffffff;
        if (std::isfinite(c.best))
            colour = ramp(hi > lo ? (c.best - lo) / (hi - lo) : 0.0);
        else if (c.evaluated)
            colour = 0xc8c8c8;
        img.fillRect(x, y, cell, cell, colour);
        if (key == bestKey) {
            img.rect(x, y, cell, cell, 0xff0000);
            if (cell > 6)
                img.rect(x + 1, y + 1, cell - 2, cell - 2, 0xff0000);
        }
    }
    img.rect(left - 1, top - 1, nu * cell + 2, nv * cell + 2, 0x000000);

    // Axis labels at the first, middle and last sample.
    auto uAt = [&](int i) {
        for (const auto& [key, c] : cells)
            if (key.first == i)
                return c.u;
        return 0.0;
    };
    auto vAt = [&](int j) {
        for (const auto& [key, c] : cells)
            if (key.second == j)
                return c.v;
        return 0.0;
    };
    for (int i : {0, maxI / 2, maxI}) {
        const std::string s = fmt::format("{:.3g}", uAt(i));
        img.text(left + i * cell + cell / 2 - RgbImage::textWidth(s) / 2, top + nv * cell + 6, s, 0x000000);
    }
    img.text(left + nu * cell / 2 - 30, top + nv * cell + 24, fmt::format("{} (M)", names[axisU]), 0x000000, 2);
    for (int j : {0, maxJ / 2, maxJ}) {
        const std::string s = fmt::format("{:.3g}", vAt(j));
        img.text(left - 6 - RgbImage::textWidth(s), top + (nv - 1 - j) * cell + cell / 2 - 3, s, 0x000000);
    }
    img.text(6, top + nv * cell / 2 - 7, fmt::format("{}", names[axisV]), 0x000000, 2);

    // Colour bar.
    const int bx = left + nu * cell + 20, by = top, bh = nv * cell;
    for (int y = 0; y < bh; ++y)
        img.fillRect(bx, by + y, barWidth, 1, ramp(1.0 - double(y) / std::max(1, bh - 1)));
    img.rect(bx - 1, by - 1, barWidth + 2, bh + 2, 0x000000);
    if (std::isfinite(lo)) {
        img.text(bx + barWidth + 4, by, fmt::format("{:.3g}", hi), 0x000000);
        img.text(bx + barWidth + 4, by + bh - 7, fmt::format("{:.3g}", lo), 0x000000);
    } else {
        img.text(bx + barWidth + 4, by, "NONE", 0x000000);
    }
    img.text(bx, by + bh + 6, "P", 0x000000, 2);
    if (!img.writePng(file))
        return "cannot write " + file.string();
    return "";
}

} // namespace dexplan::cli
