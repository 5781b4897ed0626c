#include "starling/experiment/results.hpp"

#include "starling/core/error.hpp"
#include "starling/core/version.hpp"
#include "starling/experiment/metric.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>
#include <tuple>

namespace starling::results {

namespace {

using nlohmann::json;

json numbers(const Vector& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.push_back(number_or_null(v[i]));
    return a;
}

std::string system_error(const std::string& what, const std::filesystem::path& path) {
    return fmt::format("{} {}: {}", what, path.string(), std::strerror(errno));
}

// Shortest text that reads back as the same double; "inf" for infinities (docs/results-format.md).
std::string csv_number(const json& value) {
    if (value.is_null()) return "inf";
    if (value.is_number_float()) {
        const double x = value.get<double>();
        if (std::isnan(x)) return "nan";
        if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
        return fmt::format("{}", x);
    }
    if (value.is_number_unsigned()) return fmt::format("{}", value.get<std::uint64_t>());
    if (value.is_number_integer()) return fmt::format("{}", value.get<std::int64_t>());
    if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
    if (value.is_string()) return value.get<std::string>();
    return value.dump();
}

std::string hostname() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0) return "unknown";
    return name;
}

std::string operating_system() {
    utsname u{};
    if (uname(&u) != 0) return "unknown";
    return fmt::format("{} {} {}", u.sysname, u.release, u.machine);
}

const json& member(const json& object, const char* key, const std::filesystem::path& file) {
    if (!object.is_object() || !object.contains(key))
        throw Error(fmt::format("{}: missing key '{}'", file.string(), key));
    return object.at(key);
}

}  // namespace

json terms_json(const std::vector<CostTerm>& terms) {
    json out = json::object();
    for (const CostTerm& t : terms)
        out[t.name] = number_or_null(t.value);
    return out;
}

json trace_json(const std::vector<TracePoint>& trace, std::size_t every) {
    json iteration = json::array(), evaluations = json::array(), best = json::array();
    every = std::max<std::size_t>(1, every);
    for (std::size_t i = 0; i < trace.size(); ++i) {
        const TracePoint& p = trace[i];
        if (p.iteration % every != 0 && i + 1 != trace.size()) continue;
        iteration.push_back(p.iteration);
        evaluations.push_back(p.evaluations);
        best.push_back(number_or_null(p.best_fitness));
    }
    return {{"iteration", iteration}, {"evaluations", evaluations}, {"best", best}};
}

json run_record(const Experiment& experiment, const RunSpec& spec, const RunResult& result,
                std::size_t trace_every) {
    const AlgorithmSetup& algorithm = experiment.algorithms.at(spec.algorithm);
    json record;
    record["index"] = spec.index;
    record["problem"] = experiment.problems.at(spec.problem).label;
    record["algorithm"] = algorithm.label;
    record["algorithm_name"] = algorithm.name;
    record["encoding"] = algorithm.encoding;
    record["run"] = spec.run;
    record["seed"] = spec.seed;
    record["best_fitness"] = number_or_null(result.best_fitness);
    record["feasible"] = result.evaluation.feasible;
    record["violation"] = number_or_null(result.evaluation.violation);
    record["terms"] = terms_json(result.evaluation.terms);
    record["solution"] = result.solution;
    record["genotype"] = numbers(result.best_genotype);
    record["decision"] = numbers(result.best_decision);
    record["trace"] = trace_json(result.trace, trace_every);
    record["evaluations"] = result.evaluations;
    record["iterations"] = result.iterations;
    record["stop_reason"] = to_string(result.stop_reason);
    record["wall_seconds"] = result.wall_seconds;
    return record;
}

std::string csv_from_records(std::vector<json> records) {
    std::sort(records.begin(), records.end(), [](const json& a, const json& b) {
        return a.at("index").get<std::uint64_t>() < b.at("index").get<std::uint64_t>();
    });
    std::set<std::string> term_names;  // sorted by name
    for (const json& r : records)
        if (r.contains("terms") && r["terms"].is_object())
            for (const auto& [name, value] : r["terms"].items())
                term_names.insert(name);

    static const char* columns[] = {"index",       "problem",     "algorithm",   "algorithm_name",
                                    "encoding",    "run",         "seed",        "best_fitness",
                                    "feasible",    "violation",   "evaluations", "iterations",
                                    "stop_reason", "wall_seconds"};
    std::string out;
    for (std::size_t i = 0; i < std::size(columns); ++i) {
        if (i) out += ',';
        out += columns[i];
    }
    for (const auto& name : term_names) {
        out += ',';
        out += csv_field("term_" + name);
    }
    out += "\n";
    for (const json& r : records) {
        for (std::size_t i = 0; i < std::size(columns); ++i) {
            if (i) out += ",";
            out += csv_field(csv_number(r.at(columns[i])));
        }
        for (const auto& name : term_names) {
            out += ",";
            if (r["terms"].is_object() && r["terms"].contains(name))
                out += csv_number(r["terms"][name]);
        }
        out += "\n";
    }
    return out;
}

