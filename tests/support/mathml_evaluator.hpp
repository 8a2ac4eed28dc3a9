// An independent little MathML reader and evaluator for the tests of the MathML
// printers: elements (mrow, mi, mn, mo, mfrac, msqrt, msup, msub, mover, mtext)
// read into a tree, each node keeping its source markup; a row evaluated with
// + and − (binary and unary), the invisible times and function application
// (sin, cos, tan, exp). An identifier (an <mi>, or an <msub>/<mover> naming a
// symbol) is looked up by its markup in the values given.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace eomgen::test {

struct MathmlNode {
    std::string tag, text, markup;  // text of a token element; markup: the element's source
    std::vector<std::unique_ptr<MathmlNode>> children;
};

/// The elements of `markup` (well-formed, or std::runtime_error).
std::vector<std::unique_ptr<MathmlNode>> read_mathml(const std::string& markup);

/// The value of a row of MathML items; `values` maps an identifier's markup
/// (e.g. "<mi>a</mi>", "<msub><mi>L</mi><mn>1</mn></msub>") to its value.
/// std::runtime_error for anything it cannot evaluate.
double mathml_row_value(const std::vector<std::unique_ptr<MathmlNode>>& items,
                        const std::map<std::string, double>& values);
double mathml_value(const std::string& markup, const std::map<std::string, double>& values);

/// The markup of every identifier in `markup` that `values` does not resolve to a
/// number: the leaves a caller must supply (identifiers, in first-seen order).
std::vector<std::string> mathml_identifiers(const std::string& markup);

}  // namespace eomgen::test
