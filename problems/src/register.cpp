#include "starling/problems/register.hpp"

#include "starling/problems/benchmark.hpp"
#include "starling/problems/functions.hpp"

namespace starling::problems {

namespace {

// The parameters every benchmark function takes; only the lowest dimension differs.
std::vector<ParameterSpec> benchmark_parameters(const FunctionInfo& info) {
    return {
        integer_parameter("dimension", 10, double(info.min_dimension), double(max_dimension),
                          "number of variables D"),
        choice_parameter("shift", "none", {"none", "random", "given"},
                         "where the optimum is: none (the function's own), random (drawn from "
                         "shift_seed in the central 80% of the box), given (the point 'optimum')"),
        integer_parameter("shift_seed", 1, 0, {}, "seed of the random shift"),
        real_list_parameter("optimum", std::vector<double>{},
                            "with shift: given, the optimum's location (D values inside the box)"),
        choice_parameter("rotation", "none", {"none", "random"},
                         "random: turn the function about its optimum by an orthogonal matrix "
                         "drawn from rotation_seed (D <= 1000)"),
        integer_parameter("rotation_seed", 1, 0, {}, "seed of the random rotation"),
    };
}

BenchmarkOptions benchmark_options(const ParameterSet& p) {
    BenchmarkOptions o;
    o.dimension = std::size_t(p.integer("dimension"));
    const std::string& shift = p.text("shift");
    o.shift = shift == "random" ? Shift::random : shift == "given" ? Shift::given : Shift::none;
    o.shift_seed = std::uint64_t(p.integer("shift_seed"));
    const auto& optimum = p.real_list("optimum");
    o.optimum = Eigen::Map<const Vector>(optimum.data(), Eigen::Index(optimum.size()));
    o.rotate = p.text("rotation") == "random";
    o.rotation_seed = std::uint64_t(p.integer("rotation_seed"));
    return o;
}

template <BenchmarkFunction F>
void add_benchmark(Registry& registry) {
    registry.add(ProblemEntry{
        {std::string(F::info.name), std::string(F::info.summary), benchmark_parameters(F::info)},
        [](const ParameterSet& p, const ProblemContext&) {
            return AnyProblem(Benchmark<F>(benchmark_options(p)));
        },
        {}});
}

}  // namespace

void register_components(Registry& registry) {
    add_benchmark<Sphere>(registry);
    add_benchmark<Ellipsoid>(registry);
    add_benchmark<Rosenbrock>(registry);
    add_benchmark<Rastrigin>(registry);
    add_benchmark<Ackley>(registry);
    add_benchmark<Griewank>(registry);
    add_benchmark<Schwefel>(registry);
    add_benchmark<Levy>(registry);
    add_benchmark<Zakharov>(registry);
    add_benchmark<StyblinskiTang>(registry);
}

}  // namespace starling::problems
