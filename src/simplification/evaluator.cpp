#include "simplification/evaluator.hpp"

#include "simplification/canonical_order.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace eomgen {

using GiNaC::ex;

Evaluator::Evaluator(const std::vector<ex>& outputs, const std::vector<GiNaC::symbol>& inputs,
                     const GiNaC::exmap& constants) {
    input_count_ = inputs.size();
    slot_count_ = inputs.size();
    for (size_t i = 0; i < inputs.size(); ++i) slots_[inputs[i]] = static_cast<int>(i);
    for (const auto& [symbol, value] : constants) {
        if (slots_.count(symbol)) continue;  // an input wins over a constant
        const ex v = GiNaC::evalf(value);
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
            throw std::invalid_argument("a constant's value is not a real number");
        slots_[symbol] = constant(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
    }
    const Program p = eliminate_common_subexpressions(outputs, "__eval_t");
    // Sums and products are computed in CanonicalOrder, not in GiNaC's hash order
    // (which changes from run to run): the rounding of every result, and so what
    // `simulate`, `identify` and the base-parameter fit compute from it, is then the
    // same in every run.
    GiNaC::exmap definitions;
    for (size_t i = 0; i < p.temps.size(); ++i) definitions[p.temps[i]] = p.definitions[i];
    CanonicalOrder order(&definitions);
    order_ = &order;
    for (size_t i = 0; i < p.temps.size(); ++i) {
        const int s = compile(p.definitions[i]);
        slots_[p.temps[i]] = s;
    }
    for (const auto& o : p.outputs) output_slots_.push_back(compile(o));
    slots_.clear();
    order_ = nullptr;
}

int Evaluator::constant(double v) {
    constants_.push_back(v);
    return static_cast<int>(slot_count_++);
}

int Evaluator::compile(const ex& e) {
    auto& slots = slots_;
    auto it = slots.find(e);
    if (it != slots.end()) return it->second;
    auto emit = [&](Op op, int a, int b, long n = 0) {
        const int out = static_cast<int>(slot_count_++);
        constants_.push_back(0.0);
        tape_.push_back(Instruction{op, a, b, n, out});
        return out;
    };
    int result;
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
        const ex v = GiNaC::evalf(e);
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
            throw std::invalid_argument("non-real constant in an expression");
        result = constant(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
    } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
        std::ostringstream s;
        s << e;
        throw std::invalid_argument("symbol '" + s.str() + "' has no value");
    } else if (GiNaC::is_a<GiNaC::add>(e)) {
        const std::vector<ex> terms = order_->operands(e);
        result = compile(terms[0]);
        for (size_t i = 1; i < terms.size(); ++i) {
            const ex& t = terms[i];
            // a + (-1)*b as a subtraction
            if (GiNaC::is_a<GiNaC::mul>(t) && t.nops() == 2 && t.op(1).is_equal(-1))
                result = emit(Op::Sub, result, compile(t.op(0)));
            else
                result = emit(Op::Add, result, compile(t));
        }
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
        const std::vector<ex> factors = order_->operands(e);
        result = compile(factors[0]);
        for (size_t i = 1; i < factors.size(); ++i) {
            const ex& f = factors[i];
            if (GiNaC::is_a<GiNaC::power>(f) && f.op(1).is_equal(-1))
                result = emit(Op::Div, result, compile(f.op(0)));
            else
                result = emit(Op::Mul, result, compile(f));
        }
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
        const ex n = e.op(1);
        const int base = compile(e.op(0));
        if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_integer())
            result = emit(Op::PowInt, base, -1, GiNaC::ex_to<GiNaC::numeric>(n).to_long());
        else if (n.is_equal(GiNaC::numeric(1, 2)))
            result = emit(Op::Sqrt, base, -1);
        else
            result = emit(Op::Pow, base, compile(n));
    } else if (GiNaC::is_a<GiNaC::function>(e)) {
        const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        const int a = compile(e.op(0));
        Op op;
        if (name == "sin") op = Op::Sin;
        else if (name == "cos") op = Op::Cos;
        else if (name == "tan") op = Op::Tan;
        else if (name == "exp") op = Op::Exp;
        else if (name == "log") op = Op::Log;
        else if (name == "abs") op = Op::Abs;
        else if (name == "tanh") op = Op::Tanh;
        else if (name == "csgn") op = Op::Sign;
        else throw std::invalid_argument("function '" + name + "' cannot be evaluated");
        result = emit(op, a, -1);
    } else {
        std::ostringstream s;
        s << e;
        throw std::invalid_argument("cannot evaluate '" + s.str() + "'");
    }
    slots.emplace(e, result);
    return result;
}

void Evaluator::evaluate(const double* values, double* outputs) const {
    std::vector<double> s(slot_count_);
    for (size_t i = 0; i < input_count_; ++i) s[i] = values[i];
    for (size_t i = input_count_; i < slot_count_; ++i) s[i] = constants_[i - input_count_];
    for (const auto& in : tape_) {
        const double a = s[in.a];
        double r = 0;
        switch (in.op) {
            case Op::Add: r = a + s[in.b]; break;
            case Op::Sub: r = a - s[in.b]; break;
            case Op::Mul: r = a * s[in.b]; break;
            case Op::Div: r = a / s[in.b]; break;
            case Op::Neg: r = -a; break;
            case Op::PowInt: {
                long n = in.n;
                const bool inv = n < 0;
                if (inv) n = -n;
                double base = a, acc = 1;
                while (n) {
                    if (n & 1) acc *= base;
                    base *= base;
                    n >>= 1;
                }
                r = inv ? 1 / acc : acc;
                break;
            }
            case Op::Pow: r = std::pow(a, s[in.b]); break;
            case Op::Sin: r = std::sin(a); break;
            case Op::Cos: r = std::cos(a); break;
            case Op::Tan: r = std::tan(a); break;
            case Op::Sqrt: r = std::sqrt(a); break;
            case Op::Exp: r = std::exp(a); break;
            case Op::Log: r = std::log(a); break;
            case Op::Abs: r = std::fabs(a); break;
            case Op::Tanh: r = std::tanh(a); break;
            case Op::Sign: r = (a > 0) - (a < 0); break;
        }
        s[in.out] = r;
    }
    for (size_t i = 0; i < output_slots_.size(); ++i) outputs[i] = s[output_slots_[i]];
}

std::vector<double> Evaluator::operator()(const std::vector<double>& values) const {
    if (values.size() != input_count_) throw std::invalid_argument("wrong number of input values");
    std::vector<double> out(output_slots_.size());
    evaluate(values.data(), out.data());
    return out;
}

}  // namespace eomgen
