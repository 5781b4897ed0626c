// Shift and rotation: seeded, inside the box, orthogonal, and keeping f* at the moved optimum.

#include "starling/problems/shift_rotation.hpp"
#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/core/registry.hpp"
#include "starling/problems/benchmark.hpp"
#include "starling/problems/register.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace starling;
using namespace starling::problems;

namespace {

AnyProblem make(const std::string& name, std::map<std::string, ParameterValue> given) {
    Registry registry;
    register_components(registry);
    const ProblemEntry& entry = registry.problem(name);
    return entry.make(resolve_parameters(entry.info, given, {"test", ""}), {});
}

Vector random_point(const Bounds& box, std::uint64_t seed) {
    Random random(seed);
    Vector x(box.lower.size());
    for (Eigen::Index i = 0; i < x.size(); ++i)
        x[i] = random.uniform(box.lower[i], box.upper[i]);
    return x;
}

}  // namespace

TEST_CASE("a random optimum lies in the central 80% of the box and depends only on its seed") {
    const Bounds box(Vector::Constant(50, -5.0), Vector::LinSpaced(50, 1.0, 600.0));
    const Vector o = random_optimum(box, 7);
    for (Eigen::Index i = 0; i < o.size(); ++i) {
        const double w = box.upper[i] - box.lower[i];
        CHECK(o[i] >= box.lower[i] + 0.1 * w);
        CHECK(o[i] <= box.upper[i] - 0.1 * w);
    }
    CHECK(random_optimum(box, 7) == o);
    CHECK(random_optimum(box, 8) != o);
    // Not clustered at the centre: over 50 coordinates some land far from it.
    const Vector relative = ((o - box.lower).array() / (box.upper - box.lower).array()).matrix();
    CHECK(relative.minCoeff() < 0.3);
    CHECK(relative.maxCoeff() > 0.7);
}

TEST_CASE("a random optimum follows the documented seed derivation") {
    // tests/problems/reference_values.py re-implements mt19937_64, Random::uniform and
    // splitmix64(seed ^ fnv1a64("shift")) in Python and prints this point.
    const Vector o = random_optimum(Bounds::uniform(3, -5.12, 5.12), 42);
    CHECK(o[0] == Approx(1.4252809597397729).epsilon(1e-15));
    CHECK(o[1] == Approx(-2.7115778782138587).epsilon(1e-15));
    CHECK(o[2] == Approx(2.7458962886814549).epsilon(1e-15));
}

