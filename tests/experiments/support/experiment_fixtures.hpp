#pragma once
// What the experiment tests share: a registry of small test components, a temporary directory,
// and file helpers (reading a file, runs.csv without its wall_seconds column).

#include "starling/algorithms/register.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/experiment/experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

namespace starling::testing {

// Sum of squares with named terms; +inf (infeasible) when x[0] > cliff. Keeps scratch space
// that evaluate() writes, and counts it when two threads use one object at once, which the
// runner must never let happen (each thread works on its own copy).
struct GuardedQuadratic {
    Bounds box;
    double cliff = std::numeric_limits<double>::infinity();
    std::shared_ptr<std::atomic<int>> shared_use = std::make_shared<std::atomic<int>>(0);
    mutable std::vector<double> scratch;
    mutable std::atomic<int> busy{0};

    GuardedQuadratic(Bounds b, double c) : box(std::move(b)), cliff(c) {}
    GuardedQuadratic(const GuardedQuadratic& o)
        : box(o.box), cliff(o.cliff), shared_use(o.shared_use), scratch(o.scratch) {}

    std::string name() const { return "guarded-quadratic"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        if (busy.fetch_add(1) != 0) shared_use->fetch_add(1);
        scratch.assign(x.begin(), x.end());
        double s = 0;
        for (double v : scratch)
            s += v * v;
        busy.fetch_sub(1);
        return x[0] > cliff ? std::numeric_limits<double>::infinity() : s;
    }
    Evaluation terms(std::span<const double> x) const {
        const double f = evaluate(x);
        return {f, std::isfinite(f), {{"squares", f}, {"first", x[0]}}};
    }
};

// Every point is infinitely bad: the best fitness of every run is +inf.
struct Void {
    Bounds box = Bounds::uniform(2, -1, 1);
    std::string name() const { return "void"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double>) const {
        return std::numeric_limits<double>::infinity();
    }
};

// Throws on its n-th evaluation, to check that a failing run is reported with its identity.
struct Faulty {
    Bounds box = Bounds::uniform(2, -1, 1);
    std::string name() const { return "faulty"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double>) const { throw Error("the faulty problem failed"); }
};

inline std::shared_ptr<std::atomic<int>>& shared_use_counter() {
    static auto counter = std::make_shared<std::atomic<int>>(0);
    return counter;
}

inline Registry test_registry() {
    Registry r;
    encodings::register_components(r);
    algorithms::register_components(r);
    r.add(ProblemEntry{{"quadratic",
                        "sum of squares, infeasible past a cliff",
                        {integer_parameter("dimension", 4, 1, 100, "D"),
                         real_parameter("cliff", 10.0, {}, {}, "x[0] above it is infeasible")}},
                       [](const ParameterSet& p, const ProblemContext&) {
                           GuardedQuadratic q(
                               Bounds::uniform(std::size_t(p.integer("dimension")), -5, 5),
                               p.real("cliff"));
                           q.shared_use = shared_use_counter();
                           return AnyProblem(std::move(q));
                       }});
    r.add(ProblemEntry{{"void", "always +inf", {}}, [](const ParameterSet&, const ProblemContext&) {
                           return AnyProblem(Void{});
                       }});
    r.add(ProblemEntry{{"faulty", "throws", {}}, [](const ParameterSet&, const ProblemContext&) {
                           return AnyProblem(Faulty{});
                       }});
    return r;
}

inline Experiment parse_text(const std::string& text, const Registry& registry,
                             const std::string& file = "exp.yaml") {
    return parse_experiment(YAML::Load(text), file, registry);
}

// A fresh directory under the system's temporary folder, removed with everything in it.
class TemporaryDirectory {
  public:
    TemporaryDirectory() {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::temp_directory_path() /
                ("starling-experiments-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TemporaryDirectory() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  private:
    std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
}

// runs.csv with the wall_seconds column removed: the part that must not depend on the number of
// threads or on interruptions. (Labels in these tests hold no commas, so splitting is safe.)
inline std::string csv_without_wall_time(const std::string& csv) {
    std::istringstream in(csv);
    std::string line, out;
    std::size_t wall = std::string::npos;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::size_t start = 0;
        while (true) {
            const auto comma = line.find(',', start);
            fields.push_back(line.substr(start, comma - start));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        if (wall == std::string::npos)
            for (std::size_t i = 0; i < fields.size(); ++i)
                if (fields[i] == "wall_seconds") wall = i;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (i == wall) continue;
            out += fields[i];
            out += i + 1 < fields.size() ? "," : "";
        }
        out += "\n";
    }
    return out;
}

}  // namespace starling::testing
