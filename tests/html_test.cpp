// The derivation document as HTML (eomgen derive --html): one self-contained page
// (MathML, no downloads or scripts, a viewport for phones); every equation of M, H,
// G, D and of the centripetal and Coriolis coefficients, read back by an
// independent MathML evaluator (tests/support/mathml_evaluator.hpp) with the
// abbreviations taken from the page's own legend, has the value of the derived
// expression at random parameter values and the same symbols; same bytes on every
// run; nothing written for bad input; headless Chromium renders a page that is
// not blank.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "dynamics/base_parameters.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/linearize.hpp"
#include "dynamics/regressor.hpp"
#include "emitters/mathml_syntax.hpp"
#include "model/model_loader.hpp"
#include "support/mathml_evaluator.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace fs = std::filesystem;
using namespace eomgen;
using eomgen::test::run_command;

namespace {

std::string write_html(const std::string& model, const std::string& options = "") {
    const std::string dir = test::make_temp_dir("eomgen-html-test");
    const std::string file = dir + "/doc.html";
    const auto r = run_command(test::eomgen_binary() + " derive " + test::model_path(model) + " -q " + options +
                               " --html " + file);
    EXPECT_EQ(r.status, 0) << r.output;
    return test::read_file(file);
}

/// The MathML inside the block with this id ("" when absent).
std::string equation(const std::string& html, const std::string& id) {
    const size_t at = html.find("id=\"" + id + "\"");
    if (at == std::string::npos) return "";
    const size_t open = html.find('>', html.find("<math", at)) + 1;
    return html.substr(open, html.find("</math>", open) - open);
}

/// The markup right of the last top-level "=" (M12 = M21 = ...), and left of it.
std::pair<std::string, std::string> sides(const std::string& markup) {
    const auto items = test::read_mathml(markup);
    size_t eq = items.size();
    for (size_t k = 0; k < items.size(); ++k)
        if (items[k]->tag == "mo" && items[k]->text == "=") eq = k;
    std::string lhs, rhs;
    for (size_t k = 0; k < items.size(); ++k) (k < eq ? lhs : rhs) += k == eq ? "" : items[k]->markup;
    return {lhs, rhs};
}

double number(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

struct Point {
    std::map<std::string, double> values;  // by identifier markup
    std::map<std::string, std::set<std::string>> names;  // identifier markup -> model names it stands for
    GiNaC::exmap subs;
};

// Random values of every parameter, coordinate, velocity and acceleration (and of
// the `extra` symbols), and the page's abbreviations evaluated from its legend.
Point random_point(const Model& model, const std::string& html, unsigned seed,
                   const std::vector<GiNaC::symbol>& extra = {}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.3, 1.7);
    Point p;
    auto add = [&](const GiNaC::symbol& s) {
        const double v = u(rng);
        p.values[mathml_identifier(s.get_name())] = v;
        p.names[mathml_identifier(s.get_name())] = {s.get_name()};
        p.subs[s] = v;
    };
    for (const auto& par : model.parameters) add(par.symbol);
    for (const auto& e : extra) add(e);
    for (const auto& v : {model.q(), model.qd(), model.qdd()})
        for (const auto& s : v) add(s);
    for (size_t at = html.find("id=\"legend-"); at != std::string::npos; at = html.find("id=\"legend-", at + 1)) {
        const std::string id = html.substr(at + 4, html.find('"', at + 4) - at - 4);
        const auto [lhs, rhs] = sides(equation(html, id));
        p.values[lhs] = test::mathml_value(rhs, p.values);
        for (const auto& ident : test::mathml_identifiers(rhs)) p.names[lhs].insert(p.names.at(ident).begin(), p.names.at(ident).end());
    }
    return p;
}

std::set<std::string> symbol_names(const GiNaC::ex& e) {
    std::set<std::string> out;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) out.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
    return out;
}

std::string id(const std::string& k, int i) { return k + std::to_string(i + 1); }

