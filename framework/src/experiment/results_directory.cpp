#include "starling/experiment/results_directory.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <numeric>

namespace starling {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string system_error(const std::string& what, const fs::path& path) {
    return fmt::format("{} {}: {}", what, path.string(), std::strerror(errno));
}

std::string host_name() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0) return "unknown host";
    return name;
}

// The lock file's text, read without locking; "" when unreadable.
std::string lock_text(int fd) {
    std::string text;
    char buffer[512];
    ssize_t n;
    while ((n = ::pread(fd, buffer, sizeof buffer, off_t(text.size()))) > 0)
        text.append(buffer, std::size_t(n));
    return text;
}

std::string describe_holder(const std::string& text) {
    const json j = json::parse(text, nullptr, false);
    if (!j.is_object()) return "another starling job";
    return fmt::format("another starling job (host {}, pid {}, since {})",
                       j.value("host", std::string("?")), j.value("pid", 0),
                       j.value("since", std::string("?")));
}

// Whether dir holds nothing but (perhaps) its lock file.
bool holds_nothing(const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().filename() != lock_file_name) return false;
    return true;
}

// A directory a runner was killed in before it wrote manifest.json: nothing in it but its lock
// file, the problems/ folder with its files, an empty runs.jsonl and temporary files. No run
// finished there, so --resume may start it afresh.
bool killed_before_manifest(const fs::path& dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name == "problems" && entry.is_directory()) {
            for (const auto& file : fs::directory_iterator(entry.path(), ec)) {
                const auto ext = file.path().extension();
                if (!file.is_regular_file() || (ext != ".json" && ext != ".tmp")) return false;
            }
        } else if (name == "runs.jsonl") {
            if (!entry.is_regular_file() || fs::file_size(entry.path(), ec) != 0) return false;
        } else if (name != lock_file_name && entry.path().extension() != ".tmp") {
            return false;
        }
    }
    return !ec;
}

std::string shard_text(const std::optional<Shard>& shard) {
    return shard ? "shard " + shard->describe() : "the whole experiment";
}

}  // namespace

std::string first_difference(const json& a, const json& b) {
    const json patch = json::diff(a, b);
    if (patch.empty()) return "";
    return patch.front().value("path", std::string("/"));
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", utc);
}

DirectoryLock::DirectoryLock(const fs::path& dir) {
    const fs::path path = dir / lock_file_name;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(system_error("cannot open", path));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const std::string holder = describe_holder(lock_text(fd_));
        ::close(fd_);
        fd_ = -1;
        throw Error(
            fmt::format("{} is being written by {}; wait for it to finish, or choose "
                        "another directory",
                        dir.string(), holder));
    }
    const std::string text =
        json{{"host", host_name()}, {"pid", ::getpid()}, {"since", utc_now()}}.dump() + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) < 0)
        throw Error(system_error("cannot write", path));
}

DirectoryLock::~DirectoryLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

std::optional<std::string> DirectoryLock::holder(const fs::path& dir) {
    const fs::path path = dir / lock_file_name;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    std::optional<std::string> who;
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0) who = describe_holder(lock_text(fd));
    ::close(fd);  // releases the shared lock, if taken
    return who;
}

void write_file_durably(const fs::path& path, const std::string& text) {
    const fs::path temporary = path.string() + ".tmp";
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(system_error("cannot write", temporary));
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            ::close(fd);
            throw Error(system_error("cannot write", temporary));
        }
        written += std::size_t(n);
    }
    if (::fdatasync(fd) != 0) {
        ::close(fd);
        throw Error(system_error("cannot flush", temporary));
    }
    ::close(fd);
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec)
        throw Error(fmt::format("cannot rename {} to {}: {}", temporary.string(), path.string(),
                                ec.message()));
}

std::string jsonl_in_index_order(const std::vector<json>& records,
                                 const std::vector<std::string>& lines) {
    std::vector<std::size_t> order(records.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return records[a].at("index").get<std::uint64_t>() <
               records[b].at("index").get<std::uint64_t>();
    });
    std::string text;
    for (std::size_t i : order)
        text += lines.at(i);
    return text;
}

