// eomgen identify: least-squares estimates of the base parameters from the CSV that
// eomgen simulate writes. The oracle is the model itself: simulate's torques come
// from the Lagrangian dynamics (not from the regressor), and the true base parameters
// are the base expressions evaluated at the model's defaults.
#include <gtest/gtest.h>

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"
#include "support/compare.hpp"

namespace {

using eomgen::test::eomgen_binary;
using eomgen::test::model_path;
using eomgen::test::run_command;

// The true base parameters of a shipped model at its defaults.
std::vector<double> true_base_values(const std::string& file) {
    const eomgen::Model model = eomgen::load_model(model_path(file));
    const eomgen::Regressor r = eomgen::standard_regressor(model);
    const eomgen::BaseParameters b = eomgen::base_parameters(model, r);
    std::vector<double> out;
    for (const auto& v : eomgen::base_values(r, b))
        out.push_back(GiNaC::ex_to<GiNaC::numeric>(v.subs(model.default_values()).evalf()).to_double());
    return out;
}

// A quintic run through via points that move every joint back and forth.
std::string simulate(const std::string& dir, const std::string& model, const std::string& via, const std::string& to) {
    const std::string csv = dir + "/" + model + ".csv";
    const auto r = run_command(eomgen_binary() + " simulate " + model_path(model + ".yaml") +
                               " --evaluator tape --profile quintic --duration 4 --rate 100 -q --via \"" + via +
                               "\" --to \"" + to + "\" --out " + csv);
    EXPECT_EQ(r.status, 0) << r.output;
    return csv;
}

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) out.push_back(f);
    return out;
}

Table read_table(const std::string& path) {
    std::ifstream in(path);
    Table t;
    std::string line;
    std::getline(in, line);
    t.header = split(line);
    while (std::getline(in, line))
        if (!line.empty()) t.rows.push_back(split(line));
    return t;
}

void write_table(const Table& t, const std::string& path) {
    std::ofstream out(path);
    auto put = [&](const std::vector<std::string>& row) {
        for (size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << row[k];
        out << "\n";
    };
    put(t.header);
    for (const auto& r : t.rows) put(r);
}

size_t column(const Table& t, const std::string& name) {
    for (size_t k = 0; k < t.header.size(); ++k)
        if (t.header[k] == name) return k;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

struct IdentifyRun {
    int status;
    std::string output;
    nlohmann::json json;
};

IdentifyRun identify(const std::string& model, const std::string& csv, const std::string& options = "") {
    const std::string json = csv + ".json";
    std::remove(json.c_str());
    const auto r = run_command(eomgen_binary() + " identify " + model_path(model + ".yaml") + " " + csv + " --json " +
                               json + " " + options);
    IdentifyRun out{r.status, r.output, {}};
    const std::string text = eomgen::test::read_file(json);
    if (!text.empty()) out.json = nlohmann::json::parse(text);
    return out;
}

double max_abs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = eomgen::test::worst_of(m, std::abs(x));
    return m;
}

// Noise-free data: the least-squares fit is exact, the estimates are the true values.
TEST(Identification, ExamNoiseFreeSimulateRunsGiveTheTrueBaseParameters) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    struct Case {
        std::string model, via, to;
    };
    for (const Case& c : {Case{"two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7"},
                          Case{"three_link_planar", "1, -1, 2; -0.5, 2, -1; 2, 0.5, 0.4", "0.3, -0.7, -2"}}) {
        SCOPED_TRACE(c.model);
        const std::vector<double> truth = true_base_values(c.model + ".yaml");
        const IdentifyRun r = identify(c.model, simulate(dir, c.model, c.via, c.to));
        ASSERT_EQ(r.status, 0) << r.output;
        // The JSON's shape.
        ASSERT_TRUE(r.json.is_object());
        ASSERT_TRUE(r.json["base"].is_array());
        ASSERT_EQ(r.json["base"].size(), truth.size());
        EXPECT_TRUE(r.json["condition_number"].is_number());
        EXPECT_GE(r.json["condition_number"].get<double>(), 1.0);
        EXPECT_TRUE(r.json["residual_rms"].is_number());
        EXPECT_LT(r.json["residual_rms"].get<double>(), 1e-10);
        EXPECT_EQ(r.json["samples"].get<int>(), 401);
        const double scale = max_abs(truth);
        for (size_t k = 0; k < truth.size(); ++k) {
            const auto& p = r.json["base"][k];
            ASSERT_TRUE(p["expression"].is_string());
            ASSERT_TRUE(p["estimate"].is_number());
            ASSERT_TRUE(p["std"].is_number());
            EXPECT_NEAR(p["estimate"].get<double>(), truth[k], 1e-8 * std::max(std::abs(truth[k]), scale))
                << p["expression"];
            // The summary line: pi_baseK = EXPRESSION: ESTIMATE +- STD (relative ...).
            EXPECT_NE(r.output.find("pi_base" + std::to_string(k + 1) + " = " + p["expression"].get<std::string>() +
                                    ": "),
                      std::string::npos)
                << r.output;
        }
        EXPECT_NE(r.output.find("condition number"), std::string::npos);
        EXPECT_NE(r.output.find("401 samples"), std::string::npos);
    }
    // The exact expressions of the planar two-link arm's grouping.
    const IdentifyRun two = identify("two_link_planar", dir + "/two_link_planar.csv");
    EXPECT_EQ(two.json["base"][2]["expression"], "L1^2*m2+Izz1");
}