// These equations on the page (by id): their values at two random points and their symbols.
void expect_equations_match(const Model& model, const std::vector<std::pair<std::string, GiNaC::ex>>& expected,
                            const std::string& html, const std::vector<GiNaC::symbol>& extra = {}) {
    for (unsigned seed : {1u, 2u}) {
        const Point p = random_point(model, html, seed, extra);
        for (const auto& [name, e] : expected) {
            SCOPED_TRACE(name);
            const std::string markup = equation(html, name);
            if (markup.empty() && name[0] != 'M' && name[0] != 'H' && name[0] != 'G' && e.is_zero()) continue;  // zero coefficients of a large model are counted, not printed
            ASSERT_FALSE(markup.empty()) << "no equation " << name;
            const std::string rhs = sides(markup).second;
            const double want = number(e.subs(p.subs));
            double got = NAN;
            ASSERT_NO_THROW(got = test::mathml_value(rhs, p.values)) << rhs;
            EXPECT_NEAR(got, want, 1e-9 * (1 + std::abs(want))) << rhs;
            std::set<std::string> shown;
            for (const auto& ident : test::mathml_identifiers(rhs)) shown.insert(p.names.at(ident).begin(), p.names.at(ident).end());
            EXPECT_EQ(shown, symbol_names(e)) << rhs;
        }
    }
}

// Every result equation of `d` on the page.
void expect_results_match(const Model& model, const Dynamics& d, const std::string& html) {
    const int n = model.dof();
    std::vector<std::pair<std::string, GiNaC::ex>> expected;
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) expected.push_back({id(id("M", i), j), d.M[i][j]});
    for (int i = 0; i < n; ++i) {
        expected.push_back({id("H", i), d.H[i]});
        expected.push_back({id("G", i), d.G[i]});
        expected.push_back({id("gamma", i), d.G[i]});
        for (int j = 0; j < n; ++j) expected.push_back({id(id("h", i), j), d.centripetal_coefficients[i][j]});
        for (size_t p = 0; p < d.coriolis_coefficients[i].size(); ++p)
            expected.push_back({id(id("c", i), static_cast<int>(p)), d.coriolis_coefficients[i][p]});
    }
    bool damped = false;
    for (const auto& e : d.D) damped = damped || !e.is_zero();
    for (int i = 0; damped && i < n; ++i) expected.push_back({id("D", i), d.D[i]});
    expect_equations_match(model, expected, html);
}

}  // namespace

TEST(HtmlDocument, IsOneSelfContainedPageOfMathml) {
    const std::string html = write_html("two_link_planar.yaml");
    ASSERT_FALSE(html.empty());
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"), std::string::npos);
    for (const char* tag : {"<math", "<mi>", "<mfrac>", "<msup>", "<msub>", "<mtable>", "<style>"})
        EXPECT_NE(html.find(tag), std::string::npos) << tag;
    for (const char* forbidden : {"http://", "https://", "<script", "<link", "src=", "@import", "url(", "\\frac", "$"})
        EXPECT_EQ(html.find(forbidden), std::string::npos) << forbidden;
    // Every <math> element is well-formed MathML.
    size_t count = 0;
    for (size_t at = html.find("<math"); at != std::string::npos; at = html.find("<math", at + 1), ++count) {
        const size_t open = html.find('>', at) + 1;
        EXPECT_NO_THROW(test::read_mathml(html.substr(open, html.find("</math>", open) - open))) << at;
    }
    EXPECT_GT(count, 40u);
    // The sections of the derivation, in the LaTeX document's order.
    size_t last = 0;
    for (const char* h : {"<h2>The model", "<h3>Generalized coordinates", "<h2>Kinetic and potential energy",
                          "<h2>The Lagrangian", "<h2>Equations of motion", "<h3>In the form of the generalized"}) {
        const size_t at = html.find(h);
        ASSERT_NE(at, std::string::npos) << h;
        EXPECT_GT(at, last) << h;
        last = at;
    }
    EXPECT_NE(html.find("id=\"legend-C12\""), std::string::npos);
}

TEST(HtmlDocument, TwoLinkArmResultsReadBackToTheDerivedValues) {
    const Model model = load_model(test::model_path("two_link_planar.yaml"));
    const std::string html = write_html("two_link_planar.yaml");
    expect_results_match(model, derive_lagrange(model), html);
    // The lecture notation: M22 is m2 L2^2 / 3 as one term, not a raw expression.
    EXPECT_EQ(sides(equation(html, "M22")).second,
              "<mrow><mfrac><mn>1</mn><mn>3</mn></mfrac><mo>&#x2062;</mo><msub><mi>m</mi><mn>2</mn></msub><mo>&#x2062;</mo>"
              "<msup><mrow><msub><mi>L</mi><mn>2</mn></msub></mrow><mn>2</mn></msup></mrow>");
}

