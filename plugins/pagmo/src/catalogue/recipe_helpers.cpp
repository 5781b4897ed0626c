#include "recipe_helpers.hpp"

#include <pagmo/config.hpp>

namespace starling::pagmo_bridge::detail::catalogue {

std::string pagmo_reference() {
    return "pagmo2 " PAGMO_VERSION " (Biscani & Izzo, JOSS 2020)";
}

ConfigLocation parameter(const std::string& name) {
    return {"", name};
}

unsigned as_unsigned(const ParameterSet& p, const std::string& name) {
    return unsigned(p.integer(name));
}

ParameterSpec population_parameter(std::int64_t default_size, std::int64_t minimum,
                                   const std::string& what) {
    return integer_parameter("population", default_size, double(minimum), 1e7, what);
}

ParameterSpec generations_parameter() {
    return integer_parameter("generations", 0, 0, 4e9,
                             "pagmo generations of one evolve() call; 0: as many as the run's "
                             "evaluation or iteration budget allows (the schedule then spans "
                             "the run)");
}

std::size_t fixed_population(const ParameterSet& p, std::size_t) {
    return std::size_t(p.integer("population"));
}

void no_checks(const ParameterSet&) {}

std::uint64_t one_per_individual(std::size_t population) {
    return population;
}
std::uint64_t one(std::size_t) {
    return 1;
}

}  // namespace starling::pagmo_bridge::detail::catalogue
