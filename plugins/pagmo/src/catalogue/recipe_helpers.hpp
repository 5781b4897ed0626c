#pragma once
// The pieces several recipes of the pagmo catalogue share: the citation, parameter specs that
// mean the same for every algorithm, how a parameter names its place in an error, and the
// population and evaluation-count rules of the common cases.

#include "../algorithm_catalogue.hpp"

#include <cstdint>
#include <string>

namespace starling::pagmo_bridge::detail::catalogue {

// "pagmo2 <version> (Biscani & Izzo, JOSS 2020)", the end of every recipe's reference.
std::string pagmo_reference();

// Where a cross-parameter check points its ConfigError.
ConfigLocation parameter(const std::string& name);
unsigned as_unsigned(const ParameterSet& p, const std::string& name);

ParameterSpec population_parameter(std::int64_t default_size, std::int64_t minimum,
                                   const std::string& what);
// The generations of a whole-run schedule: 0 plans them from the run's budget.
ParameterSpec generations_parameter();

// The "population" parameter as given.
std::size_t fixed_population(const ParameterSet& p, std::size_t dimension);
void no_checks(const ParameterSet&);

// evaluations_per_generation / generations_per_iteration of whole-run schedules.
std::uint64_t one_per_individual(std::size_t population);
std::uint64_t one(std::size_t population);

}  // namespace starling::pagmo_bridge::detail::catalogue
