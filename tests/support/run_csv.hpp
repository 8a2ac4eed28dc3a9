// Reading the CSV that `eomgen simulate --out` writes (a header row of column
// names, then one row of numbers per sample), for the simulation tests.
#pragma once

#include <string>
#include <vector>

namespace eomgen::test {

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    /// The index of the named column (a test failure, and 0, when there is none).
    size_t column(const std::string& name) const;
};

Table read_csv(const std::string& path);

}  // namespace eomgen::test