json manifest(const Experiment& experiment, std::size_t threads, const std::string& started,
              const std::optional<std::string>& finished) {
    return {
        {"format", format_version},
        {"starling", {{"version", version()}, {"commit", git_commit()}, {"compiler", compiler()}}},
        {"machine",
         {{"hostname", hostname()},
          {"cores", std::thread::hardware_concurrency()},
          {"os", operating_system()}}},
        {"started", started},
        {"finished", finished ? json(*finished) : json(nullptr)},
        {"threads", threads},
        {"runs_total", expand_runs(experiment).size()},
        {"experiment", to_json(experiment)}};
}

json problem_description(const ProblemSetup& setup, const AnyProblem& problem) {
    json optimum = nullptr;
    if (const auto known = problem.known_optimum()) {
        optimum = {{"value", number_or_null(known->value)}, {"location", nullptr}};
        if (known->location) optimum["location"] = numbers(*known->location);
    }
    return {{"label", setup.label},
            {"name", setup.name},
            {"parameters", to_json(setup.parameters)},
            {"dimension", problem.dimension()},
            {"known_optimum", optimum},
            {"metadata", problem.metadata()}};
}

std::string problem_file_name(const std::string& label) {
    return safe_file_stem(label) + ".json";
}

std::string safe_file_stem(const std::string& label) {
    std::string name = label;
    for (char& c : name) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '+' || c == '-';
        if (!safe) c = '_';
    }
    if (name.empty() || name == "." || name == "..") name = "_" + name;
    return name;
}

json comparable_experiment(json experiment) {
    if (experiment.is_object()) experiment.erase("file");
    return experiment;
}

json number_or_null(double x) {
    return std::isfinite(x) ? json(x) : json(nullptr);
}

// RFC 4180: quote a field that holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    const std::filesystem::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw Error(system_error("cannot write", temporary));
        out << text;
        out.flush();
        if (!out) {
            const std::string message = system_error("cannot write", temporary);
            out.close();
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);  // a full disk: give its space back
            throw Error(message);
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec)
        throw Error(fmt::format("cannot rename {} to {}: {}", temporary.string(), path.string(),
                                ec.message()));
}

JsonlAppender::JsonlAppender(const std::filesystem::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(system_error("cannot open", path));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd_);
        fd_ = -1;
        throw Error(fmt::format("{} is being written by another starling process", path.string()));
    }
}

JsonlAppender::~JsonlAppender() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void JsonlAppender::append(const std::string& line) {
    if (line.empty() || line.back() != '\n' || line.find('\n') != line.size() - 1)
        throw Error("runs.jsonl: a record must be one line ending in a newline");
    // One write() for the whole line; a regular file takes it whole unless the disk is full or
    // a signal interrupts, and then the rest follows (a kill in between leaves a torn line,
    // which the reader drops).
    // When the write or the flush fails (a full disk), the file is cut back to where it was, so
    // it holds whole lines only and the runs before stay readable.
    const off_t before = ::lseek(fd_, 0, SEEK_END);
    const auto fail = [&](const char* what) {
        const int error = errno;
        if (before >= 0 && ::ftruncate(fd_, before) == 0) (void)::fdatasync(fd_);
        errno = error;
        throw Error(system_error(what, path_) +
                    "; the runs finished before are kept: make room, then run again with "
                    "--resume");
    };
    std::size_t written = 0;
    while (written < line.size()) {
        const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("cannot write");
        }
        written += std::size_t(n);
    }
    if (::fdatasync(fd_) != 0) fail("cannot flush");
}

