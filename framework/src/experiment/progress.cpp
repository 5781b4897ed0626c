#include "starling/experiment/progress.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>

namespace starling {

ProgressReport::ProgressReport(std::ostream* out, ProgressStyle style, std::size_t total,
                               std::size_t already_done)
    : out_(out),
      style_(out ? style : ProgressStyle::none),
      total_(total),
      already_done_(already_done),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
    if (style_ == ProgressStyle::none) return;
    std::lock_guard lock(mutex_);
    if (style_ == ProgressStyle::lines)
        fmt::print(*out_, "starling: {} runs to do ({} of {} already done)\n",
                   total_ - already_done_, already_done_, total_);
    else
        draw(true);
}

std::string ProgressReport::clock(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--";
    const auto s = static_cast<long long>(std::llround(seconds));
    if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
    return fmt::format("{}:{:02}", s / 60, s % 60);
}

void ProgressReport::run_finished() {
    if (style_ == ProgressStyle::none) return;
    std::lock_guard lock(mutex_);
    ++done_;
    draw(already_done_ + done_ == total_);
}

void ProgressReport::finish() {
    if (style_ == ProgressStyle::none) return;
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    if (style_ == ProgressStyle::bar) fmt::print(*out_, "\n");
    out_->flush();
}

void ProgressReport::draw(bool force) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
    const std::size_t done = already_done_ + done_;
    // The ETA extrapolates this session's pace over the runs left.
    const double eta = done_ ? elapsed / double(done_) * double(total_ - done) : std::nan("");
    const double fraction = total_ ? double(done) / double(total_) : 1.0;
    if (style_ == ProgressStyle::bar) {
        if (!force && since_draw < 0.2) return;
        constexpr int width = 30;
        const int filled = int(fraction * width);
        fmt::print(*out_, "\r[{}{}] {}/{} runs {:3.0f}%  elapsed {}  ETA {}   ",
                   std::string(std::size_t(filled), '#'),
                   std::string(std::size_t(width - filled), '-'), done, total_, 100.0 * fraction,
                   clock(elapsed), clock(eta));
    } else {
        const std::size_t step = std::max<std::size_t>(1, total_ / 10);
        if (!force && done_ - last_reported_ < step && since_draw < 30.0) return;
        if (!force && done_ == last_reported_) return;
        fmt::print(*out_, "starling: {}/{} runs done ({:.0f}%), elapsed {}, ETA {}\n", done, total_,
                   100.0 * fraction, clock(elapsed), clock(eta));
        last_reported_ = done_;
    }
    last_draw_ = now;
    out_->flush();
}

}  // namespace starling
