#include "support/run_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace eomgen::test {

size_t Table::column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

Table read_csv(const std::string& path) {
    Table t;
    std::ifstream f(path);
    std::string line, cell;
    if (std::getline(f, line)) {
        std::istringstream s(line);
        while (std::getline(s, cell, ',')) t.header.push_back(cell);
    }
    while (std::getline(f, line)) {
        std::istringstream s(line);
        std::vector<double> row;
        while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
        t.rows.push_back(row);
    }
    return t;
}

}  // namespace eomgen::test