namespace {

// Why a line is not a run record ("" when it is one): the rules of docs/results-format.md,
// shared with tools/report/starling_report/results.py.
std::string record_problem(const json& record) {
    if (record.is_discarded()) return "not valid JSON";
    if (!record.is_object()) return "not a JSON object";
    for (const char* key : {"problem", "algorithm"})
        if (!record.contains(key) || !record[key].is_string())
            return fmt::format("has no string '{}'", key);
    if (!record.contains("run") || !record["run"].is_number_unsigned())
        return "has no whole number 'run' >= 0";
    if (!record.contains("best_fitness") ||
        !(record["best_fitness"].is_number() || record["best_fitness"].is_null()))
        return "has no 'best_fitness' (a number or null)";
    return "";
}

}  // namespace

JsonlContents read_jsonl(const std::filesystem::path& path, bool keep_lines) {
    JsonlContents contents;
    if (!std::filesystem::exists(path)) return contents;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(system_error("cannot read", path));
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const auto blank = [](std::string_view line) {
        return line.find_first_not_of(" \t\r") == std::string_view::npos;
    };

    // (problem, algorithm, run) -> the line it was first on.
    std::map<std::tuple<std::string, std::string, std::uint64_t>, std::size_t> seen;
    std::size_t start = 0, line_number = 0;
    while (start < text.size()) {
        ++line_number;
        const std::size_t end = text.find('\n', start);
        if (end == std::string::npos) {  // no newline: the write was cut short
            if (!blank(std::string_view(text).substr(start))) contents.torn_tail = true;
            break;
        }
        const std::string_view line = std::string_view(text).substr(start, end - start);
        if (!blank(line)) {
            json record = json::parse(line, nullptr, false);
            const std::string problem = record_problem(record);
            if (!problem.empty()) {
                const bool last = std::string_view(text).substr(end + 1).find_first_not_of(
                                      " \t\r\n") == std::string_view::npos;
                if (last) {  // a complete but invalid last line: torn as well
                    contents.torn_tail = true;
                    break;
                }
                throw Error(
                    fmt::format("{}: line {} is not a run record ({}); the file is "
                                "damaged: only the last line may be torn",
                                path.string(), line_number, problem));
            }
            const auto key = std::make_tuple(record["problem"].get<std::string>(),
                                             record["algorithm"].get<std::string>(),
                                             record["run"].get<std::uint64_t>());
            const auto [where, inserted] = seen.emplace(key, line_number);
            if (!inserted)
                throw Error(fmt::format(
                    "{}: line {} repeats run {} of problem '{}' x algorithm '{}' (first on line "
                    "{}); a runner never writes a run twice, so the file was edited or joined: "
                    "keep one of the two lines",
                    path.string(), line_number, std::get<2>(key), std::get<0>(key),
                    std::get<1>(key), where->second));
            contents.records.push_back(std::move(record));
            if (keep_lines) contents.lines.push_back(text.substr(start, end + 1 - start));
        }
        start = end + 1;
        contents.valid_bytes = start;
    }
    return contents;
}

json read_json_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read {}", path.string()));
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) throw Error(fmt::format("{} is not valid JSON", path.string()));
    return j;
}

std::vector<double> ResultSet::sample(std::size_t problem, std::size_t algorithm) const {
    std::vector<double> v;
    for (std::size_t r = 0; r < runs; ++r)
        if (present[problem][algorithm][r]) v.push_back(values[problem][algorithm][r]);
    return v;
}

void ResultSet::paired(std::size_t problem, std::size_t a, std::size_t b, std::vector<double>& va,
                       std::vector<double>& vb) const {
    va.clear();
    vb.clear();
    for (std::size_t r = 0; r < runs; ++r)
        if (present[problem][a][r] && present[problem][b][r]) {
            va.push_back(values[problem][a][r]);
            vb.push_back(values[problem][b][r]);
        }
}

std::size_t ResultSet::algorithm_index(const std::string& label) const {
    for (std::size_t a = 0; a < algorithms.size(); ++a)
        if (algorithms[a] == label) return a;
    throw Error(fmt::format("no algorithm is labelled '{}' in {}; the algorithms are: {}", label,
                            directory.string(), fmt::format("{}", fmt::join(algorithms, ", "))));
}