namespace {

// Refuses a directory this run may not write into: not a directory, another job writing it,
// results there without --resume, or something that is not a results directory. Returns
// whether the run starts it afresh (empty, or killed before its manifest was written).
bool check_writable(const fs::path& dir, bool resume) {
    if (fs::exists(dir) && !fs::is_directory(dir))
        throw Error(fmt::format("{} exists and is not a directory", dir.string()));
    // A job writing here is named before anything else is said or done.
    if (const auto who = DirectoryLock::holder(dir))
        throw Error(
            fmt::format("{} is being written by {}; wait for it to finish, or choose "
                        "another directory",
                        dir.string(), *who));
    const bool empty = !fs::exists(dir) || holds_nothing(dir);
    if (!empty && !resume)
        throw Error(
            fmt::format("{} already holds results; pass --resume to finish that "
                        "experiment there, or choose another --out",
                        dir.string()));
    const auto manifest_path = dir / "manifest.json";
    const bool fresh = empty || (!fs::exists(manifest_path) && killed_before_manifest(dir));
    if (!fresh && !fs::exists(manifest_path))
        throw Error(
            fmt::format("cannot resume {}: it is not empty and has no manifest.json, so "
                        "it is not a starling results directory",
                        dir.string()));
    return fresh;
}

// Refuses to resume a directory that holds another experiment, or another shard of this one.
// Returns when the directory was started.
std::string check_resumable(const fs::path& dir, const Experiment& experiment,
                            const std::optional<Shard>& shard) {
    const auto manifest_path = dir / "manifest.json";
    const json before_manifest = results::read_json_file(manifest_path);
    if (!before_manifest.contains("experiment") ||
        before_manifest.value("format", 0) != results::format_version)
        throw Error(fmt::format("cannot resume {}: manifest.json is not of format {}", dir.string(),
                                results::format_version));
    const json before = results::comparable_experiment(before_manifest["experiment"]);
    const json now = results::comparable_experiment(to_json(experiment));
    if (before != now)
        throw Error(fmt::format(
            "cannot resume {}: it holds another experiment (they differ at {}); run the "
            "experiment it was started with ({}), or write to a new directory",
            dir.string(), first_difference(before, now),
            before_manifest["experiment"].value("file", std::string("unknown file"))));
    std::optional<Shard> before_shard;
    try {
        if (before_manifest.contains("shard"))
            before_shard = shard_from_json(before_manifest["shard"]);
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", manifest_path.string(), e.what()));
    }
    if (before_shard != shard)
        throw Error(
            fmt::format("cannot resume {}: it holds {}, not {}; resume it with {}", dir.string(),
                        shard_text(before_shard), shard_text(shard),
                        before_shard ? "--shard " + before_shard->describe() : "no --shard"));
    return before_manifest.value("started", std::string());
}

// The runs runs.jsonl holds, checked against the matrix (each a run of it, in the shard, once).
struct FinishedRuns {
    std::vector<char> finished;  // by run index
    std::size_t count = 0;
    bool torn = false;  // a torn last line was cut off
};

// Reads runs.jsonl; a torn last line is cut off the file so that appending continues after
// the last whole line. The caller holds the lock, so no other job appends between the reading
// and the writing.
FinishedRuns read_finished_runs(const fs::path& dir, const RunMatrix& matrix,
                                const std::optional<Shard>& shard) {
    const Experiment& experiment = matrix.experiment();
    const std::vector<RunSpec>& specs = matrix.specs();
    const auto jsonl = dir / "runs.jsonl";
    results::JsonlContents contents = results::read_jsonl(jsonl);
    FinishedRuns runs;
    runs.torn = contents.torn_tail;
    if (contents.torn_tail) fs::resize_file(jsonl, contents.valid_bytes);
    runs.finished.assign(specs.size(), 0);
    for (const json& r : contents.records) {
        const auto index = r.value("index", std::uint64_t(specs.size()));
        const bool matches =
            index < specs.size() &&
            r.value("problem", std::string()) == experiment.problems[specs[index].problem].label &&
            r.value("algorithm", std::string()) ==
                experiment.algorithms[specs[index].algorithm].label &&
            r.value("run", std::uint64_t(-1)) == specs[index].run &&
            r.value("seed", std::uint64_t(0)) == specs[index].seed;
        if (!matches)
            throw Error(
                fmt::format("cannot resume {}: runs.jsonl has a record (index {}) that "
                            "is not a run of this experiment",
                            dir.string(), r.value("index", -1)));
        if (shard && !shard->contains(index))
            throw Error(
                fmt::format("cannot resume {}: runs.jsonl has run {}, which is not "
                            "in shard {}",
                            dir.string(), index, shard->describe()));
        if (runs.finished[index]++)
            throw Error(fmt::format("cannot resume {}: runs.jsonl holds run index {} twice",
                                    dir.string(), index));
    }
    runs.count = contents.records.size();
    return runs;
}

// What an MPI session that was stopped had in progress (its rank 0 keeps ranks.json), as a
// sentence ("" for nothing); ranks.json is removed.
std::string runs_left_by_stopped_session(const fs::path& dir, const RunMatrix& matrix,
                                         const std::vector<char>& finished) {
    const std::vector<RunSpec>& specs = matrix.specs();
    const auto ranks_path = dir / ranks_file_name;
    if (!fs::exists(ranks_path)) return "";
    json ranks;
    try {
        ranks = results::read_json_file(ranks_path);
    } catch (const Error&) {
    }
    std::vector<std::string> lost;
    if (ranks.is_object() && ranks["ranks"].is_array())
        for (const json& rank : ranks["ranks"])
            for (const json& run : rank.value("runs", json::array())) {
                if (!run.is_number_unsigned()) continue;
                const auto index = run.get<std::size_t>();
                if (index >= specs.size() || finished[index]) continue;
                lost.push_back(fmt::format("{} on rank {} ({}, pid {})",
                                           matrix.describe(specs[index]), rank.value("rank", -1),
                                           rank.value("host", std::string("?")),
                                           rank.value("pid", 0)));
            }
    std::string text;
    if (!lost.empty())
        text = fmt::format(
            "the session started {} stopped with {} run(s) in progress, done again now: {}",
            ranks.value("started", std::string("?")), lost.size(), fmt::join(lost, "; "));
    fs::remove(ranks_path);
    return text;
}

void write_problem_files(const fs::path& dir, const RunMatrix& matrix) {
    const Experiment& experiment = matrix.experiment();
    fs::create_directories(dir / "problems");
    for (std::size_t p = 0; p < experiment.problems.size(); ++p)
        results::write_file_atomically(
            dir / "problems" / results::problem_file_name(experiment.problems[p].label),
            results::problem_description(experiment.problems[p], matrix.prototype(p))
                    .dump(2, ' ', false, json::error_handler_t::replace) +
                "\n");
}

}  // namespace