TEST(HtmlDocument, SpatialAndDampedModelsReadBack) {
    for (const char* file : {"scara.yaml", "cart_spring_pendulum.yaml", "two_link_general.yaml"}) {
        SCOPED_TRACE(file);
        const Model model = load_model(test::model_path(file));
        expect_results_match(model, derive_lagrange(model), write_html(file));
    }
}

TEST(HtmlDocument, NewtonEulerAndSmallOscillations) {
    const Model model = load_model(test::model_path("cart_spring_pendulum.yaml"));
    const std::string ne = write_html("cart_spring_pendulum.yaml", "--method newton-euler");
    EXPECT_NE(ne.find("<h2>Newton&#x2013;Euler"), std::string::npos);
    EXPECT_EQ(ne.find("<h2>The Lagrangian"), std::string::npos);
    expect_results_match(model, derive_lagrange(model), ne);
    const std::string lin = write_html("cart_spring_pendulum.yaml", "--linearize");
    EXPECT_NE(lin.find("<h2>Small oscillations"), std::string::npos);
    EXPECT_NE(lin.find("<h3>State space"), std::string::npos);
    const Linearization l = linearize(model, derive_lagrange(model), parse_operating_point(model, ""));
    std::vector<std::pair<std::string, GiNaC::ex>> expected;
    for (int i = 0; i < model.dof(); ++i)
        for (int j = 0; j < model.dof(); ++j) {
            if (j >= i) expected.push_back({id(id("M0-", i), j), l.M0[i][j]});
            expected.push_back({id(id("K", i), j), l.K[i][j]});
            expected.push_back({id(id("D0-", i), j), l.D0[i][j]});
        }
    expect_equations_match(model, expected, lin);
    EXPECT_EQ(write_html("cart_spring_pendulum.yaml").find("Small oscillations"), std::string::npos);
}

// With --regressor the page has the LaTeX document's section on the inertial
// parameters: each base parameter (box pib1, pib2, ...) reads back to the derived
// one, in the standard parameters' names, and --adaptive adds its adaptive form.
TEST(HtmlDocument, BaseParametersReadBackAsTheLatexDocumentShowsThem) {
    for (const std::string name : {"two_link_general.yaml", "scara.yaml", "puma560.yaml"}) {
        SCOPED_TRACE(name);
        const Model model = load_model(test::model_path(name));
        const Regressor r = standard_regressor(model);
        const BaseParameters b = base_parameters(model, r);
        const std::string html = write_html(name, "--regressor --adaptive");
        EXPECT_NE(html.find("<h2>Inertial parameters</h2>"), std::string::npos);
        EXPECT_NE(html.find("<h3>Adaptive-control form</h3>"), std::string::npos);
        std::vector<GiNaC::symbol> standard;
        for (const auto& sp : r.standard) standard.push_back(GiNaC::ex_to<GiNaC::symbol>(sp.symbol));
        std::vector<std::pair<std::string, GiNaC::ex>> expected;
        for (size_t k = 0; k < b.parameters.size(); ++k) expected.push_back({id("pib", static_cast<int>(k)), b.parameters[k]});
        expect_equations_match(model, expected, html, standard);
        EXPECT_EQ(equation(html, id("pib", static_cast<int>(b.parameters.size()))), "");  // no more than those
        // The LaTeX document shows the same number.
        const std::string dir = test::make_temp_dir("eomgen-html-test");
        ASSERT_EQ(run_command(test::eomgen_binary() + " derive " + test::model_path(name) + " -q --regressor --latex " +
                              dir + "/doc.tex")
                      .status,
                  0);
        const std::string tex = test::read_file(dir + "/doc.tex");
        EXPECT_NE(tex.find("\\pi_{b," + std::to_string(b.parameters.size()) + "} &="), std::string::npos);
        EXPECT_EQ(tex.find("\\pi_{b," + std::to_string(b.parameters.size() + 1) + "} &="), std::string::npos);
    }
    EXPECT_EQ(write_html("scara.yaml").find("Inertial parameters"), std::string::npos);
}

TEST(HtmlDocument, SameBytesEveryRunAndStdout) {
    const std::string a = write_html("scara.yaml");
    EXPECT_EQ(a, write_html("scara.yaml"));
    const auto r = run_command(test::eomgen_binary() + " derive " + test::model_path("scara.yaml") + " -q --html -", false);
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.output, a);
}

