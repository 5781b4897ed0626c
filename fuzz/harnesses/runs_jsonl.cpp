// The runs.jsonl reader behind `starling stats` and `--resume`: bytes to records by the rules of
// docs/results-format.md. What it keeps ends at a newline, every record is a run record, no run
// appears twice, and reading what it kept gives the same records and no torn line.

#include "fuzz_support.hpp"

#include "starling/experiment/results.hpp"

#include <set>
#include <tuple>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace starling;
    const std::string_view text{reinterpret_cast<const char*>(data), size};
    const auto file = fuzz::scratch_file(text, "runs.jsonl");
    fuzz::refusals_only([&] {
        const results::JsonlContents c = results::read_jsonl(file);
        STARLING_FUZZ_CHECK(c.valid_bytes <= size);
        STARLING_FUZZ_CHECK(c.valid_bytes == 0 || text[c.valid_bytes - 1] == '\n');
        std::set<std::tuple<std::string, std::string, std::uint64_t>> runs;
        for (const auto& r : c.records) {
            STARLING_FUZZ_CHECK(r.is_object());
            STARLING_FUZZ_CHECK(r["problem"].is_string() && r["algorithm"].is_string());
            STARLING_FUZZ_CHECK(r["run"].is_number_unsigned());
            STARLING_FUZZ_CHECK(r["best_fitness"].is_number() || r["best_fitness"].is_null());
            STARLING_FUZZ_CHECK(runs.emplace(r["problem"].get<std::string>(),
                                             r["algorithm"].get<std::string>(),
                                             r["run"].get<std::uint64_t>())
                                    .second);
        }
        // --resume cuts the file at valid_bytes: what is left reads whole and the same.
        const auto kept = fuzz::scratch_file(text.substr(0, c.valid_bytes), "runs-kept.jsonl");
        const results::JsonlContents again = results::read_jsonl(kept);
        STARLING_FUZZ_CHECK(!again.torn_tail);
        STARLING_FUZZ_CHECK(again.records == c.records);
    });
    return 0;
}
