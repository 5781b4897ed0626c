#pragma once
// When a run ends: the first of these limits to be reached. Unset limits do not apply; at
// least one must be set.

#include <cstdint>
#include <optional>
#include <string>

namespace starling {

struct Termination {
    std::optional<std::uint64_t> evaluations;  // exact: no evaluation beyond it is made
    std::optional<std::uint64_t> iterations;   // generations after the initial population
    std::optional<double> target;              // stop once best fitness <= target
    std::optional<double> seconds;             // wall time, checked at every iteration end

    bool any() const { return evaluations || iterations || target || seconds; }
    std::string describe() const;
};

enum class StopReason { none, evaluations, iterations, target, seconds, observer, optimizer };
std::string to_string(StopReason reason);

}  // namespace starling
