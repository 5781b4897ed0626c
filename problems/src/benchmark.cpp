#include "starling/problems/benchmark.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace starling::problems {

namespace {

// Factories see parameters, not the file they came from; the key names the parameter.
ConfigLocation parameter(const char* name) {
    return ConfigLocation{"", name};
}

}  // namespace

std::string to_string(Shift shift) {
    switch (shift) {
        case Shift::none:
            return "none";
        case Shift::random:
            return "random";
        case Shift::given:
            return "given";
    }
    return "none";
}

std::size_t checked_dimension(const FunctionInfo& info, std::size_t dimension) {
    if (dimension < info.min_dimension || dimension > max_dimension)
        throw ConfigError(parameter("dimension"),
                          fmt::format("{} needs a dimension in [{}, {}], got {}", info.name,
                                      info.min_dimension, max_dimension, dimension));
    return dimension;
}

ShiftRotation make_shift_rotation(const FunctionInfo& info, const BenchmarkOptions& options,
                                  const Bounds& box, const Vector& native_optimum) {
    const Eigen::Index n = Eigen::Index(options.dimension);
    std::optional<Vector> optimum;
    switch (options.shift) {
        case Shift::none:
        case Shift::random:
            if (options.optimum.size() != 0)
                throw ConfigError(parameter("optimum"),
                                  fmt::format("{}: 'optimum' is only read with shift: given "
                                              "(shift is {})",
                                              info.name, to_string(options.shift)));
            if (options.shift == Shift::random) optimum = random_optimum(box, options.shift_seed);
            break;
        case Shift::given:
            if (options.optimum.size() != n)
                throw ConfigError(parameter("optimum"),
                                  fmt::format("{}: shift: given needs an optimum of {} values (the "
                                              "dimension), got {}",
                                              info.name, n, options.optimum.size()));
            for (Eigen::Index i = 0; i < n; ++i) {
                const double v = options.optimum[i];
                if (!(v >= box.lower[i] && v <= box.upper[i]))
                    throw ConfigError(
                        parameter("optimum"),
                        fmt::format("{}: optimum[{}] = {} is outside the box [{}, {}]", info.name,
                                    i, v, box.lower[i], box.upper[i]));
            }
            optimum = options.optimum;
            break;
    }

    std::optional<Matrix> rotation;
    if (options.rotate) {
        if (options.dimension > max_rotation_dimension)
            throw ConfigError(parameter("rotation"),
                              fmt::format("{}: rotation needs a dimension <= {} (a dense D x D "
                                          "matrix), got {}",
                                          info.name, max_rotation_dimension, options.dimension));
        rotation = random_rotation(options.dimension, options.rotation_seed);
    }
    return ShiftRotation(native_optimum, std::move(optimum), std::move(rotation));
}

}  // namespace starling::problems
