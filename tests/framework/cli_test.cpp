// Drives the real `starling` executable as a user would.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <sys/wait.h>
#include <unistd.h>
#include <string>

namespace {

struct Output {
    int status = -1;
    std::string text;  // stdout and stderr together
};

Output run_starling(const std::string& arguments) {
    const std::string command = std::string(STARLING_EXECUTABLE) + " " + arguments + " 2>&1";
    Output out;
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buffer{};
    std::size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        out.text.append(buffer.data(), n);
    const int status = pclose(pipe);
    out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
    const auto dir = std::filesystem::temp_directory_path() / "starling-cli-test";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << content;
    return path;
}

}  // namespace

TEST_CASE("starling list shows PSO, SPSO and theta-PSO with their parameters", "[cli]") {
    const auto out = run_starling("list --json");
    REQUIRE(out.status == 0);
    const auto j = nlohmann::json::parse(out.text);
    std::map<std::string, nlohmann::json> algorithms;
    for (const auto& a : j["algorithms"])
        algorithms[a["name"]] = a;
    REQUIRE(algorithms.count("pso"));
    REQUIRE(algorithms.count("spso"));
    REQUIRE(algorithms.count("theta-pso"));
    CHECK(algorithms["spso"]["default_encoding"] == "spherical-chain");
    CHECK(algorithms["theta-pso"]["default_encoding"] == "phase-angle");
    bool has_population = false;
    for (const auto& p : algorithms["spso"]["parameters"])
        if (p["name"] == "population") {
            has_population = true;
            CHECK(p["default"] == 500);
            CHECK(p["type"] == "int");
        }
    CHECK(has_population);
    std::set<std::string> encodings;
    for (const auto& e : j["encodings"])
        encodings.insert(e["name"]);
    for (const char* name : {"cartesian", "hyperspherical", "phase-angle", "spherical-chain"})
        CHECK(encodings.count(name) == 1);

    const auto text = run_starling("list algorithms");
    CHECK(text.status == 0);
    CHECK_THAT(text.text, Catch::Contains("spso") && Catch::Contains("w_damping"));
}

TEST_CASE("every subcommand has --help", "[cli]") {
    for (const std::string command : {"list", "run", "stats", "report"}) {
        INFO(command);
        const auto out = run_starling(command + " --help");
        CHECK(out.status == 0);
        CHECK_THAT(out.text, Catch::Contains("starling " + command));
    }
    const auto top = run_starling("--help");
    CHECK(top.status == 0);
    CHECK_THAT(top.text, Catch::Contains("commands:"));
}

TEST_CASE("unknown commands and bad experiments are clear errors", "[cli]") {
    const auto unknown = run_starling("frobnicate");
    CHECK(unknown.status != 0);
    CHECK_THAT(unknown.text, Catch::Contains("unknown command 'frobnicate'"));

    const auto bad = temp_file("bad.yaml",
                               "problems: [{name: sphere, dimension: 10}]\n"
                               "algorithms: [{name: spso, c3: 2}]\n");
    const auto out = run_starling("run " + bad.string());
    CHECK(out.status != 0);
    CHECK_THAT(out.text, Catch::Contains(bad.string()) && Catch::Contains("algorithms[0].c3") &&
                             Catch::Contains("c1"));
}

TEST_CASE("starling run prints one line per run and a summary", "[cli]") {
    const auto good =
        temp_file("good.yaml",
                  "seed: 3\nruns: 2\ntermination: {evaluations: 2000}\n"
                  "problems: [{name: sphere, dimension: 6}]\n"
                  "algorithms: [{name: spso, population: 20}, {name: pso, population: 20}]\n");
    const auto out =
        run_starling("run " + good.string() + " --threads 1 --out " +
                     (good.parent_path() / ("out-" + std::to_string(::getpid()))).string());
    INFO(out.text);
    REQUIRE(out.status == 0);
    CHECK_THAT(out.text, Catch::Contains("spso") && Catch::Contains("pso"));
    CHECK_THAT(out.text, Catch::Contains("mean"));
}

TEST_CASE("starling stats leaves out the Friedman table of a single problem", "[cli]") {
    const std::string pid = std::to_string(::getpid());
    auto stats_of = [&](const std::string& name, const std::string& problems) {
        const auto file = temp_file(name + ".yaml",
                                    "seed: 3\nruns: 3\ntermination: {evaluations: 600}\n"
                                    "problems: " +
                                        problems +
                                        "\n"
                                        "algorithms: [{name: pso, population: 10}, {name: "
                                        "de, population: 10}]\n");
        const auto out_dir = file.parent_path() / (name + "-" + pid);
        std::filesystem::remove_all(out_dir);
        const auto run =
            run_starling("run " + file.string() + " --quiet --out " + out_dir.string());
        REQUIRE(run.status == 0);
        return run_starling("stats " + out_dir.string());
    };
    const auto one = stats_of("one-problem", "[{name: sphere, dimension: 4}]");
    INFO(one.text);
    REQUIRE(one.status == 0);
    CHECK_THAT(one.text, !Catch::Contains("Friedman ranks and Holm"));
    CHECK_THAT(one.text, Catch::Contains("Friedman ranks: not computed (needs at least two "
                                         "problems and two algorithms)."));
    const auto two =
        stats_of("two-problems", "[{name: sphere, dimension: 4}, {name: rastrigin, dimension: 4}]");
    INFO(two.text);
    REQUIRE(two.status == 0);
    CHECK_THAT(two.text, Catch::Contains("Friedman ranks and Holm") &&
                             Catch::Contains("Friedman test over 2 problems and 2 algorithms"));
}
