#pragma once
// One function per algorithm of the pagmo catalogue, each returning its recipe; the files are
// grouped by algorithm family. algorithm_catalogue.cpp gathers them.

#include "../algorithm_catalogue.hpp"

namespace starling::pagmo_bridge::detail::catalogue {

// swarms.cpp: particle swarms, the bee colony and the grey wolves.
AlgorithmRecipe pagmo_pso();
AlgorithmRecipe pagmo_pso_gen();
AlgorithmRecipe pagmo_bee_colony();
AlgorithmRecipe pagmo_gwo();

// differential_evolution.cpp
AlgorithmRecipe pagmo_de();
AlgorithmRecipe pagmo_sade();
AlgorithmRecipe pagmo_de1220();

// genetic_algorithm.cpp
AlgorithmRecipe pagmo_sga();

// evolution_strategies.cpp
AlgorithmRecipe pagmo_cmaes();
AlgorithmRecipe pagmo_xnes();

// harmony_search.cpp
AlgorithmRecipe pagmo_ihs();

}  // namespace starling::pagmo_bridge::detail::catalogue
