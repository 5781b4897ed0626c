#pragma once
// The results directory of one `starling run` session (docs/results-format.md): its lock, the
// checks before anything is written (same experiment, same shard, finished runs that belong to
// the matrix), the runs still to do, the appending of finished runs, and the end (runs.jsonl in
// index order, runs.csv, the manifest). The one-machine runner and the MPI runner's rank 0 both
// write through it, so their directories are the same byte for byte apart from timing fields.

#include "starling/experiment/run_matrix.hpp"
#include "starling/experiment/shard.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starling {

namespace results {
class JsonlAppender;
}

// An exclusive lock on a results directory: DIR/run.lock, locked (flock) for as long as a job
// writes into the directory, and holding that job's host, process id and start time so that
// another job is told who holds it. The file stays; the lock goes with the process.
class DirectoryLock {
  public:
    // Creates DIR/run.lock when needed and locks it. Throws starling::Error naming the job that
    // holds it ("DIR is being written by another starling job (host, pid 123, since ...)").
    explicit DirectoryLock(const std::filesystem::path& dir);
    ~DirectoryLock();
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;

    // The job that holds dir's lock now, described; nothing when nobody does (or there is no
    // lock file). Creates nothing.
    static std::optional<std::string> holder(const std::filesystem::path& dir);

  private:
    int fd_ = -1;
};

inline constexpr const char* lock_file_name = "run.lock";
// Written by an MPI session's rank 0 while it runs: which rank runs which runs.
inline constexpr const char* ranks_file_name = "ranks.json";

// Writes text to path through a temporary file that is flushed to the disk (fdatasync) before
// it is renamed over path: a kill or a power loss leaves the old file or the new one.
void write_file_durably(const std::filesystem::path& path, const std::string& text);

// The first place two JSON values differ, as a JSON pointer ("/algorithms/0/parameters/c1");
// "" when they are equal. Names what differs between two experiments.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b);

// runs.jsonl's lines in index order; the lines themselves unchanged.
std::string jsonl_in_index_order(const std::vector<nlohmann::json>& records,
                                 const std::vector<std::string>& lines);

class ResultsDirectory {
  public:
    // Locks dir and checks it before writing anything: a non-empty directory needs resume and
    // must hold the same experiment (and the same shard, or none when shard is empty); its
    // finished runs must be runs of the matrix (of the shard). Then cuts a torn last line of
    // runs.jsonl off and writes problems/*.json. Throws starling::Error naming the directory and
    // what is wrong.
    ResultsDirectory(const RunMatrix& matrix, const std::filesystem::path& dir, bool resume,
                     const std::optional<Shard>& shard);
    ~ResultsDirectory();

    const std::filesystem::path& directory() const { return dir_; }
    // The runs of the matrix (of the shard) not finished yet, by index.
    const std::vector<RunSpec>& pending() const { return pending_; }
    std::size_t done_before() const { return done_before_; }
    bool dropped_torn_line() const { return torn_; }
    // What the session before this one left in progress when it stopped (from ranks.json, the
    // runs not finished since), or "" when it ended in order or was not an MPI session.
    const std::string& interrupted() const { return interrupted_; }

    // Writes the manifest with no finish time (call once the thread count is known).
    void start(std::size_t threads);
    // Appends one finished run's line (see results::JsonlAppender). Not thread-safe.
    void append(const std::string& line);
    // After the last run: runs.jsonl rewritten in index order (when it is not already), runs.csv
    // rebuilt from it, the manifest with its finish time; ranks.json removed.
    void finish(std::size_t threads);

  private:
    nlohmann::json manifest(std::size_t threads, const std::optional<std::string>& finished) const;

    const RunMatrix& matrix_;
    std::filesystem::path dir_;
    std::optional<Shard> shard_;
    std::unique_ptr<DirectoryLock> lock_;
    std::unique_ptr<results::JsonlAppender> appender_;
    std::vector<RunSpec> pending_;
    std::size_t done_before_ = 0;
    bool torn_ = false;
    std::string started_;
    std::string interrupted_;
};

// The current UTC time as the manifest writes it: 2026-12-12T10:00:00Z.
std::string utc_now();

}  // namespace starling
