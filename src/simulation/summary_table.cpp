#include "simulation/summary_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace eomgen {

size_t display_width(const std::string& s) {
    size_t w = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) ++w;  // not a continuation byte
    return w;
}

namespace {

std::string pad_left(const std::string& s, size_t width) {
    const size_t w = display_width(s);
    return std::string(width > w ? width - w : 0, ' ') + s;
}

std::string pad_right(const std::string& s, size_t width) {
    const size_t w = display_width(s);
    return s + std::string(width > w ? width - w : 0, ' ');
}

}  // namespace

std::string summary_table(const std::vector<std::string>& headers, const std::vector<std::string>& names,
                          const std::vector<std::vector<SummaryCell>>& rows) {
    if (headers.empty() || rows.size() != names.size())
        throw std::invalid_argument("summary_table: a name per row and a header per column");
    const size_t columns = headers.size() - 1;
    for (const auto& row : rows)
        if (row.size() != columns) throw std::invalid_argument("summary_table: a cell per column");
    size_t name_width = display_width(headers[0]);
    for (const auto& n : names) name_width = std::max(name_width, display_width(n));
    // Per column: the numbers' width, the units' width, the whole width.
    std::vector<size_t> number(columns, 0), unit(columns, 0), width(columns, 0);
    for (size_t k = 0; k < columns; ++k) {
        size_t words = 0;
        for (const auto& row : rows) {
            if (row[k].unit.empty()) {
                words = std::max(words, display_width(row[k].text));
            } else {
                number[k] = std::max(number[k], display_width(row[k].text));
                unit[k] = std::max(unit[k], display_width(row[k].unit));
            }
        }
        const size_t valued = number[k] + (unit[k] ? 1 + unit[k] : 0);
        width[k] = std::max({valued, words, display_width(headers[k + 1])});
        number[k] += width[k] - valued;  // wider headers or words move the numbers right
    }
    auto line = [](std::string s) {
        s.erase(s.find_last_not_of(' ') + 1);
        return s + "\n";
    };
    std::string out;
    std::string head = pad_right(headers[0], name_width);
    for (size_t k = 0; k < columns; ++k) head += "  " + pad_left(headers[k + 1], width[k]);
    out += line(head);
    for (size_t r = 0; r < rows.size(); ++r) {
        std::string s = pad_right(names[r], name_width);
        for (size_t k = 0; k < columns; ++k) {
            const SummaryCell& c = rows[r][k];
            s += "  " + (c.unit.empty() ? pad_left(c.text, width[k])
                                        : pad_left(c.text, number[k]) + " " + pad_right(c.unit, unit[k]));
        }
        out += line(s);
    }
    return out;
}

}  // namespace eomgen
