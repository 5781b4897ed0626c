#pragma once
// The Optimizer concept and its type-erased handle AnyOptimizer.
//
// An optimizer is any class with name() and a const optimize(Run&) that moves genotypes inside
// run.bounds(), evaluates them through the run and calls run.end_iteration() once per
// generation until run.should_stop(). Its state lives in optimize()'s locals, so one optimizer
// object can serve many runs, on several threads at once.

#include "starling/core/run.hpp"

#include <concepts>
#include <memory>
#include <string>

namespace starling {

template <class O>
concept Optimizer = requires(const O& o, Run& run) {
    { o.name() } -> std::convertible_to<std::string>;
    o.optimize(run);
};

class AnyOptimizer {
  public:
    AnyOptimizer() = default;
    template <Optimizer O>
    requires(!std::same_as<std::remove_cvref_t<O>, AnyOptimizer>)
        AnyOptimizer(O optimizer)  // NOLINT: implicit by design
        : self_(std::make_shared<const Model<O>>(std::move(optimizer))) {}

    bool empty() const { return !self_; }
    std::string name() const { return self_->name(); }
    void optimize(Run& run) const { self_->optimize(run); }

    template <class T>
    const T* extract() const {
        auto* model = dynamic_cast<const Model<T>*>(self_.get());
        return model ? &model->value : nullptr;
    }

  private:
    struct Concept {
        virtual ~Concept() = default;
        virtual std::string name() const = 0;
        virtual void optimize(Run& run) const = 0;
    };
    template <class O>
    struct Model final : Concept {
        explicit Model(O o) : value(std::move(o)) {}
        std::string name() const override { return value.name(); }
        void optimize(Run& run) const override { value.optimize(run); }
        O value;
    };
    // Optimizers are immutable after construction, so copies share one.
    std::shared_ptr<const Concept> self_;
};

}  // namespace starling