// Columns are found by name: reordered columns, extra columns and CRLF line ends give
// the same estimates (to rounding: the evaluation order of the regressor's terms
// follows GiNaC's internal order, which varies from run to run).
TEST(Identification, CheckColumnsByNameInAnyOrder) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    const std::string csv = simulate(dir, "two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7");
    const IdentifyRun plain = identify("two_link_planar", csv);
    ASSERT_EQ(plain.status, 0) << plain.output;
    const Table t = read_table(csv);
    Table shuffled;
    std::vector<size_t> order;
    for (size_t k = t.header.size(); k-- > 0;) order.push_back(k);
    for (size_t k : order) shuffled.header.push_back(t.header[k]);
    shuffled.header.push_back("comment");
    for (const auto& row : t.rows) {
        std::vector<std::string> r;
        for (size_t k : order) r.push_back(row[k]);
        r.push_back("x");
        r.back() += "\r";
        shuffled.rows.push_back(r);
    }
    write_table(shuffled, dir + "/shuffled.csv");
    const IdentifyRun r = identify("two_link_planar", dir + "/shuffled.csv");
    ASSERT_EQ(r.status, 0) << r.output;
    for (size_t k = 0; k < plain.json["base"].size(); ++k)
        EXPECT_NEAR(r.json["base"][k]["estimate"].get<double>(), plain.json["base"][k]["estimate"].get<double>(), 1e-13);
    EXPECT_EQ(r.json["samples"], plain.json["samples"]);
}

// Without the _ddot columns the accelerations come from central differences of
// the velocities (O(h^2): about 3e-3 of the parameters at 100 Hz here).
TEST(Identification, CheckAccelerationsByCentralDifferences) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    const std::vector<double> truth = true_base_values("two_link_planar.yaml");
    Table t = read_table(simulate(dir, "two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7"));
    Table cut;
    for (size_t k = 0; k < t.header.size(); ++k)
        if (t.header[k].find("_ddot") == std::string::npos) cut.header.push_back(t.header[k]);
    for (const auto& row : t.rows) {
        std::vector<std::string> r;
        for (size_t k = 0; k < t.header.size(); ++k)
            if (t.header[k].find("_ddot") == std::string::npos) r.push_back(row[k]);
        cut.rows.push_back(r);
    }
    write_table(cut, dir + "/noddot.csv");
    const IdentifyRun r = identify("two_link_planar", dir + "/noddot.csv");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("central differences"), std::string::npos) << r.output;
    EXPECT_EQ(r.json["samples"].get<int>(), 399);
    double worst = 0;
    for (size_t k = 0; k < truth.size(); ++k)
        worst = eomgen::test::worst_of(worst, std::abs(r.json["base"][k]["estimate"].get<double>() - truth[k]));
    EXPECT_LT(worst, 1e-2 * max_abs(truth));
    EXPECT_GT(worst, 1e-6 * max_abs(truth));  // the differences are not the file's accelerations
}

