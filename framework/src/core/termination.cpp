#include "starling/core/termination.hpp"

#include <fmt/format.h>

namespace starling {

std::string Termination::describe() const {
    std::string out;
    auto add = [&out](const std::string& part) { out += out.empty() ? part : ", " + part; };
    if (evaluations) add(fmt::format("{} evaluations", *evaluations));
    if (iterations) add(fmt::format("{} iterations", *iterations));
    if (target) add(fmt::format("target {}", *target));
    if (seconds) add(fmt::format("{} s", *seconds));
    return out.empty() ? "no limit" : out;
}

std::string to_string(StopReason reason) {
    switch (reason) {
        case StopReason::none:
            return "none";
        case StopReason::evaluations:
            return "evaluations";
        case StopReason::iterations:
            return "iterations";
        case StopReason::target:
            return "target";
        case StopReason::seconds:
            return "seconds";
        case StopReason::observer:
            return "observer";
        case StopReason::optimizer:
            return "optimizer";
    }
    return "unknown";
}

}  // namespace starling
