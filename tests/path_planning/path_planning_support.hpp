#pragma once
// Helpers for the path-planning tests: temporary folders, small files, CSV tables, running the
// `starling` executable.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace starling::testing {

// A fresh folder under the system's temporary directory, removed at the end of the test.
class TemporaryFolder {
  public:
    TemporaryFolder() {
        std::random_device device;
        path_ = std::filesystem::temp_directory_path() /
                ("starling-path-test-" + std::to_string(device()) + std::to_string(device()));
        std::filesystem::create_directories(path_);
    }
    ~TemporaryFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const auto file = path_ / name;
        std::ofstream(file) << text;
        return file;
    }

  private:
    std::filesystem::path path_;
};

// A CSV file as columns of text, by header name.
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    std::size_t index(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        FAIL("CSV column missing: " << name);
        return 0;
    }
    double number(std::size_t row, const std::string& name) const {
        return std::stod(rows[row][index(name)]);
    }
    const std::string& text(std::size_t row, const std::string& name) const {
        return rows[row][index(name)];
    }
};

inline CsvTable read_csv_text(std::istream& in) {
    CsvTable t;
    std::string line;
    auto split = [](const std::string& l) {
        std::vector<std::string> out;
        std::string field;
        std::istringstream s(l);
        while (std::getline(s, field, ','))
            out.push_back(field);
        return out;
    };
    if (std::getline(in, line)) t.header = split(line);
    while (std::getline(in, line))
        if (!line.empty()) t.rows.push_back(split(line));
    return t;
}

inline CsvTable read_csv(const std::filesystem::path& file) {
    std::ifstream in(file);
    REQUIRE(in.good());
    return read_csv_text(in);
}

// Relative agreement, with infinities equal only to themselves.
inline bool agrees(double value, double expected, double relative = 1e-9) {
    if (std::isinf(expected) || std::isinf(value)) return value == expected;
    return std::abs(value - expected) <= relative * std::max(std::abs(expected), 1e-3);
}

inline std::filesystem::path source_path(const std::string& relative) {
    return std::filesystem::path(STARLING_SOURCE_DIR) / relative;
}

inline std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What one run of the `starling` executable gave: its exit status and what it printed.
struct Outcome {
    int status = -1;
    std::string out;
    std::string err;
};

// Runs `starling ARGUMENTS` from the source folder, as a user does, with `environment` (e.g.
// "NAME=value OTHER=value") set for it.
inline Outcome run_starling(const std::string& arguments, const TemporaryFolder& folder,
                            const std::string& environment = "") {
    const auto out = folder.path() / "stdout.txt", err = folder.path() / "stderr.txt";
    const std::string command = std::string("cd '") + STARLING_SOURCE_DIR + "' && env " +
                                environment + " '" + STARLING_EXECUTABLE + "' " + arguments +
                                " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int raw = std::system(command.c_str());
    Outcome o;
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = slurp(out);
    o.err = slurp(err);
    return o;
}

}  // namespace starling::testing
