#pragma once
// Progress of an experiment: runs done, total and ETA. On a terminal a bar redrawn in place;
// elsewhere (CI logs, files) a plain line every tenth of the work or every 30 seconds.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace starling {

enum class ProgressStyle { none, bar, lines };

class ProgressReport {
  public:
    // total: runs in the experiment; already_done: finished before this session (--resume).
    ProgressReport(std::ostream* out, ProgressStyle style, std::size_t total,
                   std::size_t already_done);

    // One more run finished. Thread-safe.
    void run_finished();
    // Ends the bar's line. Thread-safe; idempotent.
    void finish();

    // "1:02:03" or "4:05" for a number of seconds.
    static std::string clock(double seconds);

  private:
    void draw(bool force);

    std::ostream* out_;
    ProgressStyle style_;
    std::size_t total_;
    std::size_t already_done_;
    std::size_t done_ = 0;  // in this session
    std::size_t last_reported_ = 0;
    bool finished_ = false;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point last_draw_;
    std::mutex mutex_;
};

}  // namespace starling
