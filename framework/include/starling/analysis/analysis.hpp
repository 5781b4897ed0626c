#pragma once
// The statistics of a results directory: per problem x algorithm summaries and the tests of
// every algorithm against a reference, plus the Friedman test over problems. This is the stage
// between the tidy results (results.hpp) and the tables (tables.hpp).

#include "starling/analysis/statistics.hpp"
#include "starling/experiment/results.hpp"

#include <string>
#include <vector>

namespace starling {

struct CellAnalysis {
    stats::Summary summary;
    std::size_t feasible = 0;   // runs whose best solution is feasible
    double success_rate = 0.0;  // feasible / runs present (NaN when none)
    // The mean constraint violation of the infeasible runs' best solutions (NaN when every run
    // present is feasible): how far from flyable the failures ended.
    double infeasible_violation = 0.0;
    stats::TestResult t_test;  // against the reference, paired by run index
    stats::TestResult wilcoxon;
};

struct Analysis {
    std::vector<std::string> problems;
    std::vector<std::string> algorithms;
    std::string metric;
    std::size_t reference = 0;  // algorithm index
    double alpha = 0.05;
    std::vector<std::vector<CellAnalysis>> cells;  // [problem][algorithm]
    // Friedman over the problems on each cell's mean (NA note when fewer than two problems).
    stats::FriedmanResult friedman;
    std::size_t missing_runs = 0;  // runs of the matrix absent from the directory
};

struct AnalysisOptions {
    std::string reference;        // algorithm label; empty: the experiment's statistics.reference
    std::optional<double> alpha;  // default: the experiment's statistics.alpha
};

Analysis analyze(const results::ResultSet& results, const AnalysisOptions& options = {});

}  // namespace starling
