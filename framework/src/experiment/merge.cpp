#include "starling/experiment/merge.hpp"

#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/experiment/results.hpp"
#include "starling/experiment/results_directory.hpp"
#include "starling/experiment/shard.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <memory>

namespace starling {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Expected {
    std::string problem, algorithm;
    std::uint64_t run = 0, seed = 0;
};

// The run matrix of a manifest's experiment: labels, run numbers and seeds by index, as
// expand_runs makes it (problem-major, then algorithm, then run).
std::vector<Expected> matrix_of(const json& experiment, const fs::path& manifest) {
    try {
        std::vector<Expected> runs;
        const auto seed = experiment.at("seed").get<std::uint64_t>();
        const auto count = experiment.at("runs").get<std::uint64_t>();
        for (const json& p : experiment.at("problems"))
            for (const json& a : experiment.at("algorithms"))
                for (std::uint64_t r = 0; r < count; ++r) {
                    const auto problem = p.at("label").get<std::string>();
                    const auto algorithm = a.at("label").get<std::string>();
                    runs.push_back(
                        {problem, algorithm, r, derive_seed(seed, problem, algorithm, r)});
                }
        return runs;
    } catch (const json::exception& e) {
        throw Error(
            fmt::format("{}: the experiment is not readable: {}", manifest.string(), e.what()));
    }
}

struct ShardInput {
    fs::path dir;
    json manifest;
    Shard shard;
    results::JsonlContents runs;
};

std::string resume_hint(const ShardInput& in) {
    return fmt::format("finish it with `starling run {} --shard {} --out {} --resume`",
                       in.manifest["experiment"].value("file", std::string("EXPERIMENT.yaml")),
                       in.shard.describe(), in.dir.string());
}

ShardInput read_shard(const fs::path& dir) {
    ShardInput in;
    in.dir = dir;
    if (!fs::is_directory(dir)) throw Error(fmt::format("{} is not a directory", dir.string()));
    if (const auto who = DirectoryLock::holder(dir))
        throw Error(fmt::format("{} is being written by {}; merge it once that job has finished",
                                dir.string(), *who));
    const auto manifest_path = dir / "manifest.json";
    if (!fs::exists(manifest_path))
        throw Error(fmt::format("{} is not a results directory (no manifest.json)", dir.string()));
    in.manifest = results::read_json_file(manifest_path);
    if (in.manifest.value("format", 0) != results::format_version ||
        !in.manifest.contains("experiment"))
        throw Error(fmt::format("{}: not a manifest of format {}", manifest_path.string(),
                                results::format_version));
    if (!in.manifest.contains("shard"))
        throw Error(
            fmt::format("{} is not a shard: its manifest has no 'shard' (it was not run "
                        "with --shard I/N)",
                        dir.string()));
    try {
        in.shard = shard_from_json(in.manifest["shard"]);
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", manifest_path.string(), e.what()));
    }
    in.runs = results::read_jsonl(dir / "runs.jsonl", true);  // throws on a damaged line
    if (in.runs.torn_tail)
        throw Error(
            fmt::format("{} ends in a torn line (shard {} was stopped while writing a "
                        "run); {}",
                        (dir / "runs.jsonl").string(), in.shard.describe(), resume_hint(in)));
    return in;
}

std::string list_some(const std::vector<std::size_t>& indices) {
    const std::size_t shown = std::min<std::size_t>(indices.size(), 10);
    std::string text = fmt::format(
        "{}",
        fmt::join(std::vector<std::size_t>(indices.begin(), indices.begin() + long(shown)), ", "));
    if (shown < indices.size()) text += fmt::format(", ... ({} in all)", indices.size());
    return text;
}

// Refuses an output directory a merge may not write: one of the shards, not a directory, being
// written by a job, or not empty.
void check_merge_output(const std::vector<fs::path>& inputs, const fs::path& output) {
    if (inputs.empty()) throw Error("nothing to merge: give the shards' directories");
    for (const auto& dir : inputs)
        if (fs::exists(output) && fs::exists(dir) && fs::equivalent(dir, output))
            throw Error(fmt::format("--out {} is one of the shards; merge into a new directory",
                                    output.string()));
    if (fs::exists(output) && !fs::is_directory(output))
        throw Error(fmt::format("{} exists and is not a directory", output.string()));
    if (const auto who = DirectoryLock::holder(output))
        throw Error(
            fmt::format("{} is being written by {}; choose another --out", output.string(), *who));
    if (fs::exists(output) && !fs::is_empty(output))
        throw Error(fmt::format("{} already exists and is not empty; merge into a new directory",
                                output.string()));
}

// One experiment, one shard count, every shard once; returns the warnings (another starling
// version wrote a shard).
std::vector<std::string> check_shards_agree(const std::vector<ShardInput>& shards) {
    const ShardInput& first = shards.front();
    const json experiment = results::comparable_experiment(first.manifest["experiment"]);
    std::vector<std::string> warnings;
    std::map<std::size_t, const ShardInput*> by_index;
    for (const ShardInput& in : shards) {
        const json other = results::comparable_experiment(in.manifest["experiment"]);
        if (other != experiment)
            throw Error(fmt::format(
                "{} and {} hold different experiments ('{}' and '{}'; they differ at {}): only "
                "the shards of one experiment can be merged",
                first.dir.string(), in.dir.string(), experiment.value("name", std::string()),
                other.value("name", std::string()), first_difference(experiment, other)));
        if (in.shard.count != first.shard.count)
            throw Error(fmt::format(
                "{} is shard {} but {} is shard {}: the shards of one merge "
                "must split the experiment the same way",
                in.dir.string(), in.shard.describe(), first.dir.string(), first.shard.describe()));
        const auto [it, inserted] = by_index.emplace(in.shard.index, &in);
        if (!inserted)
            throw Error(fmt::format("{} and {} are both shard {}", it->second->dir.string(),
                                    in.dir.string(), in.shard.describe()));
        if (in.manifest["starling"] != first.manifest["starling"])
            warnings.push_back(fmt::format("{} was written by starling {} and {} by starling {}",
                                           first.dir.string(), first.manifest["starling"].dump(),
                                           in.dir.string(), in.manifest["starling"].dump()));
    }
    std::vector<std::string> missing;
    for (std::size_t i = 1; i <= first.shard.count; ++i)
        if (!by_index.count(i)) missing.push_back(fmt::format("{}/{}", i, first.shard.count));
    if (!missing.empty())
        throw Error(fmt::format("shard{} {} {} missing: give every shard's directory",
                                missing.size() > 1 ? "s" : "", fmt::join(missing, ", "),
                                missing.size() > 1 ? "are" : "is"));
    return warnings;
}

// Every shard's records, with their lines as written.
struct MergedRuns {
    std::vector<json> records;
    std::vector<std::string> lines;
};

// Every run of the matrix exactly once, in its own shard.
MergedRuns collect_runs(const std::vector<ShardInput>& shards) {
    const ShardInput& first = shards.front();
    const std::vector<Expected> matrix =
        matrix_of(first.manifest["experiment"], first.dir / "manifest.json");
    std::vector<const ShardInput*> owner(matrix.size(), nullptr);
    MergedRuns runs;
    for (const ShardInput& in : shards) {
        const fs::path jsonl = in.dir / "runs.jsonl";
        for (std::size_t i = 0; i < in.runs.records.size(); ++i) {
            const json& r = in.runs.records[i];
            const auto index = r.value("index", std::uint64_t(matrix.size()));
            const bool matches = index < matrix.size() &&
                                 r.value("problem", std::string()) == matrix[index].problem &&
                                 r.value("algorithm", std::string()) == matrix[index].algorithm &&
                                 r.value("run", std::uint64_t(-1)) == matrix[index].run &&
                                 r.value("seed", std::uint64_t(0)) == matrix[index].seed;
            if (!matches)
                throw Error(
                    fmt::format("{}: the record of index {} is not a run of the "
                                "experiment",
                                jsonl.string(), r.value("index", -1)));
            if (owner[index])
                throw Error(fmt::format("run {} is in both {} and {}: the shards overlap", index,
                                        owner[index]->dir.string(), in.dir.string()));
            if (!in.shard.contains(index))
                throw Error(fmt::format("{}: run {} is not in shard {}", jsonl.string(), index,
                                        in.shard.describe()));
            owner[index] = &in;
            runs.records.push_back(r);
            runs.lines.push_back(in.runs.lines[i]);
        }
    }
    for (const ShardInput& in : shards) {
        std::vector<std::size_t> lacking;
        for (std::size_t index = 0; index < matrix.size(); ++index)
            if (in.shard.contains(index) && !owner[index]) lacking.push_back(index);
        if (!lacking.empty())
            throw Error(fmt::format("{} (shard {}) lacks {} of its {} runs (index {}); {}",
                                    in.dir.string(), in.shard.describe(), lacking.size(),
                                    in.shard.size(matrix.size()), list_some(lacking),
                                    resume_hint(in)));
    }
    return runs;
}

// The merged manifest: the first shard's, without "shard", from the first start to the last
// finish, with the most threads a shard used.
json merged_manifest(const std::vector<ShardInput>& shards) {
    json manifest = shards.front().manifest;
    manifest.erase("shard");
    for (const ShardInput& in : shards) {
        const auto text = [](const json& j) { return j.is_string() ? j.get<std::string>() : ""; };
        const std::string started = text(in.manifest.value("started", json()));
        const std::string finished = text(in.manifest.value("finished", json()));
        if (!started.empty() && started < text(manifest["started"])) manifest["started"] = started;
        if (finished > text(manifest["finished"])) manifest["finished"] = finished;
        if (in.manifest.value("threads", 0) > manifest.value("threads", 0))
            manifest["threads"] = in.manifest["threads"];
    }
    if (!manifest["finished"].is_string()) manifest["finished"] = utc_now();
    return manifest;
}

}  // namespace

