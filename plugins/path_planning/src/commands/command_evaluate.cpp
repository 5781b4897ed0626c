// starling evaluate: costs of given genotypes, so anyone can check our model against theirs.

#include "commands.hpp"
#include "genotype_table.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

namespace starling::path_planning {

// Long but linear: the options, the problem, the genotype table, then one CSV row per genotype.
int command_evaluate(const std::vector<std::string>& args, const Registry& registry) {
    po::options_description options("starling evaluate SCENARIO.yaml [options]");
    options.add_options()("help,h", "show this help")(
        "encoding,e", po::value<std::string>(),
        "how the genotypes are encoded: spherical-chain, cartesian, phase-angle, ...")(
        "genotypes,g", po::value<std::string>(), "CSV file, one genotype per row")(
        "mode,m", po::value<std::string>(),
        "cost mode: reference or safe (default: the scenario's)")(
        "scenario", po::value<std::string>(), "the scenario file (YAML)");
    po::positional_options_description positional;
    positional.add("scenario", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help") || !vm.count("scenario") || !vm.count("encoding") ||
        !vm.count("genotypes")) {
        std::cout
            << "Evaluates genotypes on a scenario and writes CSV to stdout: id, the decoded\n"
               "waypoints x1..xN, y1..yN, z1..zN (z above ground), J1..J4 (unweighted), cost\n"
               "and feasible. Genotype columns, as in ../shared/data/reference/:\n"
               "  spherical-chain  r1..rN, psi1..psiN, phi1..phiN\n"
               "  cartesian        x1..xN, y1..yN, z1..zN\n"
               "  phase-angle      tx1..txN, ty1..tyN, tz1..tzN\n"
               "  any other        g1..gD in genotype order\n"
               "N sets the number of nodes (N + 2); other columns are ignored, `id` is kept.\n\n"
            << options
            << "\nexample:\n  starling evaluate configs/scenarios/christmas-ref.yaml --encoding "
               "spherical-chain \\\n    --genotypes ../shared/data/reference/"
               "spso_reference_costs_dev.csv\n";
        return vm.count("help") ? 0 : 2;
    }
    const std::string encoding_name = vm["encoding"].as<std::string>();
    registry.encoding(encoding_name);  // an unknown name fails here, listing the known ones
    const GenotypeTable table =
        read_genotype_table(vm["genotypes"].as<std::string>(), encoding_name);
    const auto dimension = std::size_t(table.genotypes.rows());
    if (dimension % 3 != 0)
        throw Error(fmt::format("genotypes: {} values per row is not 3 per waypoint", dimension));
    const std::size_t waypoints = dimension / 3;
    const AnyProblem problem = make_registered_problem(
        registry, vm["scenario"].as<std::string>(),
        vm.count("mode") ? vm["mode"].as<std::string>() : "", waypoints + 2);
    const AnyEncoding encoding = make_encoding(registry, encoding_name, problem);
    if (encoding.genotype_dimension() != dimension)
        throw Error(
            fmt::format("encoding '{}' has {} genotype values for {} waypoints, the file "
                        "{}",
                        encoding_name, encoding.genotype_dimension(), waypoints, dimension));

    std::string header = "id";
    for (const char* axis : {"x", "y", "z"})
        for (std::size_t k = 1; k <= waypoints; ++k)
            header += fmt::format(",{}{}", axis, k);
    header += ",J1,J2,J3,J4,cost,feasible\n";
    std::cout << header;
    Vector decision(Eigen::Index(problem.dimension()));
    for (Eigen::Index j = 0; j < table.genotypes.cols(); ++j) {
        encoding.decode(column(table.genotypes, j), as_span(decision));
        const Evaluation e = problem.terms(as_span(decision));
        std::string line = table.ids[std::size_t(j)];
        for (std::size_t axis = 0; axis < 3; ++axis)
            for (std::size_t k = 0; k < waypoints; ++k)
                line += fmt::format(",{:.17g}", decision[Eigen::Index(3 * k + axis)]);
        for (const CostTerm& t : e.terms)
            line += fmt::format(",{:.17g}", t.value);
        line += fmt::format(",{:.17g},{}\n", e.fitness, e.feasible ? "true" : "false");
        std::cout << line;
    }
    return 0;
}

}  // namespace starling::path_planning
