// The derivation document (eomgen derive --latex / --pdf): every shipped model's
// LaTeX compiles with pdflatex without a TeX error or an overfull box; the PDF
// renders to a page that is not blank; a TeX error writes nothing and exits 2;
// TeX names follow the parameter's latex key or the default rules.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "emitters/latex_notation.hpp"
#include "emitters/notation.hpp"
#include "simplification/inexact_numbers.hpp"
#include "model/model.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace fs = std::filesystem;
using namespace eomgen;
using eomgen::test::run_command;

namespace {

std::vector<fs::path> shipped_models() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(test::source_dir() + "/models")) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() == ".yaml" && name.find(".expected.") == std::string::npos) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// pdflatex is part of the set-up (scripts/install-deps.sh): its absence is a failure.
void require_tool(const std::string& tool) {
    ASSERT_EQ(run_command("command -v " + tool).status, 0)
        << tool << " is missing: run scripts/install-deps.sh (texlive, poppler-utils)";
}

}  // namespace

TEST(LatexNames, DefaultsAndLatexKey) {
    const Model m = load_model(test::model_path("two_link_general.yaml"));
    EXPECT_EQ(latex_name(m, "theta1"), "\\theta_{1}");
    EXPECT_EQ(latex_name(m, "theta1_dot"), "\\dot{\\theta}_{1}");
    EXPECT_EQ(latex_name(m, "theta2_ddot"), "\\ddot{\\theta}_{2}");
    EXPECT_EQ(latex_name(m, "lc1"), "l_{c1}");  // the model's latex key, and the default alike
    EXPECT_EQ(latex_name(m, "g"), "g");
    const Model cart = load_model(test::model_path("cart_spring_pendulum.yaml"));
    EXPECT_EQ(latex_name(cart, "theta"), "\\theta");
    EXPECT_EQ(latex_name(cart, "x_dot"), "\\dot{x}");
    EXPECT_EQ(latex_name(cart, "lc2"), "l_{c2}");  // not a parameter there: the default rule
}

// A coefficient that is a product of CAD decimals comes out exact in one run and
// floating in another (GiNaC's order of combining exact and floating terms): both
// are written as the same decimal, a short fraction stays a fraction.
TEST(LatexNotation, ALongDecimalFractionIsWrittenAsTheFloatItEquals) {
    const Model m = load_model(test::model_path("two_link_general.yaml"));
    const Notation notation(m);
    const LatexNotation latex(notation);
    const GiNaC::symbol g("g");
    const GiNaC::ex exact = GiNaC::numeric(1853239271, 2000000000) * g;
    const GiNaC::ex floating = to_working_precision(exact);
    ASSERT_FALSE(exact.is_equal(floating));
    EXPECT_EQ(latex.expression_latex(exact), latex.expression_latex(floating));
    EXPECT_EQ(latex.expression_latex(exact), "0.9266196355 g");
    EXPECT_EQ(latex.expression_latex(g / 2), "\\frac{g}{2}");
    // The summary's text, the same way.
    EXPECT_EQ(notation.text(exact), notation.text(floating));
    EXPECT_EQ(notation.text(-exact), "-0.9266196355*g");
    EXPECT_EQ(notation.text(g / 2), "g/2");
}

TEST(LatexDocument, EveryShippedModelCompilesWithoutOverfullBoxes) {
    require_tool("pdflatex");
    const std::string dir = test::make_temp_dir("eomgen-latex-test");
    for (const auto& model : shipped_models()) {
        SCOPED_TRACE(model.string());
        const std::string stem = model.stem().string();
        const std::string tex = dir + "/" + stem + ".tex";
        const bool oscillates = stem == "cart_spring_pendulum";
        const auto derive = run_command(test::eomgen_binary() + " derive '" + model.string() + "' -q --latex '" + tex +
                                        "'" + (oscillates ? " --linearize" : ""));
        ASSERT_EQ(derive.status, 0) << derive.output;
        const auto tex_run =
            run_command("cd '" + dir + "' && pdflatex -interaction=nonstopmode -halt-on-error '" + stem + ".tex'");
        const std::string log = test::read_file(dir + "/" + stem + ".log");
        EXPECT_EQ(tex_run.status, 0) << log.substr(log.size() > 3000 ? log.size() - 3000 : 0);
        EXPECT_EQ(log.find("\n!"), std::string::npos) << "TeX error in " << stem;
        EXPECT_EQ(log.find("Overfull \\hbox"), std::string::npos) << "overfull box in " << stem << ":\n"
                                                                   << log.substr(log.find("Overfull") == std::string::npos
                                                                                     ? 0
                                                                                     : log.find("Overfull"),
                                                                                 400);
        const std::string text = test::read_file(tex);
        if (stem == "two_link_planar" || stem == "cart_spring_pendulum") {
            // The step-by-step sections of a small model.
            EXPECT_NE(text.find("Kinetic and potential energy of each link"), std::string::npos);
            EXPECT_NE(text.find("\\frac{d}{dt}\\frac{\\partial\\mathcal{L}}"), std::string::npos);
            EXPECT_NE(text.find("centripetal"), std::string::npos);
        }
        if (stem == "two_link_planar") {
            EXPECT_NE(text.find("C_{12}"), std::string::npos);
        }
        if (oscillates) {
            EXPECT_NE(text.find("Small oscillations"), std::string::npos);
        }
        if (stem == "puma560") {
            EXPECT_NE(text.find("intermediate steps"), std::string::npos);
        }
    }
    fs::remove_all(dir);
}

