#pragma once
// The results directory of docs/results-format.md: how a finished run becomes one line of
// runs.jsonl, how runs.jsonl is read back (a torn last line detected and dropped), runs.csv,
// manifest.json and problems/<label>.json, and the ResultSet that `starling stats` reads.

#include "starling/core/solve.hpp"
#include "starling/experiment/experiment.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starling::results {

inline constexpr int format_version = 1;

// --- writing ------------------------------------------------------------------------------

// One runs.jsonl record (the keys of docs/results-format.md). Infinities and NaN become null.
// trace_every keeps iteration 0, every k-th iteration and the last one of the trace.
nlohmann::json run_record(const Experiment& experiment, const RunSpec& spec,
                          const RunResult& result, std::size_t trace_every = 1);

// runs.csv from records (any order; rows are sorted by index). The term_<name> columns are the
// union of the records' terms sorted by name, so the text depends only on the set of records.
std::string csv_from_records(std::vector<nlohmann::json> records);

// The manifest: the build, the machine, the times and the resolved experiment.
nlohmann::json manifest(const Experiment& experiment, std::size_t threads,
                        const std::string& started, const std::optional<std::string>& finished);

// problems/<label>.json for one built problem.
nlohmann::json problem_description(const ProblemSetup& setup, const AnyProblem& problem);
// The file name of a problem's description: the label with every character outside
// [A-Za-z0-9._+-] replaced by '_'.
std::string problem_file_name(const std::string& label);
// The same character rule without the extension (also used for default directory names).
std::string safe_file_stem(const std::string& label);

// The experiment JSON that --resume compares: the manifest's "experiment" without "file" (the
// same experiment may be read from another path).
nlohmann::json comparable_experiment(nlohmann::json experiment);

// JSON has no infinity or NaN: a finite number as it is, anything else as null.
nlohmann::json number_or_null(double x);

// The one JSON form of a solution's cost terms ({"name": value, ...}) and of a convergence
// trace ({"iteration": [...], "evaluations": [...], "best": [...]}), for runs.jsonl and for
// `plan`'s plan.json alike. The trace keeps iteration 0, every `every`-th iteration and the last.
nlohmann::json terms_json(const std::vector<CostTerm>& terms);
nlohmann::json trace_json(const std::vector<TracePoint>& trace, std::size_t every = 1);

// RFC 4180: a field quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

// Writes text to path through a temporary file and a rename, so a reader (or a kill) never sees
// a half-written file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// Appends whole lines to runs.jsonl: each line goes out in one write() and is flushed to the
// disk (fdatasync) before append() returns. Holds an exclusive lock on the file so that two
// `starling run` processes cannot write into one directory.
class JsonlAppender {
  public:
    explicit JsonlAppender(const std::filesystem::path& path);
    ~JsonlAppender();
    JsonlAppender(const JsonlAppender&) = delete;
    JsonlAppender& operator=(const JsonlAppender&) = delete;

    // line must end with '\n' and contain no other newline.
    void append(const std::string& line);

  private:
    std::filesystem::path path_;
    int fd_ = -1;
};

// --- reading ------------------------------------------------------------------------------

struct JsonlContents {
    std::vector<nlohmann::json> records;  // in file order
    std::uintmax_t valid_bytes = 0;       // length of the file up to the end of the last good line
    bool torn_tail = false;               // the last line was incomplete and was dropped
    // With keep_lines: each record's line as it is in the file, its newline included (records
    // and lines share their positions).
    std::vector<std::string> lines;
};
// Reads runs.jsonl by the rules of docs/results-format.md ("Reading runs.jsonl"), shared with
// tools/report/starling_report/results.py. A last line without its newline, or a last line that
// is not a run record, is a torn line: it is dropped and reported in torn_tail. A line before the
// last that is not a run record, or a run repeated, is damage and throws starling::Error naming
// the line. A missing file reads as empty.
JsonlContents read_jsonl(const std::filesystem::path& path, bool keep_lines = false);

nlohmann::json read_json_file(const std::filesystem::path& path);

// The numbers `starling stats` works on: one value per problem x algorithm x run.
struct ResultSet {
    std::filesystem::path directory;
    nlohmann::json manifest;
    std::vector<std::string> problems;    // labels, in the experiment's order
    std::vector<std::string> algorithms;  // labels, in the experiment's order
    std::size_t runs = 0;                 // runs per problem x algorithm in the experiment
    std::string metric;                   // what the values are
    // values[p][a][r] and feasible[p][a][r]; missing runs (an unfinished experiment) are absent
    // from present[p][a][r].
    std::vector<std::vector<std::vector<double>>> values;
    std::vector<std::vector<std::vector<char>>> feasible;
    // The best solution's constraint violation per run (0 for feasible runs and for records
    // written before violations were recorded).
    std::vector<std::vector<std::vector<double>>> violations;
    std::vector<std::vector<std::vector<char>>> present;
    std::size_t records = 0;
    bool torn_tail = false;

    // The values of the runs present, in run order.
    std::vector<double> sample(std::size_t problem, std::size_t algorithm) const;
    // Pairs of runs present for both algorithms, by run index.
    void paired(std::size_t problem, std::size_t a, std::size_t b, std::vector<double>& va,
                std::vector<double>& vb) const;
    std::size_t algorithm_index(const std::string& label) const;  // throws Error when unknown
};

struct ReadOptions {
    std::optional<std::string> metric;  // default: the experiment's statistics.metric
    std::optional<double> zero_below;   // default: the experiment's statistics.zero_below
};

// Reads DIR/manifest.json, DIR/runs.jsonl and (for the error metric) DIR/problems/*.json.
// metric "fitness": best_fitness; "error": best_fitness - the problem's known optimum;
// "term:<name>": that cost term. Values below zero_below become 0. A null (infinite) value
// reads as +inf.
ResultSet read_results(const std::filesystem::path& directory, const ReadOptions& options = {});

}  // namespace starling::results