ResultsDirectory::ResultsDirectory(const RunMatrix& matrix, const fs::path& dir, bool resume,
                                   const std::optional<Shard>& shard)
    : matrix_(matrix), dir_(dir), shard_(shard) {
    const bool fresh = check_writable(dir, resume);
    fs::create_directories(dir);
    lock_ = std::make_unique<DirectoryLock>(dir);
    if (!fresh) started_ = check_resumable(dir, matrix.experiment(), shard);

    const FinishedRuns runs = read_finished_runs(dir, matrix, shard);
    torn_ = runs.torn;
    done_before_ = runs.count;
    for (const RunSpec& s : matrix.specs())
        if (!runs.finished[s.index] && (!shard || shard->contains(s.index))) pending_.push_back(s);
    interrupted_ = runs_left_by_stopped_session(dir, matrix, runs.finished);

    appender_ = std::make_unique<results::JsonlAppender>(dir / "runs.jsonl");
    write_problem_files(dir, matrix);
    if (started_.empty()) started_ = utc_now();
}

ResultsDirectory::~ResultsDirectory() = default;

json ResultsDirectory::manifest(std::size_t threads,
                                const std::optional<std::string>& finished) const {
    json m = results::manifest(matrix_.experiment(), threads, started_, finished);
    if (shard_) m["shard"] = to_json(*shard_);
    return m;
}

void ResultsDirectory::start(std::size_t threads) {
    results::write_file_atomically(
        dir_ / "manifest.json",
        manifest(threads, std::nullopt).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

void ResultsDirectory::append(const std::string& line) {
    appender_->append(line);
}

void ResultsDirectory::finish(std::size_t threads) {
    // runs.jsonl is the record of truth: in index order (as one thread writes it), and runs.csv
    // rebuilt from it.
    appender_.reset();
    const auto jsonl = dir_ / "runs.jsonl";
    const results::JsonlContents all = results::read_jsonl(jsonl, true);
    const std::string ordered = jsonl_in_index_order(all.records, all.lines);
    std::string current;
    for (const std::string& line : all.lines)
        current += line;
    if (ordered != current) write_file_durably(jsonl, ordered);
    results::write_file_atomically(dir_ / "runs.csv", results::csv_from_records(all.records));
    results::write_file_atomically(
        dir_ / "manifest.json",
        manifest(threads, utc_now()).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
    std::error_code ignored;
    fs::remove(dir_ / ranks_file_name, ignored);
    fs::remove(dir_ / (std::string(ranks_file_name) + ".tmp"), ignored);  // from a kill
}

}  // namespace starling