TEST(HtmlDocument, BadInputWritesNothing) {
    const std::string dir = test::make_temp_dir("eomgen-html-bad");
    const auto r = run_command(test::eomgen_binary() + " derive " + test::source_dir() +
                               "/tests/malformed/bad_joint_type.yaml --html " + dir + "/doc.html");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(": error: "), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/doc.html"));
}

namespace {

uint32_t be32(const std::string& s, size_t at) {
    return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) | (uint32_t(uint8_t(s[at + 2])) << 8) |
           uint32_t(uint8_t(s[at + 3]));
}

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<uint32_t> pixels;  // 0xRRGGBB
};

// An 8-bit RGB or RGBA PNG, decoded (zlib, the five row filters).
Image decode_png(const std::string& png) {
    Image img;
    if (png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw std::runtime_error("not a PNG");
    std::string idat;
    int colour = 0;
    for (size_t at = 8; at + 8 <= png.size();) {
        const uint32_t len = be32(png, at);
        const std::string type = png.substr(at + 4, 4);
        if (type == "IHDR") {
            img.width = be32(png, at + 8);
            img.height = be32(png, at + 12);
            if (png[at + 16] != 8) throw std::runtime_error("bit depth");
            colour = png[at + 17];
        } else if (type == "IDAT") {
            idat += png.substr(at + 8, len);
        }
        at += 12 + len;
    }
    const size_t channels = colour == 6 ? 4 : colour == 2 ? 3 : 0;
    if (channels == 0) throw std::runtime_error("colour type " + std::to_string(colour));
    const size_t stride = img.width * channels;
    std::vector<unsigned char> raw((stride + 1) * img.height);
    uLongf raw_size = raw.size();
    if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
        raw_size != raw.size())
        throw std::runtime_error("inflate");
    std::vector<unsigned char> prev(stride, 0), row(stride);
    for (uint32_t y = 0; y < img.height; ++y) {
        const unsigned char filter = raw[y * (stride + 1)];
        const unsigned char* in = &raw[y * (stride + 1) + 1];
        for (size_t x = 0; x < stride; ++x) {
            const int a = x >= channels ? row[x - channels] : 0, b = prev[x], c = x >= channels ? prev[x - channels] : 0;
            int pred = 0;
            if (filter == 1) pred = a;
            else if (filter == 2) pred = b;
            else if (filter == 3) pred = (a + b) / 2;
            else if (filter == 4) {
                const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
            }
            row[x] = static_cast<unsigned char>(in[x] + pred);
        }
        for (uint32_t x = 0; x < img.width; ++x)
            img.pixels.push_back((uint32_t(row[x * channels]) << 16) | (uint32_t(row[x * channels + 1]) << 8) |
                                 row[x * channels + 2]);
        prev = row;
    }
    return img;
}

}  // namespace

TEST(HtmlDocument, ChromiumRendersAPageThatIsNotBlank) {
    if (run_command("command -v chromium").status != 0) GTEST_SKIP() << "chromium is not installed";
    const std::string dir = test::make_temp_dir("eomgen-html-chromium");
    ASSERT_EQ(run_command(test::eomgen_binary() + " derive -q --html " + dir + "/doc.html").status, 0);
    const auto r = run_command("cd " + dir + " && HOME=" + dir + " timeout 60 chromium --headless --no-sandbox --disable-gpu "
                               "--screenshot=" + dir + "/page.png --window-size=412,2400 file://" + dir + "/doc.html");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string png = test::read_file(dir + "/page.png");
    ASSERT_GT(png.size(), 20000u);
    const Image img = decode_png(png);
    EXPECT_EQ(img.width, 412u);
    EXPECT_EQ(img.height, 2400u);
    std::set<uint32_t> colours(img.pixels.begin(), img.pixels.end());
    size_t dark = 0;
    for (uint32_t p : img.pixels) dark += ((p >> 16) & 255) + ((p >> 8) & 255) + (p & 255) < 300;
    EXPECT_GT(colours.size(), 20u);  // anti-aliased text
    // Text covers a few per cent of a page of equations; a blank or an error page far less.
    EXPECT_GT(dark, img.pixels.size() / 100) << dark << " dark pixels";
    // Dark pixels reach the lower part of the page: the equations, not only the title.
    size_t low_dark = 0;
    for (size_t k = img.pixels.size() / 2; k < img.pixels.size(); ++k) {
        const uint32_t p = img.pixels[k];
        low_dark += ((p >> 16) & 255) + ((p >> 8) & 255) + (p & 255) < 300;
    }
    EXPECT_GT(low_dark, img.pixels.size() / 400);
}
