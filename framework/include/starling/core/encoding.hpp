#pragma once
// The Encoding concept and its type-erased handle AnyEncoding.
//
// An encoding is the one place that knows how a genotype (what the optimizer moves) becomes a
// decision vector (what the problem evaluates). It is built for one problem, from that problem's
// bounds and, for chained encodings, its anchor (start and goal), and defines its own genotype
// box. decode() must always produce a decision vector inside the problem's bounds; each
// encoding states, in words, how it repairs values that would fall outside (repair_rule()).
//
// Required: name(), genotype_bounds(), decision_dimension(), repair_rule() (the repair rule as
// text, e.g. "clamp-chain: ..."), decode(genotype, decision).
// Optional: encode(decision, genotype), for seeding an optimizer with known solutions and for
// the problem's own initial distribution (initialization: problem).
// Optional: periodic_coordinates(), the genotype indices that are angles on a circle (the
// genotype box spans exactly one period there): an optimizer may wrap them round instead of
// clamping them; one that does not treats them as any other coordinate.
// AnyEncoding::decode_batch() decodes a whole population with one virtual call; it calls the
// encoding's decode() once per column.
//
// In 0.1.0 repair_rule() was called repair(); an encoding that still defines repair() is
// accepted for one more release (docs/writing-a-plugin.md, "Migrating from 0.1.0").

#include "starling/core/types.hpp"

#include <concepts>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace starling {

// What an encoding is built from: the problem's decision box and, for chains, its anchor.
struct EncodingContext {
    Bounds decision_bounds;
    std::optional<ChainAnchor> anchor;
};

template <class E>
concept HasRepairRule = requires(const E& e) {
    { e.repair_rule() } -> std::convertible_to<std::string>;
};

// The name in 0.1.0, accepted for one more release.
template <class E>
concept HasRepair010 = requires(const E& e) {
    { e.repair() } -> std::convertible_to<std::string>;
};

template <class E>
concept Encoding = requires(const E& e, std::span<const double> g, std::span<double> x) {
    { e.name() } -> std::convertible_to<std::string>;
    { e.genotype_bounds() } -> std::convertible_to<const Bounds&>;
    { e.decision_dimension() } -> std::convertible_to<std::size_t>;
    e.decode(g, x);
}
&&(HasRepairRule<E> || HasRepair010<E>);

template <class E>
concept HasPeriodicCoordinates = requires(const E& e) {
    { e.periodic_coordinates() } -> std::convertible_to<std::span<const std::size_t>>;
};

template <class E>
concept HasEncode = requires(const E& e, std::span<const double> x, std::span<double> g) {
    e.encode(x, g);
};

class AnyEncoding {
  public:
    AnyEncoding() = default;
    template <Encoding E>
    requires(!std::same_as<std::remove_cvref_t<E>, AnyEncoding>)
        AnyEncoding(E encoding)  // NOLINT: implicit by design
        : self_(std::make_unique<Model<E>>(std::move(encoding))) {}
    AnyEncoding(const AnyEncoding& other) : self_(other.self_ ? other.self_->clone() : nullptr) {}
    AnyEncoding(AnyEncoding&&) noexcept = default;
    AnyEncoding& operator=(const AnyEncoding& other) {
        if (this != &other) self_ = other.self_ ? other.self_->clone() : nullptr;
        return *this;
    }
    AnyEncoding& operator=(AnyEncoding&&) noexcept = default;

    bool empty() const { return !self_; }
    std::string name() const { return self_->name(); }
    const Bounds& genotype_bounds() const { return self_->genotype_bounds(); }
    std::size_t genotype_dimension() const { return genotype_bounds().size(); }
    std::size_t decision_dimension() const { return self_->decision_dimension(); }
    // How the encoding keeps decoded values inside the problem's bounds, in words.
    std::string repair_rule() const { return self_->repair_rule(); }
    [[deprecated("renamed repair_rule() after 0.1.0")]] std::string repair() const {
        return repair_rule();
    }
    void decode(std::span<const double> g, std::span<double> x) const { self_->decode(g, x); }
    // Decodes every column of G into the same column of X. One virtual call per batch.
    void decode_batch(const MatrixView& G, MatrixOut X) const { self_->decode_batch(G, X); }
    bool can_encode() const { return self_->can_encode(); }
    // The genotype indices the encoding declares periodic (empty when it declares none).
    std::span<const std::size_t> periodic_coordinates() const {
        return self_->periodic_coordinates();
    }
    // Throws starling::Error when the encoding has no encode().
    void encode(std::span<const double> x, std::span<double> g) const { self_->encode(x, g); }

    template <class T>
    const T* extract() const {
        auto* model = dynamic_cast<const Model<T>*>(self_.get());
        return model ? &model->value : nullptr;
    }

  private:
    struct Concept {
        virtual ~Concept() = default;
        virtual std::unique_ptr<Concept> clone() const = 0;
        virtual std::string name() const = 0;
        virtual const Bounds& genotype_bounds() const = 0;
        virtual std::size_t decision_dimension() const = 0;
        virtual std::string repair_rule() const = 0;
        virtual void decode(std::span<const double> g, std::span<double> x) const = 0;
        virtual void decode_batch(const MatrixView& G, MatrixOut X) const = 0;
        virtual bool can_encode() const = 0;
        virtual std::span<const std::size_t> periodic_coordinates() const = 0;
        virtual void encode(std::span<const double> x, std::span<double> g) const = 0;
    };
    template <class E>
    struct Model final : Concept {
        explicit Model(E e) : value(std::move(e)) {}
        std::unique_ptr<Concept> clone() const override { return std::make_unique<Model>(value); }
        std::string name() const override { return value.name(); }
        const Bounds& genotype_bounds() const override { return value.genotype_bounds(); }
        std::size_t decision_dimension() const override { return value.decision_dimension(); }
        std::string repair_rule() const override {
            if constexpr (HasRepairRule<E>)
                return value.repair_rule();
            else
                return value.repair();
        }
        void decode(std::span<const double> g, std::span<double> x) const override {
            value.decode(g, x);
        }
        void decode_batch(const MatrixView& G, MatrixOut X) const override {
            for (Eigen::Index j = 0; j < G.cols(); ++j)
                value.decode(column(G, j), column(X, j));
        }
        bool can_encode() const override { return HasEncode<E>; }
        std::span<const std::size_t> periodic_coordinates() const override {
            if constexpr (HasPeriodicCoordinates<E>)
                return value.periodic_coordinates();
            else
                return {};
        }
        void encode(std::span<const double> x, std::span<double> g) const override;
        E value;
    };

    std::unique_ptr<Concept> self_;
};

[[noreturn]] void throw_cannot_encode(const std::string& encoding);

template <class E>
void AnyEncoding::Model<E>::encode(std::span<const double> x, std::span<double> g) const {
    if constexpr (HasEncode<E>)
        value.encode(x, g);
    else
        throw_cannot_encode(value.name());
}

}  // namespace starling
