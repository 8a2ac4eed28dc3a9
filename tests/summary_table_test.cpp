// The per-joint table of eomgen simulate's summary (simulation/summary_table.hpp):
// numbers right-aligned in fixed-width columns, their units after them, headers
// aligned to the columns, with long coordinate names, negative numbers, words in
// place of numbers and the multi-byte "N·m"; and the same through the CLI.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simulation/summary_table.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// The display column (code points) at which `needle` ends in `line`, searching from
// display column `from`; npos when absent.
size_t end_column(const std::string& line, const std::string& needle, size_t from_byte = 0) {
    const size_t at = line.find(needle, from_byte);
    return at == std::string::npos ? std::string::npos : display_width(line.substr(0, at + needle.size()));
}

TEST(SummaryTable, ExamNumbersRightAlignedUnderTheirHeaders) {
    const std::vector<std::string> names = {"q", "a_very_long_coordinate_name_for_the_carriage", "elbow"};
    const std::vector<std::vector<SummaryCell>> rows = {
        {{"1.00e-03", "rad"}, {"-12.5", "N·m"}, {"3", "W"}},
        {{"2.50e-11", "m"}, {"0.003", "N"}, {"-1234", "W"}},
        {{"passive", ""}, {"-0.0001234", "N·m"}, {"17.25", "W"}}};
    const auto t = lines(summary_table({"joint", "max error", "peak torque", "peak power"}, names, rows));
    ASSERT_EQ(t.size(), 4u);
    for (const auto& l : t) EXPECT_NE(l.back(), ' ') << "trailing blank: '" << l << "'";
    // The names: left-aligned at column 0, the first value column after the longest.
    const size_t name_width = names[1].size();
    EXPECT_EQ(t[0].rfind("joint", 0), 0u);
    for (size_t r = 0; r < names.size(); ++r) {
        EXPECT_EQ(t[r + 1].rfind(names[r], 0), 0u);
        EXPECT_EQ(t[r + 1].substr(names[r].size(), name_width + 2 - names[r].size()),
                  std::string(name_width + 2 - names[r].size(), ' '));
    }
    // Each column: the numbers end in one display column, the units start one after it,
    // and the header ends where the widest unit does.
    const size_t error_end = end_column(t[1], "1.00e-03");
    EXPECT_EQ(end_column(t[2], "2.50e-11"), error_end);
    EXPECT_EQ(end_column(t[0], "max error"), error_end + 4);  // " rad"
    EXPECT_EQ(end_column(t[3], "passive"), error_end + 4);    // a word spans number and unit
    const size_t torque_end = end_column(t[1], "-12.5");
    EXPECT_EQ(end_column(t[2], "0.003"), torque_end);
    EXPECT_EQ(end_column(t[3], "-0.0001234"), torque_end);
    EXPECT_EQ(end_column(t[1], "N·m"), torque_end + 4);
    EXPECT_EQ(end_column(t[2], " N"), torque_end + 2);
    EXPECT_EQ(end_column(t[0], "peak torque"), torque_end + 4);
    const size_t power_end = end_column(t[1], " 3 W") - 2;
    EXPECT_EQ(end_column(t[2], "-1234"), power_end);
    EXPECT_EQ(end_column(t[3], "17.25"), power_end);
    EXPECT_EQ(end_column(t[0], "peak power"), power_end + 2);
    // Every line (the last unit is "W" in each) as wide as the header.
    for (const auto& l : t) EXPECT_EQ(display_width(l), display_width(t[0])) << l;
    // Columns two blanks apart at least: the widest entry of a column follows the
    // previous column's end by exactly two.
    EXPECT_EQ(end_column(t[3], "-0.0001234") - 10, error_end + 4 + 2);
}

TEST(SummaryTable, ExamWideHeaderPushesTheNumbersRight) {
    const auto t = lines(summary_table({"j", "a rather long header"}, {"x", "y"}, {{{"-1", "m"}}, {{"22", "rad"}}}));
    ASSERT_EQ(t.size(), 3u);
    const size_t end = display_width(t[0]);
    EXPECT_EQ(end_column(t[1], "-1"), end - 4);
    EXPECT_EQ(end_column(t[2], "22"), end - 4);
    EXPECT_EQ(end_column(t[2], "rad"), end);
}

TEST(SummaryTable, ExamRejectsRaggedRows) {
    EXPECT_THROW(summary_table({"joint", "a"}, {"x"}, {{{"1", "m"}, {"2", "m"}}}), std::invalid_argument);
    EXPECT_THROW(summary_table({"joint", "a"}, {"x", "y"}, {{{"1", "m"}}}), std::invalid_argument);
}

// Through the CLI: a carriage with a long name (prismatic: m, N) and a pendulum
// (rad, N·m), under PD: every line of the table as wide as its header, the numbers
// of each column ending in one display column.
TEST(SummaryTable, ExamSimulateSummaryAligns) {
    const std::string dir = test::make_temp_dir("summary_table");
    const std::string model = dir + "/long_names.yaml";
    std::ofstream(model) << "name: long_names\n"
                            "gravity: [0, -g, 0]\n"
                            "parameters: {mc: 1, m: 0.2, l: 0.5, g: 9.81}\n"
                            "links:\n"
                            "  - name: cart\n"
                            "    joint: {name: carriage_position_along_the_rail, type: prismatic, axis: [1, 0, 0]}\n"
                            "    mass: mc\n"
                            "  - name: pole\n"
                            "    joint: {name: th, type: revolute, axis: [0, 0, 1]}\n"
                            "    mass: m\n"
                            "    com: [0, l, 0]\n";
    const auto r = test::run_command(test::eomgen_binary() + " simulate " + model +
                                     " --evaluator tape --to '-0.5, -1' --duration 1 --controller pd --noise 2");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto all = lines(r.output);
    size_t head = 0;
    while (head < all.size() && all[head].rfind("joint ", 0) != 0) ++head;
    ASSERT_LT(head + 2, all.size()) << r.output;
    const std::vector<std::string> t(all.begin() + static_cast<long>(head), all.begin() + static_cast<long>(head) + 3);
    EXPECT_EQ(t[2].rfind("th ", 0), 0u) << r.output;
    for (const auto& l : t) EXPECT_EQ(display_width(l), display_width(t[0])) << r.output;
    // Units: the error's (m, rad), the torque's (N, N·m) and the power's W, each
    // column's units starting in one display column.
    auto unit_start = [&](const std::string& l, const std::string& unit, size_t from) {
        return end_column(l, " " + unit + " ", from) - display_width(unit) - 1;
    };
    const size_t e1 = unit_start(t[1], "m", t[1].find("e-")), e2 = unit_start(t[2], "rad", t[2].find("e-"));
    EXPECT_EQ(e1, e2) << r.output;
    const size_t f1 = unit_start(t[1], "N", 0), f2 = unit_start(t[2], "N·m", 0);
    EXPECT_EQ(f1, f2) << r.output;
    EXPECT_EQ(end_column(t[0], "max error"), e1 + 3) << r.output;  // the end of "rad"
    EXPECT_EQ(end_column(t[0], "peak torque"), f1 + 3) << r.output;  // the end of "N·m"
}

}  // namespace
}  // namespace eomgen
