// The gnuplot script of eomgen simulate --plot (simulation/plot.hpp): the torque
// panel only when torques were applied, the dashed reference drawn after (on top
// of) every position curve in a colour of its own, and the CLI's figure of a free
// run a single panel.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "simulation/plot.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

PlotSpec spec(bool reference, bool torques) {
    PlotSpec s;
    s.title = "test";
    s.coordinates = {"shoulder", "carriage", "elbow"};
    s.prismatic = {false, true, false};
    s.reference = reference;
    s.torques = torques;
    return s;
}

std::vector<std::string> lines_starting(const std::string& script, const std::string& prefix) {
    std::vector<std::string> out;
    std::istringstream in(script);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) out.push_back(line);
    return out;
}

// The curves of a `plot` line, split at the commas between them (none inside the
// quoted file names and titles used here).
std::vector<std::string> curves(const std::string& plot_line) {
    std::vector<std::string> out;
    std::string rest = plot_line.substr(5);
    for (size_t at; (at = rest.find(", '")) != std::string::npos; rest = rest.substr(at + 2)) out.push_back(rest.substr(0, at));
    out.push_back(rest);
    return out;
}

// The text after `key ` up to the next blank (or the quoted colour after "lc rgb ").
std::string field(const std::string& curve, const std::string& key) {
    const auto at = curve.find(key + " ");
    if (at == std::string::npos) return "";
    const size_t from = at + key.size() + 1;
    if (curve.compare(from, 4, "rgb ") == 0) return curve.substr(from, curve.find('\'', from + 5) + 1 - from);
    return curve.substr(from, curve.find(' ', from) - from);
}

TEST(Plot, ExamFreeRunHasNoTorquePanel) {
    for (const std::string terminal : {"pngcairo", "png"}) {
        const std::string free = plot_script(spec(false, false), terminal, "/d/run.csv", "/d/p.png");
        EXPECT_EQ(lines_starting(free, "plot ").size(), 1u) << free;
        EXPECT_NE(free.find("set multiplot layout 1,1"), std::string::npos) << free;
        EXPECT_EQ(free.find("torques"), std::string::npos) << free;
        EXPECT_EQ(free.find("tau_"), std::string::npos) << free;
        EXPECT_EQ(free.find(" dt 2 "), std::string::npos) << free;  // no reference either

        const std::string driven = plot_script(spec(true, true), terminal, "/d/run.csv", "/d/p.png");
        const auto plots = lines_starting(driven, "plot ");
        ASSERT_EQ(plots.size(), 2u) << driven;
        EXPECT_NE(driven.find("set multiplot layout 2,1"), std::string::npos) << driven;
        EXPECT_NE(driven.find("set title 'Joint torques'"), std::string::npos) << driven;
        // The torques panel: columns 3n+2 .. 4n+1 (n = 3), one curve per joint.
        const auto torque_curves = curves(plots[1]);
        ASSERT_EQ(torque_curves.size(), 3u) << plots[1];
        for (size_t i = 0; i < 3; ++i)
            EXPECT_NE(torque_curves[i].find("using 1:" + std::to_string(11 + i) + " "), std::string::npos)
                << torque_curves[i];
    }
}

TEST(Plot, ExamReferenceIsDashedAndDrawnOnTop) {
    const std::string script = plot_script(spec(true, true), "pngcairo", "/d/run.csv", "/d/p.png");
    const auto plots = lines_starting(script, "plot ");
    ASSERT_FALSE(plots.empty());
    const auto c = curves(plots[0]);
    ASSERT_EQ(c.size(), 6u) << plots[0];
    std::vector<std::string> position_colour(3), reference_colour(3);
    for (size_t k = 0; k < c.size(); ++k) {
        const bool reference = k >= 3;  // every position first: later curves are drawn over earlier ones
        const size_t joint = k % 3;
        const std::string column = field(c[k], "using").substr(2);
        EXPECT_EQ(column, std::to_string(reference ? 14 + joint : 2 + joint)) << c[k];  // q_ref: 4n+2..; q: 2..
        EXPECT_EQ(field(c[k], "dt"), reference ? "2" : "1") << c[k];
        (reference ? reference_colour : position_colour)[joint] = field(c[k], "lc");
        EXPECT_NE(c[k].find(reference ? "reference'" : "]'"), std::string::npos) << c[k];
    }
    for (size_t j = 0; j < 3; ++j) {
        EXPECT_FALSE(position_colour[j].empty());
        // Where the run tracks its plan exactly the two curves coincide: the dashes
        // must differ in colour from the line under them to be seen.
        EXPECT_NE(reference_colour[j], position_colour[j]) << j;
        for (size_t k = 0; k < 3; ++k)
            if (k != j) {
                EXPECT_NE(position_colour[j], position_colour[k]);
            }
    }
    // The reference lines are thinner than the positions under them.
    EXPECT_LT(std::stod(field(c[3], "lw")), std::stod(field(c[0], "lw")));
}

// Through the CLI: a free run's figure is the positions panel alone (a shorter
// image), a planned run's has the torques too.
TEST(Plot, ExamCliFreeRunDrawsOnePanel) {
    const std::string dir = test::make_temp_dir("plot_cli");
    auto height = [&](const std::string& args) {
        const auto r = test::run_command(test::eomgen_binary() + " simulate --evaluator tape --duration 1 -q " + args +
                                         " --plot " + dir + "/p.png");
        EXPECT_EQ(r.status, 0) << r.output;
        std::ifstream png(dir + "/p.png", std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
        if (bytes.size() < 24 || bytes.compare(12, 4, "IHDR") != 0) {
            ADD_FAILURE() << "not a PNG";
            return 0u;
        }
        unsigned h = 0;
        for (size_t k = 20; k < 24; ++k) h = h << 8 | static_cast<unsigned char>(bytes[k]);
        return h;
    };
    const unsigned free = height("--free --from '1, 0'"), noisy = height("--free --from '1, 0' --noise 0.1"),
                   planned = height("--to '1, 1'");
    EXPECT_GT(free, 300u);
    EXPECT_LT(free, planned);
    EXPECT_EQ(noisy, planned);  // the noise is a torque: it is drawn
}

}  // namespace
}  // namespace eomgen
