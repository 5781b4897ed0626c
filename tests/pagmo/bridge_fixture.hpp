#pragma once
// A registry with the encodings and the pagmo bridge, and a one-call way to run a bridged
// algorithm (bounds checked by the Run).

#include "starling/core/encodings/register.hpp"
#include "starling/core/solve.hpp"
#include "starling/pagmo/register.hpp"

#include "test_problems.hpp"

#include <map>
#include <string>

namespace starling::testing {

inline const Registry& bridge_registry() {
    static const Registry registry = [] {
        Registry r;
        encodings::register_components(r);
        pagmo_bridge::register_components(r);
        return r;
    }();
    return registry;
}

inline AnyOptimizer make_algorithm(const std::string& name,
                                   const std::map<std::string, ParameterValue>& given = {}) {
    const AlgorithmEntry& entry = bridge_registry().algorithm(name);
    return entry.make(resolve_parameters(entry.info, given, {"test", name}), bridge_registry());
}

inline Termination evaluations(std::uint64_t budget) {
    Termination t;
    t.evaluations = budget;
    return t;
}

inline Termination iterations(std::uint64_t count) {
    Termination t;
    t.iterations = count;
    return t;
}

inline RunResult run_bridged(const AnyProblem& problem, const AnyOptimizer& optimizer,
                             const Termination& termination, std::uint64_t seed) {
    return solve(problem, cartesian_for(problem), optimizer, termination, seed, {},
                 RunOptions{true});
}

}  // namespace starling::testing
