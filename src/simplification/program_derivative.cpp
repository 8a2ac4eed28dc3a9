#include "simplification/program_derivative.hpp"


#include "simplification/cse.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// d/dx csgn(x) = 0 (for x != 0: the sign model of Coulomb friction), which GiNaC
// leaves as the unevaluated derivative D[0](csgn)(x).
struct WithoutSignDerivatives : GiNaC::map_function {
    ex operator()(const ex& e) override {
        if (GiNaC::is_a<GiNaC::fderivative>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "csgn") return 0;
        return e.map(*this);
    }
};

}  // namespace

ex without_sign_derivatives(const ex& e) {
    WithoutSignDerivatives no_sign_derivatives;
    return no_sign_derivatives(e);
}

ForwardTangents forward_tangents(const Program& p, const std::vector<GiNaC::symbol>& variables,
                                 const std::string& prefix) {
    // The derivatives are new temporaries over the program's ones (value numbering
    // in symbol space). Forming them as expressions directly would multiply out
    // GiNaC's numeric factors level by level and lose the sharing.
    ForwardTangents r;
    size_t counter = p.temps.size();
    // The temporaries' values (their definitions'), for the noise thresholds.
    Magnitudes magnitudes;
    for (size_t i = 0; i < p.temps.size(); ++i) magnitudes.set(p.temps[i], magnitudes.value(p.definitions[i]));
    for (const GiNaC::symbol& variable : variables) {
        ForwardTangents::Direction direction;
        direction.tangent.resize(p.temps.size());
        GiNaC::exmap derivative;  // temporary -> its derivative temporary
        auto chain = [&](const ex& e) {
            ex d = e.diff(variable);
            GiNaC::exset used;  // the temporaries e uses that have derivatives
            std::vector<ex> stack{e};
            while (!stack.empty()) {
                const ex x = stack.back();
                stack.pop_back();
                if (GiNaC::is_a<GiNaC::symbol>(x)) {
                    if (derivative.count(x)) used.insert(x);
                    continue;
                }
                for (size_t i = 0; i < x.nops(); ++i) stack.push_back(x.op(i));
            }
            for (const auto& t : used) d += e.diff(GiNaC::ex_to<GiNaC::symbol>(t)) * derivative[t];
            return without_sign_derivatives(d);
        };
        for (size_t i = 0; i < p.temps.size(); ++i) {
            // Rounding noise goes at once: left in, it would decide (by the order of
            // GiNaC's arithmetic) which later terms cancel and which are merged.
            const ex di = without_rounding_noise(chain(p.definitions[i]), &magnitudes);
            if (di.is_zero()) continue;
            GiNaC::symbol dt(prefix + std::to_string(counter++));
            magnitudes.set(dt, magnitudes.value(di));
            direction.tangent[i] = std::make_pair(dt, di);
            derivative[p.temps[i]] = dt;
        }
        for (const auto& o : p.outputs) direction.outputs.push_back(without_rounding_noise(chain(o), &magnitudes));
        r.directions.push_back(std::move(direction));
    }
    return r;
}

Program differentiate_program(const Program& p, const std::vector<GiNaC::symbol>& variables,
                              const std::string& prefix) {
    return differentiate_program(p, variables, forward_tangents(p, variables, prefix));
}

Program differentiate_program(const Program& p, const std::vector<GiNaC::symbol>& variables,
                              const ForwardTangents& tangents) {
    Program r;
    r.temps = p.temps;
    r.definitions = p.definitions;
    r.notes = p.notes;
    for (size_t k = 0; k < variables.size(); ++k) {
        const ForwardTangents::Direction& direction = tangents.directions[k];
        for (size_t i = 0; i < p.temps.size(); ++i) {
            if (!direction.tangent[i]) continue;
            const auto& [dt, di] = *direction.tangent[i];
            r.temps.push_back(dt);
            r.definitions.push_back(di);
            // ∂w2_x/∂q1 is dw2_x_dq1, in the section of w2_x.
            if (const TempNote* note = p.note(p.temps[i]))
                r.notes[dt] = {note->name.empty() ? "" : "d" + note->name + "_d" + variables[k].get_name(), note->section};
        }
        for (const auto& o : direction.outputs) r.outputs.push_back(o);
    }
    return r;
}

std::vector<std::vector<ex>> differentiate_shared(const std::vector<ex>& outputs,
                                                  const std::vector<GiNaC::symbol>& variables) {
    const Program p = differentiate_program(eliminate_common_subexpressions(outputs, "__diff"), variables);
    const unsigned no_pattern = GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product;
    GiNaC::exmap value;
    for (size_t i = 0; i < p.temps.size(); ++i) value[p.temps[i]] = p.definitions[i].subs(value, no_pattern);
    std::vector<std::vector<ex>> result(variables.size());
    size_t o = 0;
    for (size_t k = 0; k < variables.size(); ++k)
        for (size_t j = 0; j < outputs.size(); ++j) result[k].push_back(p.outputs[o++].subs(value, no_pattern));
    return result;
}

}  // namespace eomgen
