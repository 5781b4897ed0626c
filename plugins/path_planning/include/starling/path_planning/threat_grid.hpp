#pragma once
// A uniform grid over the threats of a scenario, so that a segment meets only the threats near
// it instead of all of them: with hundreds or thousands of threats the cost stays linear in the
// segments. Used by both cost modes (reference_cost.cpp, safe_cost.cpp).
//
// Each threat has a reach (its rejection distance: a segment whose bounding box lies farther
// than this from the centre, in either axis, is skipped by both cost modes). The grid lists a
// threat in every cell that its reach box [x - reach, x + reach] x [y - reach, y + reach]
// overlaps; a query returns every threat listed in the cells a segment's bounding box
// overlaps. Cell indices are a monotonic function of the coordinate (clamped to the grid), so
// two boxes that overlap share a cell: no threat the linear scan would keep is ever missed.
// The caller then applies its own exact test to each pair, in the linear scan's order (threats
// outer, segments inner), so sums come out bit for bit the same.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace starling::path_planning::detail {

class ThreatGrid {
  public:
    // Below this many threats the linear scan is as fast: no grid is built.
    static constexpr std::size_t minimum_threats = 24;

    ThreatGrid() = default;
    // x, y: centres; reach: each threat's rejection distance (>= 0).
    ThreatGrid(std::span<const double> x, std::span<const double> y,
               std::span<const double> reach) {
        const std::size_t n = x.size();
        if (n < minimum_threats) return;
        // Widened far beyond rounding, so that a box the callers' tests keep (computed as
        // differences, not as these sums) always overlaps the reach box in the grid.
        std::vector<double> wide(n);
        for (std::size_t t = 0; t < n; ++t)
            wide[t] = reach[t] + 1e-9 * (reach[t] + std::abs(x[t]) + std::abs(y[t]) + 1.0);
        reach = wide;
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, widest = 0.0;
        for (std::size_t t = 0; t < n; ++t) {
            x0 = std::min(x0, x[t] - reach[t]);
            x1 = std::max(x1, x[t] + reach[t]);
            y0 = std::min(y0, y[t] - reach[t]);
            y1 = std::max(y1, y[t] + reach[t]);
            widest = std::max(widest, reach[t]);
        }
        if (!std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) ||
            !std::isfinite(y1))
            return;
        // About one threat per cell, but no cell narrower than a threat's reach box, so that a
        // threat is listed in at most four cells.
        const double area = std::max((x1 - x0) * (y1 - y0), 1e-300);
        cell_ = std::max(2.0 * widest, std::sqrt(area / double(n)));
        if (!(cell_ > 0.0) || !std::isfinite(cell_)) return;
        x0_ = x0;
        y0_ = y0;
        columns_ = std::size_t(std::min(std::floor((x1 - x0) / cell_), 4096.0)) + 1;
        rows_ = std::size_t(std::min(std::floor((y1 - y0) / cell_), 4096.0)) + 1;
        std::vector<std::uint32_t> count(columns_ * rows_ + 1, 0);
        auto for_cells = [&](std::size_t t, auto&& visit) {
            const std::size_t c0 = column(x[t] - reach[t]), c1 = column(x[t] + reach[t]);
            const std::size_t r0 = row(y[t] - reach[t]), r1 = row(y[t] + reach[t]);
            for (std::size_t r = r0; r <= r1; ++r)
                for (std::size_t c = c0; c <= c1; ++c)
                    visit(r * columns_ + c);
        };
        for (std::size_t t = 0; t < n; ++t)
            for_cells(t, [&](std::size_t cell) { ++count[cell + 1]; });
        for (std::size_t i = 1; i < count.size(); ++i)
            count[i] += count[i - 1];
        start_.assign(count.begin(), count.end());
        members_.resize(start_.back());
        for (std::size_t t = 0; t < n; ++t)
            for_cells(t, [&](std::size_t cell) { members_[count[cell]++] = std::uint32_t(t); });
    }

    bool empty() const { return columns_ == 0; }

    // Appends every threat listed in a cell that the box overlaps (a threat may come more than
    // once; callers sort and deduplicate).
    void query(double x_min, double x_max, double y_min, double y_max,
               std::vector<std::uint32_t>& out) const {
        const std::size_t c0 = column(x_min), c1 = column(x_max);
        const std::size_t r0 = row(y_min), r1 = row(y_max);
        for (std::size_t r = r0; r <= r1; ++r)
            for (std::size_t c = c0; c <= c1; ++c) {
                const std::size_t cell = r * columns_ + c;
                out.insert(out.end(), members_.begin() + start_[cell],
                           members_.begin() + start_[cell + 1]);
            }
    }

  private:
    std::size_t index(double v, double origin, std::size_t cells) const {
        const double f = std::floor((v - origin) / cell_);
        if (!(f > 0.0)) return 0;  // also NaN
        return f >= double(cells - 1) ? cells - 1 : std::size_t(f);
    }
    std::size_t column(double x) const { return index(x, x0_, columns_); }
    std::size_t row(double y) const { return index(y, y0_, rows_); }

    double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
    std::size_t columns_ = 0, rows_ = 0;
    std::vector<std::uint32_t> start_;    // per cell, into members_ (one more at the end)
    std::vector<std::uint32_t> members_;  // threat indices, cell by cell
};

// The (threat, segment) pairs whose boxes may meet, each once, in the linear scan's order
// (threats outer, segments inner), encoded as threat * segments + segment. `box(s, x_min,
// x_max, y_min, y_max)` gives segment s's bounding box.
template <class SegmentBox>
void candidate_pairs(const ThreatGrid& grid, std::size_t segments, SegmentBox box,
                     std::vector<std::uint32_t>& scratch, std::vector<std::uint64_t>& pairs) {
    pairs.clear();
    for (std::size_t s = 0; s < segments; ++s) {
        double x_min, x_max, y_min, y_max;
        box(s, x_min, x_max, y_min, y_max);
        scratch.clear();
        grid.query(x_min, x_max, y_min, y_max, scratch);
        for (const std::uint32_t t : scratch)
            pairs.push_back(std::uint64_t(t) * segments + s);
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

}  // namespace starling::path_planning::detail
