#pragma once
// Limits checked before memory is taken: a size a user wrote (a population, a number of runs, a
// trace) that this machine cannot hold is a ConfigError naming the key, the value and what it
// would need, never std::bad_alloc in the middle of a run.

#include "starling/core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace starling {

// Physical memory of this machine in bytes (sysconf), or 0 when unknown. STARLING_MEMORY_LIMIT
// (bytes, e.g. 2e9) lowers it, for a shared machine or a test.
std::uint64_t memory_limit_bytes();

// "1.5 GB", "640 TB".
std::string human_bytes(double bytes);

// Throws ConfigError at `where` when `bytes` exceed memory_limit_bytes(). `what` says what the
// memory is for ("100000 particles x 3000 coordinates"), `advice` what to lower.
void require_memory(const ConfigLocation& where, const std::string& what, double bytes,
                    const std::string& advice);

class ParameterSet;

// The population sizes among an algorithm's parameters (`population`, `initial_population`; 0,
// the algorithm's own default, is not checked) times the genotype dimension, in
// population_copies working copies of doubles, must fit in memory. The key in an error is
// key_prefix + the parameter's name, in `file`; `context` names the problem.
void require_population_memory(const ParameterSet& parameters, std::size_t dimension,
                               const std::string& file, const std::string& key_prefix,
                               const std::string& context);

// The most runs one experiment may expand to (runs x problems x algorithms).
inline constexpr std::uint64_t max_experiment_runs = 10'000'000;
// The most trace points one run keeps in memory and writes; beyond it the trace keeps every
// other point and doubles its stride (docs/results-format.md).
inline constexpr std::size_t max_trace_points = std::size_t(1) << 20;
// Working copies of a population an optimizer may hold (positions, velocities, bests, trials,
// decoded decisions): the estimate behind the population check.
inline constexpr double population_copies = 8.0;

}  // namespace starling
