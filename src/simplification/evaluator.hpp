// A compiled numeric evaluator for derived expressions: the CSE program is turned
// into a flat tape of double operations over input slots, so that tests, `check`
// and the simulator evaluate large results quickly and without re-walking trees.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "simplification/cse.hpp"

namespace eomgen {

class CanonicalOrder;

class Evaluator {
public:
    /// `inputs`: the symbols whose values are given at each call, in order. Any other
    /// free symbol in `outputs` is an error (std::invalid_argument naming it).
    /// `constants`: symbols with fixed values (typically parameter defaults), folded
    /// in without substituting into the (possibly huge, shared) expressions.
    Evaluator(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs,
              const GiNaC::exmap& constants = {});

    /// Evaluates every output; `values` are the inputs in the order given.
    void evaluate(const double* values, double* outputs) const;
    std::vector<double> operator()(const std::vector<double>& values) const;

    size_t output_count() const { return output_slots_.size(); }
    size_t tape_length() const { return tape_.size(); }

private:
    enum class Op { Add, Sub, Mul, Div, Neg, PowInt, Pow, Sin, Cos, Tan, Sqrt, Exp, Log, Abs, Tanh, Sign };  // Sign: csgn
    struct Instruction {
        Op op;
        int a, b;   // operand slots (b unused for unary)
        long n;     // integer exponent
        int out;
    };
    int compile(const GiNaC::ex& e);
    int constant(double v);

    std::vector<Instruction> tape_;
    std::vector<double> constants_;  // initial contents of the slots after the inputs
    size_t input_count_ = 0;
    size_t slot_count_ = 0;
    std::vector<int> output_slots_;
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> slots_;  // used while compiling
    CanonicalOrder* order_ = nullptr;                    // used while compiling
};

}  // namespace eomgen
