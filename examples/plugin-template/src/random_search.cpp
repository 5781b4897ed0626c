// A starling plugin with one optimizer: uniform random search in the genotype box. It shows
// the whole contract an optimizer meets: take randomness from run.random(), evaluate in batches
// through the run, call end_initialization() and end_iteration(), stop when should_stop().

#include "starling/core/optimizer.hpp"
#include "starling/core/registry.hpp"

#include <vector>

namespace template_plugin {

class RandomSearch {
  public:
    explicit RandomSearch(std::size_t batch) : batch_(batch) {}
    std::string name() const { return "random-search"; }

    void optimize(starling::Run& run) const {
        const auto& box = run.bounds();
        starling::Matrix samples(Eigen::Index(run.dimension()), Eigen::Index(batch_));
        std::vector<double> fitness(batch_);
        auto sample = [&] {
            for (Eigen::Index j = 0; j < samples.cols(); ++j)
                for (Eigen::Index d = 0; d < samples.rows(); ++d)
                    samples(d, j) = run.random().uniform(box.lower[d], box.upper[d]);
        };
        sample();
        run.evaluate(samples, fitness);
        run.end_initialization();
        while (!run.should_stop()) {
            sample();
            run.evaluate(samples, fitness);  // the run keeps the best ever seen
            run.end_iteration();
        }
    }

  private:
    std::size_t batch_;
};

void register_components(starling::Registry& registry) {
    registry.add(starling::AlgorithmEntry{
        {"random-search",
         "uniform random search (the plugin template's example)",
         {starling::integer_parameter("population", 100, 1, 1e6, "samples per iteration")}},
        "cartesian",
        "the starling plugin template",
        [](const starling::ParameterSet& p, const starling::Registry&) {
            return starling::AnyOptimizer(RandomSearch(std::size_t(p.integer("population"))));
        }});
}

}  // namespace template_plugin