// With --method newton-euler the document shows lecture 2's per-link force and
// moment balance and the elimination of the interaction forces, then M, H, G.
TEST(LatexDocument, NewtonEulerDocumentShowsTheBalanceOfEachLink) {
    require_tool("pdflatex");
    const std::string dir = test::make_temp_dir("eomgen-latex-ne-test");
    for (const std::string stem : {"two_link_general", "cart_spring_pendulum", "three_link_planar", "puma560"}) {
        SCOPED_TRACE(stem);
        const std::string tex = dir + "/" + stem + ".tex";
        const auto derive = run_command(test::eomgen_binary() + " derive '" + test::model_path(stem + ".yaml") +
                                        "' -q --method newton-euler --latex '" + tex + "'");
        ASSERT_EQ(derive.status, 0) << derive.output;
        const auto tex_run =
            run_command("cd '" + dir + "' && pdflatex -interaction=nonstopmode -halt-on-error '" + stem + ".tex'");
        const std::string log = test::read_file(dir + "/" + stem + ".log");
        EXPECT_EQ(tex_run.status, 0) << log.substr(log.size() > 3000 ? log.size() - 3000 : 0);
        EXPECT_EQ(log.find("\n!"), std::string::npos) << "TeX error in " << stem;
        EXPECT_EQ(log.find("Overfull \\hbox"), std::string::npos) << "overfull box in " << stem;
        const std::string text = test::read_file(tex);
        EXPECT_NE(text.find("force and moment balance"), std::string::npos);
        if (stem != "puma560") {
            EXPECT_NE(text.find("f_{0,1}"), std::string::npos);  // the base's force on link 1
            EXPECT_NE(text.find("Projected on the joint axis"), std::string::npos);
        } else {
            EXPECT_NE(text.find("left out"), std::string::npos);
        }
        EXPECT_NE(text.find("Equations of motion"), std::string::npos);
    }
    fs::remove_all(dir);
}

TEST(LatexDocument, PdfRendersToANonBlankPage) {
    require_tool("pdflatex");
    require_tool("pdftoppm");
    const std::string dir = test::make_temp_dir("eomgen-pdf-test");
    const std::string pdf = dir + "/arm.pdf";
    const auto derive = run_command(test::eomgen_binary() + " derive '" + test::model_path("two_link_planar.yaml") +
                                    "' -q --pdf '" + pdf + "'");
    ASSERT_EQ(derive.status, 0) << derive.output;
    ASSERT_EQ(test::read_file(pdf).rfind("%PDF", 0), 0u);
    ASSERT_EQ(run_command("pdftoppm -r 50 -gray -f 2 -l 2 '" + pdf + "' '" + dir + "/page'").status, 0);
    std::string pgm;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".pgm") pgm = test::read_file(e.path());
    ASSERT_FALSE(pgm.empty()) << "pdftoppm wrote no page";
    // Binary PGM: "P5 <width> <height> <maxval>" then one byte per pixel.
    std::istringstream header(pgm);
    std::string magic;
    int width = 0, height = 0, maxval = 0;
    header >> magic >> width >> height >> maxval;
    ASSERT_EQ(magic, "P5");
    const size_t start = static_cast<size_t>(header.tellg()) + 1;
    ASSERT_EQ(pgm.size() - start, static_cast<size_t>(width) * height);
    size_t dark = 0;
    for (size_t i = start; i < pgm.size(); ++i) dark += static_cast<unsigned char>(pgm[i]) < maxval / 2;
    const double fraction = static_cast<double>(dark) / (static_cast<double>(width) * height);
    EXPECT_GT(fraction, 0.002) << "the page looks blank (" << dark << " dark pixels)";
    EXPECT_LT(fraction, 0.5) << "the page looks filled";
    fs::remove_all(dir);
}

TEST(LatexDocument, TexErrorExitsTwoAndWritesNothing) {
    require_tool("pdflatex");
    const std::string dir = test::make_temp_dir("eomgen-pdf-error-test");
    const std::string model = dir + "/bad_tex.yaml";
    // A latex: name can no longer carry TeX (\undefinedmacro is refused where the
    // model gives it); a doc string with a character pdflatex cannot typeset still
    // makes it fail.
    std::ofstream(model) << "name: bad_tex\nparameters:\n  m: {value: 1, doc: 'mass \xe8\xb3\xaa\xe9\x87\x8f'}\n"
                            "links:\n  - name: a\n    joint: {name: q1, type: prismatic, axis: [1, 0, 0]}\n"
                            "    mass: m\n";
    const std::string pdf = dir + "/out.pdf";
    auto r = run_command(test::eomgen_binary() + " derive '" + model + "' -q --pdf '" + pdf + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("pdflatex"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(pdf));
    std::ofstream(model) << "name: bad_tex\nparameters:\n  m: {value: 1, latex: '\\undefinedmacro'}\n"
                            "links:\n  - name: a\n    joint: {name: q1, type: prismatic, axis: [1, 0, 0]}\n"
                            "    mass: m\n";
    r = run_command(test::eomgen_binary() + " derive '" + model + "' -q --pdf '" + pdf + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(model + ":3:24: error: the latex name '\\undefinedmacro' of parameter 'm' uses "
                                    "\\undefinedmacro, which is not allowed"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(pdf));
    fs::remove_all(dir);
}