// Gaussian torque noise: the truth within 3 sigma, the residual RMS the noise level;
// with unequal noise per joint, --reweight finds the ratio of the levels.
TEST(Identification, CheckNoisyTorquesWithinThreeSigma) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    struct Case {
        std::string model, via, to;
        std::vector<double> noise;
        std::string options;
    };
    for (const Case& c :
         {Case{"two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7", {0.05, 0.05}, ""},
          Case{"three_link_planar", "1, -1, 2; -0.5, 2, -1; 2, 0.5, 0.4", "0.3, -0.7, -2", {0.05, 0.05, 0.05}, ""},
          Case{"three_link_planar", "1, -1, 2; -0.5, 2, -1; 2, 0.5, 0.4", "0.3, -0.7, -2", {0.2, 0.05, 0.02},
               "--reweight"}}) {
        SCOPED_TRACE(c.model + " " + c.options);
        const std::vector<double> truth = true_base_values(c.model + ".yaml");
        Table t = read_table(simulate(dir, c.model, c.via, c.to));
        std::mt19937 rng(20261215);
        std::normal_distribution<double> normal(0.0, 1.0);
        const int n = static_cast<int>(c.noise.size());
        std::vector<size_t> tau;
        for (const auto& h : t.header)
            if (h.rfind("tau_", 0) == 0) tau.push_back(column(t, h));
        ASSERT_EQ(static_cast<int>(tau.size()), n);
        for (auto& row : t.rows)
            for (int i = 0; i < n; ++i)
                row[tau[static_cast<size_t>(i)]] =
                    number(std::stod(row[tau[static_cast<size_t>(i)]]) + c.noise[static_cast<size_t>(i)] * normal(rng));
        write_table(t, dir + "/noisy.csv");
        const IdentifyRun r = identify(c.model, dir + "/noisy.csv", c.options);
        ASSERT_EQ(r.status, 0) << r.output;
        int outside = 0;
        for (size_t k = 0; k < truth.size(); ++k) {
            const double e = r.json["base"][k]["estimate"], s = r.json["base"][k]["std"];
            EXPECT_GT(s, 0);
            if (std::abs(e - truth[k]) > 3 * s) ++outside;
            EXPECT_LT(std::abs(e - truth[k]), 5 * s) << r.json["base"][k]["expression"];
        }
        EXPECT_LE(outside, 1) << r.output;
        double mean_square = 0;
        for (double s : c.noise) mean_square += s * s / n;
        EXPECT_NEAR(r.json["residual_rms"].get<double>(), std::sqrt(mean_square), 0.1 * std::sqrt(mean_square));
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(r.json["joints"][i]["residual_rms"].get<double>(), c.noise[static_cast<size_t>(i)],
                        0.15 * c.noise[static_cast<size_t>(i)]);
        if (!c.options.empty()) {
            const double w0 = r.json["joints"][0]["weight"], w2 = r.json["joints"][2]["weight"];
            EXPECT_NEAR(w2 / w0, 10.0, 1.5);
        }
    }
}

// The reported standard deviations are the estimates' spread: over 24 noise seeds the
// empirical standard deviation of each estimate matches the mean reported one.
TEST(Identification, CheckStandardDeviationsMatchTheSpreadOverNoiseSeeds) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    const Table clean = read_table(simulate(dir, "two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7"));
    const size_t t1 = column(clean, "tau_theta1"), t2 = column(clean, "tau_theta2");
    const int runs = 24;
    std::vector<std::vector<double>> estimates;
    std::vector<double> mean_std;
    for (int seed = 1; seed <= runs; ++seed) {
        Table t = clean;
        std::mt19937 rng(static_cast<unsigned>(seed));
        std::normal_distribution<double> normal(0.0, 0.1);
        for (auto& row : t.rows)
            for (size_t c : {t1, t2}) row[c] = number(std::stod(row[c]) + normal(rng));
        write_table(t, dir + "/noisy.csv");
        const IdentifyRun r = identify("two_link_planar", dir + "/noisy.csv");
        ASSERT_EQ(r.status, 0) << r.output;
        std::vector<double> e;
        mean_std.resize(r.json["base"].size());
        for (size_t k = 0; k < r.json["base"].size(); ++k) {
            e.push_back(r.json["base"][k]["estimate"]);
            mean_std[k] += r.json["base"][k]["std"].get<double>() / runs;
        }
        estimates.push_back(e);
    }
    for (size_t k = 0; k < mean_std.size(); ++k) {
        double mean = 0, var = 0;
        for (const auto& e : estimates) mean += e[k] / runs;
        for (const auto& e : estimates) var += (e[k] - mean) * (e[k] - mean) / (runs - 1);
        const double ratio = std::sqrt(var) / mean_std[k];
        EXPECT_GT(ratio, 0.6) << "pi_base" << k + 1;
        EXPECT_LT(ratio, 1.5) << "pi_base" << k + 1;
    }
}

