#include "starling/problems/register.hpp"

#include <numeric>

namespace starling::problems {

namespace {
// Placeholder until the benchmark suite lands.
struct Sphere {
    Bounds box;
    std::string name() const { return "sphere"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        double s = 0;
        for (double v : x) s += v * v;
        return s;
    }
};
}  // namespace

void register_components(Registry& registry) {
    registry.add(ProblemEntry{
        {"sphere", "sum of squares", {integer_parameter("dimension", 10, 1, 10000, "dimension")}},
        [](const ParameterSet& p, const ProblemContext&) {
            return AnyProblem(Sphere{Bounds::uniform(std::size_t(p.integer("dimension")), -100, 100)});
        },
        {}});
}

}  // namespace starling::problems
