#pragma once
// Genotypes in CSV, one per row, with columns named as in ../shared/data/reference/:
// r1..rN, psi1..psiN, phi1..phiN (spherical-chain), x1..xN, y1..yN, z1..zN (cartesian),
// tx1..txN, ty1..tyN, tz1..tzN (phase-angle), g1..gD for any other encoding. Other columns
// (an `id`, decoded values, costs) are allowed and ignored, except `id`, which is kept.

#include "starling/core/types.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace starling::path_planning {

struct GenotypeTable {
    std::vector<std::string> ids;  // the `id` column, or 1, 2, ... when there is none
    Matrix genotypes;              // one column per row of the file, interleaved per point
    std::size_t points = 0;        // N (0 for g1..gD tables)
};

// The three column prefixes of an encoding, or empty for g1..gD.
std::vector<std::string> genotype_prefixes(const std::string& encoding);

// Reads a genotype table; throws starling::Error naming the file, line and column.
GenotypeTable read_genotype_table(const std::filesystem::path& file, const std::string& encoding);

}  // namespace starling::path_planning