TEST_CASE("a random rotation is orthogonal and determined by its seed") {
    for (std::size_t d : {1, 2, 3, 10, 64}) {
        const Matrix q = random_rotation(d, 5);
        const auto n = Eigen::Index(d);
        INFO("D = " << d);
        CHECK((q.transpose() * q - Matrix::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-13);
        CHECK((q * q.transpose() - Matrix::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-13);
        CHECK(std::abs(std::abs(q.determinant()) - 1.0) < 1e-12);
        CHECK(random_rotation(d, 5) == q);  // bit for bit
        if (d > 1) {
            CHECK(random_rotation(d, 6) != q);
            CHECK((q - Matrix::Identity(n, n)).cwiseAbs().maxCoeff() > 0.1);
        }
    }
}

TEST_CASE("a random rotation matches numpy's QR with the sign fix on the same normals") {
    // tests/problems/reference_values.py: the normals drawn as documented (column by column,
    // Random::normal, splitmix64(seed ^ fnv1a64("rotation"))), then numpy.linalg.qr (Householder,
    // LAPACK) and columns multiplied by sign(diag R). A different algorithm, the same matrix.
    const double expected[3][3] = {
        {0.77634417829114954, 0.063578647792254736, 0.62709446846416039},
        {-0.57985106653431429, 0.46208343572957289, 0.67100792772021089},
        {-0.24710818981259558, -0.88455449462950664, 0.39560193194457521}};
    const Matrix q = random_rotation(3, 42);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            CHECK(q(i, j) == Approx(expected[i][j]).margin(1e-14));
}

TEST_CASE("shift and rotation keep f* at the moved optimum") {
    const std::vector<std::string> names = {"sphere",   "ellipsoid",      "rosenbrock", "rastrigin",
                                            "ackley",   "griewank",       "schwefel",   "levy",
                                            "zakharov", "styblinski-tang"};
    for (const std::string& name : names) {
        for (const char* shift : {"none", "random"}) {
            for (const char* rotation : {"none", "random"}) {
                INFO(name << " shift " << shift << " rotation " << rotation);
                const AnyProblem plain = make(name, {{"dimension", std::int64_t(12)}});
                const AnyProblem moved = make(name, {{"dimension", std::int64_t(12)},
                                                     {"shift", std::string(shift)},
                                                     {"shift_seed", std::int64_t(3)},
                                                     {"rotation", std::string(rotation)},
                                                     {"rotation_seed", std::int64_t(4)}});
                const auto optimum = moved.known_optimum();
                REQUIRE(optimum);
                CHECK(optimum->value == plain.known_optimum()->value);
                const Vector& o = *optimum->location;
                CHECK(moved.bounds().contains(as_span(o)));
                if (std::string(shift) == "random")
                    CHECK((o - *plain.known_optimum()->location).norm() > 1e-3);
                const double margin = name == "schwefel" ? 1e-10 : 1e-12;
                CHECK(moved.evaluate(as_span(o)) == Approx(optimum->value).margin(margin));
                // No point of the box is better than the optimum (sampled).
                for (std::uint64_t s = 1; s <= 200; ++s) {
                    const Vector x = random_point(moved.bounds(), s);
                    CHECK(moved.evaluate(as_span(x)) > optimum->value);
                }
                // The error term is f - f*.
                const Evaluation e = moved.terms(as_span(o));
                REQUIRE(e.terms.size() == 1);
                CHECK(e.terms[0].name == "error");
                CHECK(e.terms[0].value == Approx(0.0).margin(margin));
            }
        }
    }
}

TEST_CASE("a shifted rotated sphere is the squared distance to its optimum") {
    // Rotation preserves length: |R (x - o)|^2 = |x - o|^2, whatever R is.
    const AnyProblem p = make("sphere", {{"dimension", std::int64_t(20)},
                                         {"shift", std::string("random")},
                                         {"rotation", std::string("random")}});
    const Vector o = *p.known_optimum()->location;
    for (std::uint64_t s = 1; s <= 20; ++s) {
        const Vector x = random_point(p.bounds(), s);
        CHECK(p.evaluate(as_span(x)) == Approx((x - o).squaredNorm()).epsilon(1e-12));
    }
}

TEST_CASE("a rotated function is f(x* + R (x - o)) and differs from the unrotated one") {
    const AnyProblem plain = make("rastrigin", {{"dimension", std::int64_t(6)}});
    const AnyProblem turned =
        make("rastrigin", {{"dimension", std::int64_t(6)}, {"rotation", std::string("random")}});
    const auto* benchmark = turned.extract<Benchmark<Rastrigin>>();
    REQUIRE(benchmark);
    const Matrix* r = benchmark->shift_rotation().rotation();
    REQUIRE(r);
    CHECK(*r == random_rotation(6, 1));  // rotation_seed defaults to 1
    const Vector x = random_point(plain.bounds(), 9);
    const Vector z = *r * x;  // x* = 0, o = 0
    CHECK(turned.evaluate(as_span(x)) == Approx(plain.evaluate(as_span(z))).epsilon(1e-12));
    CHECK(std::abs(turned.evaluate(as_span(x)) - plain.evaluate(as_span(x))) > 1e-3);
}

TEST_CASE("shift: given puts the optimum where the user says") {
    const std::vector<double> where = {1.0, -2.0, 3.5};
    const AnyProblem p =
        make("levy",
             {{"dimension", std::int64_t(3)}, {"shift", std::string("given")}, {"optimum", where}});
    const Vector o = *p.known_optimum()->location;
    CHECK(o == Eigen::Map<const Vector>(where.data(), 3));
    CHECK(p.evaluate(as_span(o)) == Approx(0.0).margin(1e-15));
    // z = x* + (x - o): one step from o is one step from Levy's x* = (1, 1, 1).
    const Vector x = o + Vector::Constant(3, 0.5);
    const Benchmark<Levy> levy(BenchmarkOptions{3});
    const Vector z = Vector::Constant(3, 1.5);
    CHECK(p.evaluate(as_span(x)) == Approx(levy.evaluate(as_span(z))).epsilon(1e-14));
}

TEST_CASE("bad shift and rotation parameters are ConfigErrors naming the parameter") {
    auto expect_error = [](const std::string& name, std::map<std::string, ParameterValue> given,
                           const std::string& key, const std::string& text) {
        try {
            make(name, std::move(given));
            FAIL("no error");
        } catch (const ConfigError& e) {
            CHECK(e.where().key == key);
            CHECK_THAT(e.what(), Catch::Contains(text));
        }
    };
    const std::int64_t d = 3;
    expect_error("sphere",
                 {{"dimension", d},
                  {"shift", std::string("given")},
                  {"optimum", std::vector<double>{1.0, 2.0}}},
                 "optimum", "3 values");
    expect_error("sphere",
                 {{"dimension", d},
                  {"shift", std::string("given")},
                  {"optimum", std::vector<double>{1.0, 2.0, 101.0}}},
                 "optimum", "outside the box");
    expect_error("sphere", {{"dimension", d}, {"optimum", std::vector<double>{1.0, 2.0, 3.0}}},
                 "optimum", "only read with shift: given");
    expect_error("rastrigin",
                 {{"dimension", std::int64_t(max_rotation_dimension + 1)},
                  {"rotation", std::string("random")}},
                 "rotation", "dimension <= 1000");
    // Values the parameter list itself rejects, with the key at fault.
    expect_error("sphere", {{"shift", std::string("sideways")}}, "shift", "sideways");
    expect_error("sphere", {{"shift_seed", std::int64_t(-1)}}, "shift_seed", "out of range");
}
