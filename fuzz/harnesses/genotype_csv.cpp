// The genotype CSV of `starling evaluate`: bytes to a genotype table, for every encoding's
// column names. A table that reads has one id per column of genotypes, and finite numbers.

#include "fuzz_support.hpp"

#include "../../plugins/path_planning/src/commands/genotype_table.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace starling;
    using namespace starling::path_planning;
    const auto file =
        fuzz::scratch_file({reinterpret_cast<const char*>(data), size}, "genotypes.csv");
    for (const char* encoding : {"spherical-chain", "cartesian", "phase-angle", "hyperspherical"})
        fuzz::refusals_only([&] {
            const GenotypeTable t = read_genotype_table(file, encoding);
            STARLING_FUZZ_CHECK(t.ids.size() == std::size_t(t.genotypes.cols()));
            STARLING_FUZZ_CHECK(t.genotypes.cols() > 0 && t.genotypes.rows() > 0);
            if (t.points > 0) STARLING_FUZZ_CHECK(std::size_t(t.genotypes.rows()) == 3 * t.points);
            for (Eigen::Index c = 0; c < t.genotypes.cols(); ++c)
                for (Eigen::Index r = 0; r < t.genotypes.rows(); ++r)
                    STARLING_FUZZ_CHECK(std::isfinite(t.genotypes(r, c)));
        });
    return 0;
}