// About 95 lines, left whole for now: issue 13 moves the reader out of results.cpp (item 2) and
// gives experiment.cpp and results.cpp one metric parser (item 4); the known optima and the
// record loop become the reader's own functions then, rather than being split twice.
ResultSet read_results(const std::filesystem::path& directory, const ReadOptions& options) {
    ResultSet set;
    set.directory = directory;
    const auto manifest_path = directory / "manifest.json";
    if (!std::filesystem::exists(manifest_path))
        throw Error(
            fmt::format("{} is not a results directory (no manifest.json)", directory.string()));
    set.manifest = read_json_file(manifest_path);
    const json& experiment = member(set.manifest, "experiment", manifest_path);
    for (const json& p : member(experiment, "problems", manifest_path))
        set.problems.push_back(member(p, "label", manifest_path).get<std::string>());
    for (const json& a : member(experiment, "algorithms", manifest_path))
        set.algorithms.push_back(member(a, "label", manifest_path).get<std::string>());
    set.runs = member(experiment, "runs", manifest_path).get<std::size_t>();

    const json statistics = experiment.value("statistics", json::object());
    set.metric =
        options.metric ? *options.metric : statistics.value("metric", std::string("fitness"));
    std::optional<double> zero_below = options.zero_below;
    if (!zero_below && statistics.contains("zero_below") && statistics["zero_below"].is_number())
        zero_below = statistics["zero_below"].get<double>();

    const std::optional<Metric> metric = Metric::parse(set.metric);
    if (!metric)
        throw Error(fmt::format("unknown metric '{}'; expected {}", set.metric, metric_choices));
    const std::string& term = metric->term;
    std::vector<double> optimum(set.problems.size(), 0.0);
    if (metric->kind == Metric::Kind::error) {
        for (std::size_t p = 0; p < set.problems.size(); ++p) {
            const auto file = directory / "problems" / problem_file_name(set.problems[p]);
            const json description = read_json_file(file);
            const json known = description.value("known_optimum", json(nullptr));
            if (!known.is_object() || !known["value"].is_number())
                throw Error(
                    fmt::format("problem '{}' has no known optimum ({}), so it has no "
                                "error; use --metric fitness",
                                set.problems[p], file.string()));
            optimum[p] = known["value"].get<double>();
        }
    }

    const auto shape = [&](auto fill) {
        using T = decltype(fill);
        return std::vector<std::vector<std::vector<T>>>(
            set.problems.size(),
            std::vector<std::vector<T>>(set.algorithms.size(), std::vector<T>(set.runs, fill)));
    };
    set.values = shape(0.0);
    set.feasible = shape(char(0));
    set.violations = shape(0.0);
    set.present = shape(char(0));

    std::map<std::string, std::size_t> problem_index, algorithm_index;
    for (std::size_t p = 0; p < set.problems.size(); ++p)
        problem_index[set.problems[p]] = p;
    for (std::size_t a = 0; a < set.algorithms.size(); ++a)
        algorithm_index[set.algorithms[a]] = a;

    const auto jsonl_path = directory / "runs.jsonl";
    JsonlContents contents = read_jsonl(jsonl_path);
    set.torn_tail = contents.torn_tail;
    for (const json& r : contents.records) {
        const auto p = problem_index.find(member(r, "problem", jsonl_path).get<std::string>());
        const auto a = algorithm_index.find(member(r, "algorithm", jsonl_path).get<std::string>());
        const auto run = member(r, "run", jsonl_path).get<std::size_t>();
        if (p == problem_index.end() || a == algorithm_index.end() || run >= set.runs)
            throw Error(fmt::format("{}: record {} is not part of the experiment in manifest.json",
                                    jsonl_path.string(), r.value("index", -1)));
        double value = std::numeric_limits<double>::infinity();
        const json* source = &r.at("best_fitness");
        if (!term.empty()) {
            const json& terms = member(r, "terms", jsonl_path);
            if (!terms.is_object() || !terms.contains(term))
                throw Error(fmt::format("{}: record {} has no cost term '{}'", jsonl_path.string(),
                                        r.value("index", -1), term));
            source = &terms.at(term);
        }
        if (source->is_number()) value = source->get<double>();
        if (set.metric == "error") value -= optimum[p->second];
        if (zero_below && std::abs(value) < *zero_below) value = 0.0;
        auto& present = set.present[p->second][a->second][run];
        if (present)
            throw Error(fmt::format("{}: run {} of {} x {} appears twice", jsonl_path.string(), run,
                                    p->first, a->first));
        present = 1;
        set.values[p->second][a->second][run] = value;
        set.feasible[p->second][a->second][run] = r.value("feasible", false) ? 1 : 0;
        if (const auto v = r.find("violation"); v != r.end())
            set.violations[p->second][a->second][run] =
                v->is_number() ? v->get<double>() : std::numeric_limits<double>::infinity();
        ++set.records;
    }
    return set;
}

}  // namespace starling::results