MergeOutcome merge_shards(const std::vector<fs::path>& inputs, const fs::path& output) {
    check_merge_output(inputs, output);
    std::vector<ShardInput> shards;
    for (const auto& dir : inputs)
        shards.push_back(read_shard(dir));
    MergeOutcome outcome;
    outcome.warnings = check_shards_agree(shards);
    const MergedRuns runs = collect_runs(shards);
    const fs::path problems = shards.front().dir / "problems";
    if (!fs::is_directory(problems))
        throw Error(fmt::format("{} has no problems/ directory", shards.front().dir.string()));
    const json manifest = merged_manifest(shards);

    // Written only now that every check has passed.
    fs::create_directories(output);
    const DirectoryLock lock(output);
    fs::create_directories(output / "problems");
    for (const auto& entry : fs::directory_iterator(problems))
        if (entry.is_regular_file())
            fs::copy_file(entry.path(), output / "problems" / entry.path().filename(),
                          fs::copy_options::overwrite_existing);
    write_file_durably(output / "runs.jsonl", jsonl_in_index_order(runs.records, runs.lines));
    results::write_file_atomically(output / "runs.csv", results::csv_from_records(runs.records));
    results::write_file_atomically(output / "manifest.json", manifest.dump(2) + "\n");
    outcome.shards = shards.size();
    outcome.runs = runs.records.size();
    return outcome;
}

}  // namespace starling
