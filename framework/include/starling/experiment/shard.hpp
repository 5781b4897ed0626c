#pragma once
// A shard of an experiment's run matrix, for batch schedulers without MPI (a Slurm job array):
// `starling run X.yaml --shard I/N` runs the I-th of N disjoint parts, `starling merge` joins
// them. Run `index` belongs to shard (index mod N) + 1: the parts differ in size by at most one
// run, and every problem x algorithm cell (consecutive indices) is spread over all of them, so
// long and short runs are shared out alike. A run's seed depends only on its labels and run
// number, never on N (docs/experiments.md, Seeds).

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace starling {

struct Shard {
    std::size_t index = 1;  // 1 .. count
    std::size_t count = 1;

    bool contains(std::size_t run_index) const { return run_index % count == index - 1; }
    // How many of `total` runs this shard holds.
    std::size_t size(std::size_t total) const;
    std::string describe() const;  // "2/3"
    bool operator==(const Shard&) const = default;
};

// Reads "I/N" (two whole numbers, 1 <= I <= N). Throws starling::Error naming the text and what
// was expected.
Shard parse_shard(const std::string& text);

// The manifest's "shard" member: {"index": I, "count": N}.
nlohmann::json to_json(const Shard& shard);
// Reads it back; throws starling::Error when it is not an object of two whole numbers
// 1 <= index <= count.
Shard shard_from_json(const nlohmann::json& j);

}  // namespace starling
