#include "starling/experiment/shard.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <charconv>
#include <optional>
#include <string_view>

namespace starling {

namespace {

// A whole number written with digits only; std::nullopt for anything else (signs, spaces,
// overflow).
std::optional<std::size_t> digits(std::string_view text) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos)
        return std::nullopt;
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

}  // namespace

std::size_t Shard::size(std::size_t total) const {
    return total / count + (index - 1 < total % count ? 1 : 0);
}

std::string Shard::describe() const {
    return fmt::format("{}/{}", index, count);
}

Shard parse_shard(const std::string& text) {
    const std::string expected =
        "expected I/N, two whole numbers with 1 <= I <= N (e.g. --shard 2/8 for the second of "
        "eight parts)";
    const auto slash = text.find('/');
    if (slash == std::string::npos) throw Error(fmt::format("--shard '{}': {}", text, expected));
    const auto index = digits(std::string_view(text).substr(0, slash));
    const auto count = digits(std::string_view(text).substr(slash + 1));
    if (!index || !count) throw Error(fmt::format("--shard '{}': {}", text, expected));
    if (*count == 0) throw Error(fmt::format("--shard '{}': N must be at least 1", text));
    if (*index == 0 || *index > *count)
        throw Error(
            fmt::format("--shard '{}': I must be between 1 and {} (shards are numbered "
                        "from 1)",
                        text, *count));
    return {*index, *count};
}

nlohmann::json to_json(const Shard& shard) {
    return {{"index", shard.index}, {"count", shard.count}};
}

Shard shard_from_json(const nlohmann::json& j) {
    const auto whole = [&](const char* key) -> std::size_t {
        if (!j.is_object() || !j.contains(key) || !j[key].is_number_unsigned())
            throw Error(
                fmt::format("'shard' must be {{\"index\": I, \"count\": N}}, got {}", j.dump()));
        return j[key].get<std::size_t>();
    };
    Shard shard{whole("index"), whole("count")};
    if (shard.count == 0 || shard.index == 0 || shard.index > shard.count)
        throw Error(
            fmt::format("'shard' {} is not a shard: expected 1 <= index <= count", j.dump()));
    return shard;
}

}  // namespace starling
