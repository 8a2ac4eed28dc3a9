#include "support/mathml_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace eomgen::test {

namespace {

class Reader {
public:
    explicit Reader(const std::string& s) : s_(s) {}
    std::vector<std::unique_ptr<MathmlNode>> nodes(const std::string& closing) {
        std::vector<std::unique_ptr<MathmlNode>> out;
        while (true) {
            if (at_ >= s_.size()) {
                if (!closing.empty()) throw std::runtime_error("unclosed <" + closing + ">");
                return out;
            }
            if (s_.compare(at_, 2, "</") == 0) {
                const size_t end = s_.find('>', at_);
                const std::string tag = s_.substr(at_ + 2, end - at_ - 2);
                if (tag != closing) throw std::runtime_error("</" + tag + "> closes <" + closing + ">");
                at_ = end + 1;
                return out;
            }
            if (s_[at_] != '<') throw std::runtime_error("text outside a token element at " + std::to_string(at_));
            const size_t start = at_, end = s_.find('>', at_);
            if (end == std::string::npos) throw std::runtime_error("unterminated tag");
            const std::string head = s_.substr(at_ + 1, end - at_ - 1);
            at_ = end + 1;
            auto n = std::make_unique<MathmlNode>();
            n->tag = head.substr(0, head.find(' '));
            if (n->tag == "mi" || n->tag == "mn" || n->tag == "mo" || n->tag == "mtext") {
                const size_t close = s_.find("</" + n->tag + ">", at_);
                if (close == std::string::npos) throw std::runtime_error("unclosed <" + n->tag + ">");
                n->text = s_.substr(at_, close - at_);
                if (n->text.find('<') != std::string::npos) throw std::runtime_error("markup inside <" + n->tag + ">");
                at_ = close + n->tag.size() + 3;
            } else {
                n->children = nodes(n->tag);
            }
            n->markup = s_.substr(start, at_ - start);
            out.push_back(std::move(n));
        }
    }

private:
    const std::string& s_;
    size_t at_ = 0;
};

bool is_op(const MathmlNode& n, const std::string& t) { return n.tag == "mo" && n.text == t; }
bool is_minus(const MathmlNode& n) { return is_op(n, "-") || is_op(n, "&#x2212;"); }

// An identifier: <mi>, or <msub>/<mover> that is not a power of a number.
bool is_identifier(const MathmlNode& n) {
    if (n.tag == "mi") return n.text != "&#x3C0;";
    if (n.tag == "mover") return true;
    if (n.tag == "msub") return true;
    return false;
}

class Evaluator {
public:
    explicit Evaluator(const std::map<std::string, double>& values) : values_(values) {}

    double row(const std::vector<std::unique_ptr<MathmlNode>>& items) {
        if (items.size() == 3 && is_op(*items[0], "(") && is_op(*items[2], ")")) return element(*items[1]);
        size_t k = 0;
        double sum = 0;
        int sign = 1;
        if (k < items.size() && is_minus(*items[k])) {
            sign = -1;
            ++k;
        }
        while (k < items.size()) {
            double product = factor(items, k);
            while (k < items.size() && is_op(*items[k], "&#x2062;")) {
                ++k;
                product *= factor(items, k);
            }
            sum += sign * product;
            if (k < items.size()) {
                if (is_op(*items[k], "+")) sign = 1;
                else if (is_minus(*items[k])) sign = -1;
                else throw std::runtime_error("unexpected <" + items[k]->tag + ">" + items[k]->text);
                ++k;
                if (k == items.size()) throw std::runtime_error("a row ends with an operator");
            }
        }
        return sum;
    }

private:
    double factor(const std::vector<std::unique_ptr<MathmlNode>>& items, size_t& k) {
        if (k >= items.size()) throw std::runtime_error("missing operand");
        if (k + 1 < items.size() && items[k]->tag == "mi" && is_op(*items[k + 1], "&#x2061;")) {
            const std::string f = items[k]->text;
            k += 2;
            const double x = factor(items, k);
            if (f == "sin") return std::sin(x);
            if (f == "cos") return std::cos(x);
            if (f == "tan") return std::tan(x);
            if (f == "exp") return std::exp(x);
            throw std::runtime_error("function " + f);
        }
        return element(*items[k++]);
    }

    double element(const MathmlNode& n) {
        if (n.tag == "mn") return std::stod(n.text);
        if (n.tag == "mi" && n.text == "&#x3C0;") return M_PI;
        if (is_identifier(n)) {
            auto it = values_.find(n.markup);
            if (it == values_.end()) throw std::runtime_error("unknown identifier " + n.markup);
            return it->second;
        }
        if (n.tag == "mrow") return row(n.children);
        if (n.tag == "mfrac") return element(*n.children.at(0)) / element(*n.children.at(1));
        if (n.tag == "msqrt") return std::sqrt(row(n.children));
        if (n.tag == "msup") return std::pow(element(*n.children.at(0)), element(*n.children.at(1)));
        throw std::runtime_error("element <" + n.tag + ">");
    }

    const std::map<std::string, double>& values_;
};

}  // namespace

std::vector<std::unique_ptr<MathmlNode>> read_mathml(const std::string& markup) { return Reader(markup).nodes(""); }

double mathml_row_value(const std::vector<std::unique_ptr<MathmlNode>>& items, const std::map<std::string, double>& values) {
    return Evaluator(values).row(items);
}

double mathml_value(const std::string& markup, const std::map<std::string, double>& values) {
    return mathml_row_value(read_mathml(markup), values);
}

std::vector<std::string> mathml_identifiers(const std::string& markup) {
    std::vector<std::string> out;
    std::function<void(const MathmlNode&)> walk = [&](const MathmlNode& n) {
        if (is_identifier(n) && !(n.tag == "mi" && (n.text == "sin" || n.text == "cos" || n.text == "tan" || n.text == "exp"))) {
            if (std::find(out.begin(), out.end(), n.markup) == out.end()) out.push_back(n.markup);
            return;
        }
        for (const auto& c : n.children) walk(*c);
    };
    for (const auto& n : read_mathml(markup)) walk(*n);
    return out;
}

}  // namespace eomgen::test