// A joint held still: its inertia and its first moment across the arm never act.
TEST(Identification, ExamJointHeldStillIsNotIdentifiable) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    Table t = read_table(simulate(dir, "two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7"));
    for (const char* c : {"theta1", "theta1_dot", "theta1_ddot"})
        for (auto& row : t.rows) row[column(t, c)] = "0";
    write_table(t, dir + "/still.csv");
    const IdentifyRun r = identify("two_link_planar", dir + "/still.csv");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(r.json.is_null()) << "no JSON written";
    EXPECT_NE(r.output.find("numerical rank 4 < 6"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pi_base2 = mcy1"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pi_base3 = L1^2*m2+Izz1"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("pi_base4"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("pi_base1"), std::string::npos) << r.output;
}

// Malformed data: FILE:LINE:COL, exit 2, nothing written.
TEST(Identification, ExamBadCsvIsLocated) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    Table t = read_table(simulate(dir, "two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7"));
    const std::string good = eomgen::test::read_file(dir + "/two_link_planar.csv");
    struct Case {
        std::string text, expected;
    };
    std::string bad_number = good;
    {
        // Row 3 (line 4), column theta2_dot: "oops".
        std::vector<std::string> lines;
        std::stringstream s(good);
        std::string l;
        while (std::getline(s, l)) lines.push_back(l);
        auto f = split(lines[3]);
        const size_t k = column(t, "theta2_dot");
        size_t col = 1;
        for (size_t j = 0; j < k; ++j) col += f[j].size() + 1;
        f[k] = "oops";
        lines[3].clear();
        for (size_t j = 0; j < f.size(); ++j) lines[3] += (j ? "," : "") + f[j];
        bad_number.clear();
        for (const auto& x : lines) bad_number += x + "\n";
        const std::string where = ":4:" + std::to_string(col) + ": error: column 'theta2_dot': expected a number";
        // The header's fields (simulate's columns, energy flows included).
        const std::string header = good.substr(0, good.find('\n'));
        const long header_fields = 1 + std::count(header.begin(), header.end(), ',');
        EXPECT_EQ(header_fields, 16);
        for (const Case& c :
             {Case{bad_number, where},
              Case{"t,theta1,theta1_dot,theta1_ddot,tau_theta1\n0,0,0,0,0\n",
                   ":1:1: error: missing columns theta2, theta2_dot, tau_theta2"},
              Case{good.substr(0, good.find('\n', good.find('\n') + 1)) + "\n0,1,2\n",
                   ":3:6: error: expected " + std::to_string(header_fields) + " fields as in the header, found 3"},
              Case{"", ":1:1: error: expected a header line"}}) {
            SCOPED_TRACE(c.expected);
            const std::string path = dir + "/bad.csv";
            std::ofstream(path) << c.text;
            const IdentifyRun r = identify("two_link_planar", path);
            EXPECT_EQ(r.status, 2) << r.output;
            EXPECT_NE(r.output.find(path + c.expected), std::string::npos) << r.output;
            EXPECT_TRUE(r.json.is_null()) << "no JSON written";
        }
    }
}

}  // namespace

