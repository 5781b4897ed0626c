#include "genotype_table.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace starling::path_planning {

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) {
        const auto first = field.find_first_not_of(" \t\r");
        const auto last = field.find_last_not_of(" \t\r");
        fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
    }
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

}  // namespace

std::vector<std::string> genotype_prefixes(const std::string& encoding) {
    if (encoding == "spherical-chain") return {"r", "psi", "phi"};
    if (encoding == "cartesian") return {"x", "y", "z"};
    if (encoding == "phase-angle") return {"tx", "ty", "tz"};
    return {};
}

// Long but linear: the header, then each row checked cell by cell, every error naming the
// file, line and column; split, the checks would lose the context their messages need.
GenotypeTable read_genotype_table(const std::filesystem::path& file, const std::string& encoding) {
    std::ifstream in(file);
    if (!in) throw Error(fmt::format("genotypes '{}': cannot open the file", file.string()));
    std::string line;
    std::size_t line_number = 0;
    std::vector<std::string> header;
    while (header.empty() && std::getline(in, line)) {
        ++line_number;
        if (line.find_first_not_of(" \t\r") != std::string::npos) header = split_csv_line(line);
    }
    if (header.empty())
        throw Error(fmt::format("genotypes '{}': the file is empty", file.string()));
    std::map<std::string, std::size_t> column;
    for (std::size_t i = 0; i < header.size(); ++i)
        column[header[i]] = i;

    // Which columns make the genotype, in genotype order.
    GenotypeTable table;
    std::vector<std::size_t> order;
    const auto prefixes = genotype_prefixes(encoding);
    if (!prefixes.empty()) {
        while (column.count(fmt::format("{}{}", prefixes[0], table.points + 1)))
            ++table.points;
        if (table.points == 0)
            throw Error(
                fmt::format("genotypes '{}': no column '{}1'; the {} encoding's columns "
                            "are {}1..{}N, {}1..{}N, {}1..{}N",
                            file.string(), prefixes[0], encoding, prefixes[0], prefixes[0],
                            prefixes[1], prefixes[1], prefixes[2], prefixes[2]));
        for (std::size_t k = 1; k <= table.points; ++k)
            for (const auto& prefix : prefixes) {
                const std::string name = fmt::format("{}{}", prefix, k);
                if (!column.count(name))
                    throw Error(
                        fmt::format("genotypes '{}': column '{}' is missing ({} points "
                                    "from the '{}' columns)",
                                    file.string(), name, table.points, prefixes[0]));
                order.push_back(column[name]);
            }
    } else {
        for (auto it = column.find("g1"); it != column.end();
             it = column.find(fmt::format("g{}", order.size() + 1)))
            order.push_back(it->second);
        if (order.empty())
            throw Error(
                fmt::format("genotypes '{}': no column 'g1'; for encoding '{}' the "
                            "columns are g1..gD in genotype order",
                            file.string(), encoding));
    }
    const auto id = column.find("id");

    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const auto fields = split_csv_line(line);
        if (fields.size() != header.size())
            throw Error(fmt::format("genotypes '{}', line {}: {} fields, the header has {}",
                                    file.string(), line_number, fields.size(), header.size()));
        std::vector<double> values;
        for (std::size_t i : order) {
            const std::string& text = fields[i];
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || std::isnan(v))
                throw Error(
                    fmt::format("genotypes '{}', line {}, column '{}': '{}' is not a "
                                "number",
                                file.string(), line_number, header[i], text));
            values.push_back(v);
        }
        rows.push_back(std::move(values));
        table.ids.push_back(id != column.end() ? fields[id->second]
                                               : fmt::format("{}", rows.size()));
    }
    if (rows.empty())
        throw Error(fmt::format("genotypes '{}': no rows after the header", file.string()));
    table.genotypes.resize(Eigen::Index(order.size()), Eigen::Index(rows.size()));
    for (std::size_t j = 0; j < rows.size(); ++j)
        for (std::size_t i = 0; i < order.size(); ++i)
            table.genotypes(Eigen::Index(i), Eigen::Index(j)) = rows[j][i];
    return table;
}

}  // namespace starling::path_planning
