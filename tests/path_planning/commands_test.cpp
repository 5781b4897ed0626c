// `starling evaluate` and `starling plan`, run as a user runs them.

#include "path_planning_support.hpp"
#include "shared_data.hpp"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <cstdlib>
#include <fstream>

using namespace starling;
using starling::testing::agrees;

namespace {

struct Outcome {
    int status = -1;
    std::string out;
    std::string err;
};

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Outcome run_starling(const std::string& arguments, const testing::TemporaryFolder& folder) {
    const auto out = folder.path() / "stdout.txt", err = folder.path() / "stderr.txt";
    const std::string command = std::string("cd '") + STARLING_SOURCE_DIR + "' && '" +
                                STARLING_EXECUTABLE + "' " + arguments + " > '" + out.string() +
                                "' 2> '" + err.string() + "'";
    const int raw = std::system(command.c_str());
    Outcome o;
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = slurp(out);
    o.err = slurp(err);
    return o;
}

}  // namespace

TEST_CASE("starling evaluate reproduces the reference CSV", "[path_planning][commands]") {
    const auto csv = testing::require_shared_file("data/reference/spso_reference_costs_dev.csv");
    if (csv.empty() || testing::require_shared_file("data/ChrismasTerrain.tif").empty()) return;
    testing::TemporaryFolder folder;
    const Outcome o = run_starling(
        "evaluate configs/scenarios/christmas-ref.yaml --encoding "
        "spherical-chain --genotypes '" +
            csv.string() + "'",
        folder);
    INFO(o.err);
    REQUIRE(o.status == 0);
    std::istringstream text(o.out);
    const testing::CsvTable ours = testing::read_csv_text(text);
    const testing::CsvTable theirs = testing::read_csv(csv);
    REQUIRE(ours.rows.size() == theirs.rows.size());
    REQUIRE(ours.header.front() == "id");
    REQUIRE(ours.header.back() == "feasible");
    std::size_t disagreements = 0;
    for (std::size_t row = 0; row < ours.rows.size(); ++row) {
        CHECK(ours.text(row, "id") == theirs.text(row, "id"));
        for (const std::string& column : ours.header) {
            if (column == "id" || column == "feasible") continue;
            if (!agrees(ours.number(row, column), theirs.number(row, column))) {
                ++disagreements;
                UNSCOPED_INFO("row " << row + 1 << " " << column);
            }
        }
        CHECK((ours.text(row, "feasible") == "true") == std::isfinite(theirs.number(row, "cost")));
    }
    CHECK(disagreements == 0);
}

TEST_CASE("starling plan plans on a synthetic scenario and writes CSV and JSON",
          "[path_planning][commands]") {
    testing::TemporaryFolder folder;
    const auto out = folder.path() / "plan";
    const Outcome o = run_starling(
        "plan configs/scenarios/synthetic-1.yaml --seed 3 --set "
        "population=40 --set iterations=15 --out '" +
            out.string() + "'",
        folder);
    INFO(o.out << o.err);
    REQUIRE((o.status == 0 || o.status == 3));
    CHECK_THAT(o.out, Catch::Contains("F1") && Catch::Contains("F4"));
    const testing::CsvTable path = testing::read_csv(out / "path.csv");
    CHECK(path.header == std::vector<std::string>{"index", "x", "y", "agl", "amsl"});
    CHECK(path.rows.size() == 12);
    std::ifstream json_file(out / "plan.json");
    const nlohmann::json plan = nlohmann::json::parse(json_file);
    CHECK(plan["result"]["evaluations"] == 40 + 40 * 15);
    CHECK(plan["algorithm"]["name"] == "spso");
    CHECK(plan["algorithm"]["encoding"]["name"] == "spherical-chain");
    CHECK(plan["result"]["terms"].contains("F3"));
    CHECK(plan["solution"]["path"].size() == 12);
    CHECK((o.status == 0) == plan["result"]["feasible"].get<bool>());
    std::ifstream problem_file(out / "problem.json");
    CHECK(nlohmann::json::parse(problem_file)["metadata"]["kind"] == "uav-path");

    // The same seed gives the same path.
    const auto again = folder.path() / "again";
    run_starling(
        "plan configs/scenarios/synthetic-1.yaml --seed 3 --set population=40 --set "
        "iterations=15 --out '" +
            again.string() + "'",
        folder);
    CHECK(slurp(out / "path.csv") == slurp(again / "path.csv"));
}

TEST_CASE("plan and evaluate explain themselves and reject bad input",
          "[path_planning][commands]") {
    testing::TemporaryFolder folder;
    for (const char* command : {"plan --help", "evaluate --help"}) {
        const Outcome o = run_starling(command, folder);
        CHECK(o.status == 0);
        CHECK_THAT(o.out, Catch::Contains("SCENARIO.yaml"));
    }
    const Outcome bad_key =
        run_starling("plan configs/scenarios/synthetic-1.yaml --set populaton=5", folder);
    CHECK(bad_key.status == 1);
    CHECK_THAT(bad_key.err, Catch::Contains("populaton") && Catch::Contains("population"));
    const Outcome bad_value =
        run_starling("plan configs/scenarios/synthetic-1.yaml --set population=lots", folder);
    CHECK(bad_value.status == 1);
    CHECK_THAT(bad_value.err, Catch::Contains("lots"));
    const Outcome no_scenario = run_starling("plan configs/scenarios/nothing-here.yaml", folder);
    CHECK(no_scenario.status == 1);
    CHECK_THAT(no_scenario.err,
               Catch::Contains("nothing-here.yaml") && Catch::Contains("not found"));

    const auto genotypes = folder.write("g.csv", "id,r1,psi1\n1,10,0.1\n");
    const Outcome missing_column = run_starling(
        "evaluate configs/scenarios/synthetic-1.yaml --encoding spherical-chain --genotypes '" +
            genotypes.string() + "'",
        folder);
    CHECK(missing_column.status == 1);
    CHECK_THAT(missing_column.err, Catch::Contains("phi1") && Catch::Contains("g.csv"));
    const auto text = folder.write("t.csv", "x1,y1,z1\n1,oops,150\n");
    const Outcome not_number = run_starling(
        "evaluate configs/scenarios/synthetic-1.yaml --encoding cartesian --genotypes '" +
            text.string() + "'",
        folder);
    CHECK(not_number.status == 1);
    CHECK_THAT(not_number.err, Catch::Contains("line 2") && Catch::Contains("oops"));
}