// Numbers are finite or refused: weights that differ by more than 1e12 are
// refused, weights of any common size are the same as 1; velocities whose squares
// overflow and times so close that the estimated accelerations overflow are refused
// at their line of the file, exit 2, no JSON.
TEST(Identification, ExamExtremeNumbersAreRefusedOrScaled) {
    const std::string dir = eomgen::test::make_temp_dir("identify");
    const std::string csv = simulate(dir, "two_link_planar", "1, -1; -0.5, 2; 2, 0.5", "0.3, -0.7");
    const IdentifyRun plain = identify("two_link_planar", csv);
    ASSERT_EQ(plain.status, 0) << plain.output;
    // (1e-308 is below the smallest normal double: read as the subnormal it is, not 0)
    for (const char* w : {"--weights 1e300,1e300", "--weights 1e-308,1e-308"}) {
        const IdentifyRun big = identify("two_link_planar", csv, w);
        ASSERT_EQ(big.status, 0) << w << "\n" << big.output;
        ASSERT_EQ(big.json["base"].size(), plain.json["base"].size());
        for (size_t j = 0; j < plain.json["base"].size(); ++j)
            EXPECT_NEAR(big.json["base"][j]["estimate"].get<double>(), plain.json["base"][j]["estimate"].get<double>(),
                        1e-9 * (1 + std::abs(plain.json["base"][j]["estimate"].get<double>())))
                << w;
    }
    for (const char* w : {"--weights 1e-100,1", "--weights 1,1e-300"}) {
        const IdentifyRun r = identify("two_link_planar", csv, w);
        EXPECT_EQ(r.status, 2) << w << "\n" << r.output;
        EXPECT_NE(r.output.find("the weights differ by a factor of more than 1e12"), std::string::npos) << r.output;
        EXPECT_TRUE(r.json.is_null());
    }
    // A regressor in extreme units: with g = 1e308 the gravity columns (2,000 entries
    // near 1e308) have norms beyond the double range, and were taken for zero ("does
    // not excite", exit 1). Scaled without overflow, the fit is the one at g = 1e100:
    // the columns free of g (the Izz ones) give the same estimates.
    const IdentifyRun g100 = identify("two_link_planar", csv, "--set g=1e100");
    const IdentifyRun g308 = identify("two_link_planar", csv, "--set g=1e308");
    ASSERT_EQ(g100.status, 0) << g100.output;
    ASSERT_EQ(g308.status, 0) << g308.output;
    int kinetic = 0;
    for (size_t j = 0; j < g308.json["base"].size(); ++j) {
        const double e308 = g308.json["base"][j]["estimate"].get<double>();
        EXPECT_TRUE(std::isfinite(e308)) << j;
        if (g308.json["base"][j]["expression"].get<std::string>().find("Izz") == std::string::npos) continue;
        ++kinetic;
        const double e100 = g100.json["base"][j]["estimate"].get<double>();
        EXPECT_NEAR(e308, e100, 1e-9 * std::abs(e100)) << j;
    }
    EXPECT_EQ(kinetic, 2);
    // Row 5 (line 6): velocities of 1e200.
    Table t = read_table(csv);
    Table fast = t;
    fast.rows[4][column(t, "theta1_dot")] = "1e200";
    write_table(fast, dir + "/fast.csv");
    IdentifyRun r = identify("two_link_planar", dir + "/fast.csv");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(dir + "/fast.csv:6:1: error: the regressor here is not finite"), std::string::npos)
        << r.output;
    // Without the acceleration columns, the first three rows at t = 0, 1e-320, 2e-320
    // (increasing, but the central difference over 2e-320 s overflows at line 3).
    Table close_times;
    std::vector<size_t> kept;
    for (size_t c = 0; c < t.header.size(); ++c)
        if (t.header[c].find("_ddot") == std::string::npos) {
            close_times.header.push_back(t.header[c]);
            kept.push_back(c);
        }
    for (const auto& row : t.rows) {
        std::vector<std::string> r2;
        for (size_t c : kept) r2.push_back(row[c]);
        close_times.rows.push_back(r2);
    }
    ASSERT_EQ(close_times.header[0], "t");
    close_times.rows[0][0] = "0";
    close_times.rows[1][0] = "1e-320";
    close_times.rows[2][0] = "2e-320";
    write_table(close_times, dir + "/close.csv");
    r = identify("two_link_planar", dir + "/close.csv");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(dir + "/close.csv:3:1: error: the acceleration of theta"), std::string::npos) << r.output;
    EXPECT_TRUE(r.json.is_null());
    std::filesystem::remove_all(dir);
}
