// The shared corpus of damaged runs.jsonl files (tests/data/damaged-results/): the C++ reader
// behind `starling stats` and `--resume` must read each as its expected.json says, as the
// report's Python reader does (tests/report/test_damaged_results.py).

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace starling;
using nlohmann::json;

TEST_CASE("every damaged runs.jsonl of the shared corpus reads as expected",
          "[experiments][damaged]") {
    namespace fs = std::filesystem;
    const fs::path corpus = fs::path(STARLING_SOURCE_DIR) / "tests/data/damaged-results";
    std::vector<fs::path> cases;
    for (const auto& entry : fs::directory_iterator(corpus))
        if (entry.is_directory()) cases.push_back(entry.path());
    std::sort(cases.begin(), cases.end());
    REQUIRE(cases.size() >= 20);
    for (const fs::path& folder : cases) {
        INFO("case " << folder.filename().string());
        std::ifstream in(folder / "expected.json");
        const json expected = json::parse(in);
        const fs::path file = folder / "runs.jsonl";
        if (expected.contains("error_line")) {
            try {
                results::read_jsonl(file);
                FAIL("read without an error");
            } catch (const Error& e) {
                const std::string message = e.what();
                CHECK_THAT(message, Catch::Contains("runs.jsonl") &&
                                        Catch::Contains(fmt::format(
                                            "line {}", expected["error_line"].get<int>())));
                if (expected.contains("first_line"))
                    CHECK_THAT(message,
                               Catch::Contains(fmt::format("first on line {}",
                                                           expected["first_line"].get<int>())));
            }
        } else {
            const results::JsonlContents contents = results::read_jsonl(file);
            std::vector<int> indices;
            for (const json& r : contents.records)
                indices.push_back(r["index"].get<int>());
            CHECK(indices == expected["records"].get<std::vector<int>>());
            CHECK(contents.torn_tail == expected["torn"].get<bool>());
            // What --resume keeps is exactly the lines read: cutting the file there loses no
            // record and leaves no torn line.
            std::ifstream whole(file, std::ios::binary);
            const std::string text((std::istreambuf_iterator<char>(whole)), {});
            CHECK(contents.valid_bytes <= text.size());
            CHECK((contents.valid_bytes == 0 || text[contents.valid_bytes - 1] == '\n'));
        }
    }
}
