#pragma once
// What the statistics compare: one parser for the experiment file's statistics.metric and
// `starling stats --metric`, so that both accept and refuse the same texts.

#include <optional>
#include <string>

namespace starling {

struct Metric {
    enum class Kind { fitness, error, term };
    Kind kind = Kind::fitness;
    std::string term;  // for Kind::term: the cost term's name

    // "fitness", "error" (fitness - the problem's known optimum) or "term:<name>" (a non-empty
    // name); nothing for any other text.
    static std::optional<Metric> parse(const std::string& text);
};

// How a metric is written, for error messages.
inline constexpr const char* metric_choices = "fitness, error or term:<name>";

}  // namespace starling
