// Built by check_native_flags.sh with the `native` preset's flags: a pagmo cmaes made and
// destroyed on this side of Debian's libpagmo (its Eigen matrices cross the boundary), then
// evolved a few generations on a pagmo problem. Exits 0 when nothing crashed.
#include "starling/pagmo/isa_guard.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problems/rosenbrock.hpp>

#include <iostream>

int main() {
    pagmo::cmaes made_here(20, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, false, true, 3u);
    pagmo::algorithm algorithm{made_here};
    pagmo::population population{pagmo::rosenbrock{5}, 20, 7u};
    population = algorithm.evolve(population);
    std::cout << algorithm.get_name() << ": best " << population.champion_f()[0] << "\n";
    return population.champion_f()[0] < 1e6 ? 0 : 1;
}
