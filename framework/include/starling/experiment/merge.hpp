#pragma once
// `starling merge DIR-1 ... DIR-N --out DIR`: joins the results directories of the N shards of
// one experiment (`starling run X.yaml --shard I/N`) into the directory one machine would have
// written: runs.jsonl in index order (each record's line as its shard wrote it, so whatever
// fields a record has are carried), runs.csv rebuilt from it, the manifest without "shard", and
// problems/*.json. Every check happens before anything is written.

#include <filesystem>
#include <string>
#include <vector>

namespace starling {

struct MergeOutcome {
    std::size_t shards = 0;
    std::size_t runs = 0;
    std::vector<std::string> warnings;  // e.g. shards built from different commits
};

// Refuses (starling::Error, naming the directory and what is wrong): an input that is not a
// shard's results directory, is being written by a job, ends in a torn line or holds a damaged
// one; shards of different experiments or of different shard counts; a shard given twice or
// missing; a run that is in two shards, not in its shard, or missing; an output that is one of
// the inputs, not empty, or being written.
MergeOutcome merge_shards(const std::vector<std::filesystem::path>& inputs,
                          const std::filesystem::path& output);

}  // namespace starling
