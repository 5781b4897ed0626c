#include "starling/experiment/metric.hpp"

namespace starling {

std::optional<Metric> Metric::parse(const std::string& text) {
    if (text == "fitness") return Metric{Kind::fitness, {}};
    if (text == "error") return Metric{Kind::error, {}};
    const std::string prefix = "term:";
    if (text.rfind(prefix, 0) == 0 && text.size() > prefix.size())
        return Metric{Kind::term, text.substr(prefix.size())};
    return std::nullopt;
}

}  // namespace starling
