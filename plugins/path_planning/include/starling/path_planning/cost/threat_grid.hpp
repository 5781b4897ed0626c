#pragma once
// A uniform grid over the threats of a scenario, so that a segment meets only the threats near
// it instead of all of them: with hundreds or thousands of threats the cost stays linear in the
// segments. Used by both cost modes (reference_cost.cpp, and the safe mode's threats term).
//
// Each threat has a reach (its rejection distance: a segment whose bounding box lies farther
// than this from the centre, in either axis, is skipped by both cost modes). The grid lists a
// threat in every cell that its reach box [x - reach, x + reach] x [y - reach, y + reach]
// overlaps; a query returns every threat listed in the cells a segment's bounding box
// overlaps. Cell indices are a monotonic function of the coordinate (clamped to the grid), so
// two boxes that overlap share a cell: no threat the linear scan would keep is ever missed.
// The caller then applies its own exact test to each pair, in the linear scan's order (threats
// outer, segments inner), so sums come out bit for bit the same.

#include "starling/path_planning/cost/path_geometry.hpp"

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
        if (!std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) || !std::isfinite(y1))
            return;
        // About one threat per cell, but no cell narrower than a threat's reach box, so that a
        // threat is listed in at most four cells.
        const double area = std::max((x1 - x0) * (y1 - y0), 1e-300);
        cell_ = std::max(2.0 * widest, std::sqrt(area / double(n)));
        if (!(cell_ > 0.0) || !std::isfinite(cell_)) return;
        x0_ = x0;
        y0_ = y0;
        threats_ = n;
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

    // Calls visit(threat, segment) for the (threat, segment) pairs whose boxes may meet, each
    // once, in the linear scan's order (threats outer, segments inner), until visit returns
    // true. box(s, x_min, x_max, y_min, y_max) gives segment s's bounding box. Not for
    // concurrent use (the scratch is the grid's own: one grid per cost object, per thread).
    template <class SegmentBox, class Visit>
    void for_each_pair(std::size_t segments, SegmentBox box, Visit visit) const {
        if (segments > 64) return for_each_sorted_pair(segments, box, visit);
        // Per threat, a mask of the segments near it; a bitmap of the threats with any, read
        // word by word in increasing order: no sorting, and nothing to clear but what was set.
        const std::size_t words = (threats_ + 63) / 64;
        if (touched_.size() != words) touched_.assign(words, 0);
        if (segment_mask_.size() != threats_) segment_mask_.assign(threats_, 0);
        for (std::size_t s = 0; s < segments; ++s) {
            double x_min, x_max, y_min, y_max;
            box(s, x_min, x_max, y_min, y_max);
            for_each_listed(x_min, x_max, y_min, y_max, [&](std::uint32_t t) {
                touched_[t / 64] |= std::uint64_t(1) << (t % 64);
                segment_mask_[t] |= std::uint64_t(1) << s;
            });
        }
        bool stopped = false;
        for (std::size_t w = 0; w < words; ++w) {
            for (std::uint64_t bits = touched_[w]; bits; bits &= bits - 1) {
                const std::size_t t = w * 64 + std::size_t(__builtin_ctzll(bits));
                for (std::uint64_t m = segment_mask_[t]; m && !stopped; m &= m - 1)
                    stopped = visit(t, std::size_t(__builtin_ctzll(m)));
                segment_mask_[t] = 0;
            }
            touched_[w] = 0;
        }
    }

    // Appends every threat listed in a cell that the box overlaps (a threat may come more than
    // once).
    void query(double x_min, double x_max, double y_min, double y_max,
               std::vector<std::uint32_t>& out) const {
        for_each_listed(x_min, x_max, y_min, y_max, [&](std::uint32_t t) { out.push_back(t); });
    }

  private:
    template <class F>
    void for_each_listed(double x_min, double x_max, double y_min, double y_max, F f) const {
        const std::size_t c0 = column(x_min), c1 = column(x_max);
        const std::size_t r0 = row(y_min), r1 = row(y_max);
        for (std::size_t r = r0; r <= r1; ++r)
            for (std::size_t c = c0; c <= c1; ++c) {
                const std::size_t cell = r * columns_ + c;
                for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k)
                    f(members_[k]);
            }
    }

    // More segments than a mask holds: the pairs encoded as threat * segments + segment,
    // sorted.
    template <class SegmentBox, class Visit>
    void for_each_sorted_pair(std::size_t segments, SegmentBox box, Visit visit) const {
        pairs_.clear();
        for (std::size_t s = 0; s < segments; ++s) {
            double x_min, x_max, y_min, y_max;
            box(s, x_min, x_max, y_min, y_max);
            for_each_listed(x_min, x_max, y_min, y_max, [&](std::uint32_t t) {
                pairs_.push_back(std::uint64_t(t) * segments + s);
            });
        }
        std::sort(pairs_.begin(), pairs_.end());
        pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
        for (const std::uint64_t p : pairs_)
            if (visit(std::size_t(p / segments), std::size_t(p % segments))) return;
    }

    std::size_t index(double v, double origin, std::size_t cells) const {
        const double f = std::floor((v - origin) / cell_);
        if (!(f > 0.0)) return 0;  // also NaN
        return f >= double(cells - 1) ? cells - 1 : std::size_t(f);
    }
    std::size_t column(double x) const { return index(x, x0_, columns_); }
    std::size_t row(double y) const { return index(y, y0_, rows_); }

    double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
    std::size_t columns_ = 0, rows_ = 0;
    std::size_t threats_ = 0;
    std::vector<std::uint32_t> start_;    // per cell, into members_ (one more at the end)
    std::vector<std::uint32_t> members_;  // threat indices, cell by cell
    // Scratch of for_each_pair: grown once, then reused (no allocation per evaluation).
    mutable std::vector<std::uint64_t> touched_;       // a bit per threat
    mutable std::vector<std::uint64_t> segment_mask_;  // per threat, a bit per segment
    mutable std::vector<std::uint64_t> pairs_;
};

// The (threat, segment) pairs of a path, threats outer and segments inner, until visit
// returns true: every pair when `grid` is empty (few threats), else only those the grid finds
// near each other (by the segments' bounding boxes), in the same order, so that both give the
// same sums bit for bit. Without a grid, far(t, box) is the caller's own rejection test on a
// bounding box (visit applies it to each segment too): a group of segments whose common box is
// far from a threat is skipped whole, exactly, since each segment's box lies inside it.
template <class Far, class Visit>
void for_each_near_pair(const ThreatGrid& grid, std::size_t threats, const PathGeometry& path,
                        Far far, Visit visit) {
    const std::size_t segments = path.segments();
    if (!grid.empty())
        return grid.for_each_pair(
            segments,
            [&](std::size_t s, double& x0, double& x1, double& y0, double& y1) {
                x0 = path.box[s].x_min;
                x1 = path.box[s].x_max;
                y0 = path.box[s].y_min;
                y1 = path.box[s].y_max;
            },
            visit);
    constexpr std::size_t group = PathGeometry::segments_per_group;
    for (std::size_t t = 0; t < threats; ++t)
        for (std::size_t g = 0; g < path.groups(); ++g) {
            if (far(t, path.group_box[g])) continue;
            const std::size_t end = std::min(segments, (g + 1) * group);
            for (std::size_t s = g * group; s < end; ++s)
                if (visit(t, s)) return;
        }
}

}  // namespace starling::path_planning::detail
