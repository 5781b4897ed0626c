#include "starling/pagmo/register.hpp"

#include "starling/pagmo/cec_problem.hpp"
#include "starling/pagmo/pagmo_optimizer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace starling::pagmo_bridge {

namespace {

void add_cec_suite(Registry& registry, CecSuite suite) {
    const CecSuiteInfo& info = cec_suite_info(suite);
    for (unsigned id = 1; id <= info.functions; ++id) {
        const std::string name = fmt::format("{}-f{}", info.prefix, id);
        registry.add(ProblemEntry{
            {name,
             fmt::format("{} benchmark function f{} (pagmo's official shift and rotation data; "
                         "f* = {})",
                         info.prefix, id, cec_optimum_value(suite, id)),
             {integer_parameter("dimension", 10, double(info.dimensions.front()),
                                double(info.dimensions.back()),
                                fmt::format("one of {}", fmt::join(info.dimensions, ", ")))}},
            [suite, id](const ParameterSet& p, const ProblemContext&) {
                return AnyProblem(CecProblem(suite, id, std::size_t(p.integer("dimension"))));
            },
            {}});
    }
}

}  // namespace

void register_components(Registry& registry) {
    for (auto& entry : pagmo_algorithm_entries())
        registry.add(std::move(entry));
    add_cec_suite(registry, CecSuite::cec2013);
    add_cec_suite(registry, CecSuite::cec2014);
}

}  // namespace starling::pagmo_bridge
