#include "starling/core/memory_limits.hpp"

#include "starling/core/parameters.hpp"

#include <fmt/format.h>

#include <unistd.h>
#include <cstdlib>
#include <iterator>
#include <string>

namespace starling {

std::uint64_t memory_limit_bytes() {
    std::uint64_t bytes = 0;
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) bytes = std::uint64_t(pages) * std::uint64_t(page);
    if (const char* text = std::getenv("STARLING_MEMORY_LIMIT")) {
        char* end = nullptr;
        const double limit = std::strtod(text, &end);
        if (end != text && limit > 0.0 && (bytes == 0 || limit < double(bytes)))
            bytes = std::uint64_t(limit);
    }
    return bytes;
}

std::string human_bytes(double bytes) {
    const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    std::size_t u = 0;
    while (bytes >= 1000.0 && u + 1 < std::size(units)) {
        bytes /= 1000.0;
        ++u;
    }
    return u == 0 ? fmt::format("{:.0f} bytes", bytes) : fmt::format("{:.3g} {}", bytes, units[u]);
}

void require_memory(const ConfigLocation& where, const std::string& what, double bytes,
                    const std::string& advice) {
    const std::uint64_t limit = memory_limit_bytes();
    if (limit == 0 || bytes <= double(limit)) return;
    throw ConfigError(
        where, fmt::format("{} would need about {} of memory; this machine has {}{}: "
                           "{}",
                           what, human_bytes(bytes), human_bytes(double(limit)),
                           std::getenv("STARLING_MEMORY_LIMIT") ? " (STARLING_MEMORY_LIMIT)" : "",
                           advice));
}

void require_population_memory(const ParameterSet& parameters, std::size_t dimension,
                               const std::string& file, const std::string& key_prefix,
                               const std::string& context) {
    for (const char* key : {"population", "initial_population"}) {
        const auto found = parameters.values().find(key);
        if (found == parameters.values().end()) continue;
        if (!std::holds_alternative<std::int64_t>(found->second)) continue;
        const std::int64_t count = std::get<std::int64_t>(found->second);
        const double population = double(count);
        require_memory({file, key_prefix + key},
                       fmt::format("{} {} x {} coordinates ({}), in about {:g} working copies,",
                                   key, count, dimension, context, population_copies),
                       population * double(dimension) * 8.0 * population_copies,
                       fmt::format("lower {} or the problem's dimension", key));
    }
}

}  // namespace starling
