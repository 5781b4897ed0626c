#include "algorithm_catalogue.hpp"

#include "catalogue/recipes.hpp"

namespace starling::pagmo_bridge::detail {

namespace {

// The recipes live in catalogue/, one file per algorithm family. This order is the order in
// which the algorithms are registered.
std::vector<AlgorithmRecipe> build_catalogue() {
    return {
        catalogue::pagmo_pso(),  catalogue::pagmo_pso_gen(), catalogue::pagmo_de(),
        catalogue::pagmo_sade(), catalogue::pagmo_de1220(),  catalogue::pagmo_bee_colony(),
        catalogue::pagmo_sga(),  catalogue::pagmo_cmaes(),   catalogue::pagmo_xnes(),
        catalogue::pagmo_gwo(),  catalogue::pagmo_ihs(),
    };
}

}  // namespace

const std::vector<AlgorithmRecipe>& algorithm_catalogue() {
    static const std::vector<AlgorithmRecipe> catalogue = build_catalogue();
    return catalogue;
}

const AlgorithmRecipe* find_recipe(const std::string& name) {
    for (const auto& recipe : algorithm_catalogue())
        if (recipe.name == name) return &recipe;
    return nullptr;
}

}  // namespace starling::pagmo_bridge::detail
