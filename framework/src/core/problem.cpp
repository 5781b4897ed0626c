#include "starling/core/problem.hpp"

#include "starling/core/error.hpp"

namespace starling {

void throw_no_initial_sampler(const std::string& problem) {
    throw Error("problem '" + problem + "' has no initial distribution of its own");
}

}  // namespace starling
