#include "simplification/program_transforms.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "simplification/canonical_order.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simplification/program_builder.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

bool is_atom(const ex& e) {
    return GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e);
}

bool has_symbol(const ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_symbol(e.op(i))) return true;
    return false;
}

// Folds symbol-free subexpressions to numbers and hoists the non-atomic bases of
// integer powers into temporaries.
class Lowerer {
public:
    explicit Lowerer(ProgramBuilder& b) : builder_(b) {}

    ex lower(const ex& e) {
        if (is_atom(e)) {
            if (GiNaC::is_a<GiNaC::constant>(e)) return as_double(e.evalf());
            return as_double(e);
        }
        if (!has_symbol(e)) {
            const ex v = evalf_in_order(e);
            if (GiNaC::is_a<GiNaC::numeric>(v)) return as_double(v);
        }
        GiNaC::exvector children;
        children.reserve(e.nops());
        for (size_t i = 0; i < e.nops(); ++i) children.push_back(lower(e.op(i)));
        if (GiNaC::is_a<GiNaC::power>(e) && !is_atom(children[0]) && GiNaC::is_a<GiNaC::numeric>(children[1]) &&
            GiNaC::ex_to<GiNaC::numeric>(children[1]).is_integer() && !children[1].is_equal(1) &&
            !children[1].is_equal(-1)) {
            // The base in sign-normal form: GiNaC stores (x - y)^2 as (y - x)^2 in
            // some runs (its hash order picks the sign of an even power's base), and
            // the temporary must not follow it.
            if (order_.sign(children[0]) < 0) {
                const ex t = builder_.define_atom(-children[0]);
                const bool odd = GiNaC::ex_to<GiNaC::numeric>(children[1]).is_odd();
                const ex p = GiNaC::pow(t, children[1]);
                return odd ? ex(-p) : p;
            }
            children[0] = builder_.define_atom(children[0]);
        }
        // Each distinct call (sin, cos, sqrt, ...) is computed once.
        if (GiNaC::is_a<GiNaC::function>(e)) return builder_.define_atom(with_operands(e, children));
        return with_operands(e, children);
    }

private:
    // A floating-point number as the double that the code will hold: numbers that
    // differ only in digits beyond it (rounding of GiNaC's arithmetic, in its
    // varying order) become equal, so that value numbering merges them.
    static ex as_double(const ex& e) {
        if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_real() ||
            !is_inexact(GiNaC::ex_to<GiNaC::numeric>(e)))
            return e;
        return GiNaC::numeric(GiNaC::ex_to<GiNaC::numeric>(e).to_double());
    }

    // A symbol-free expression as a floating-point number, the operands of sums and
    // products combined in structural order: GiNaC's evalf combines them in its
    // hash order, whose rounding in the last bit differs from run to run.
    ex evalf_in_order(const ex& e) {
        if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return e.evalf();
        std::vector<ex> values;
        for (const ex& o : order_.operands(e)) {
            values.push_back(evalf_in_order(o));
            if (!GiNaC::is_a<GiNaC::numeric>(values.back())) return e.evalf();
        }
        const bool sum = GiNaC::is_a<GiNaC::add>(e), product = GiNaC::is_a<GiNaC::mul>(e);
        if (sum || product) {
            GiNaC::numeric acc = sum ? 0 : 1;
            for (const ex& v : values) acc = sum ? acc + GiNaC::ex_to<GiNaC::numeric>(v) : acc * GiNaC::ex_to<GiNaC::numeric>(v);
            return acc.evalf();
        }
        return with_operands(e, values).evalf();  // a power or a function of numbers
    }

    ProgramBuilder& builder_;
    CanonicalOrder order_;
};

// b.define(d) for a temporary with `note`: the definitions it gives rise to are in
// the note's section, and the result takes its name.
ex define_noted(ProgramBuilder& b, const ex& d, const TempNote* note) {
    b.set_section(note ? note->section : "");
    const ex v = b.define(d);
    if (note) b.name(v, note->name);
    return v;
}

// prefix followed by digits only: the form of an unnamed temporary's name.
bool is_numbered(const std::string& name, const std::string& prefix) {
    return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
           name.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
}

void used_symbols(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        out.insert(e);
        return;
    }
    for (size_t i = 0; i < e.nops(); ++i) used_symbols(e.op(i), out);
}

// `sequence` (an order of temporaries in which each comes after those it uses)
// reordered so that the temporaries of one section come together, sections in the
// order in which `p` first defines them, the unsectioned ones after them: at each
// step, of the temporaries whose operands are all placed, the one of the earliest
// section, earliest in `sequence` among those. A program without sections keeps
// `sequence` as it is.
std::vector<size_t> grouped_by_section(const Program& p, const std::vector<size_t>& sequence,
                                       const std::map<ex, size_t, GiNaC::ex_is_less>& index_of) {
    std::map<std::string, size_t> section_rank;
    for (size_t k = 0; k < p.temps.size(); ++k)
        if (const TempNote* note = p.note(p.temps[k]); note && !note->section.empty())
            section_rank.emplace(note->section, section_rank.size());
    if (section_rank.empty()) return sequence;
    std::map<size_t, size_t> position;  // temporary -> its place in sequence
    for (size_t i = 0; i < sequence.size(); ++i) position[sequence[i]] = i;
    std::vector<size_t> rank(sequence.size()), waiting(sequence.size(), 0);
    std::vector<std::vector<size_t>> users(sequence.size());
    for (size_t i = 0; i < sequence.size(); ++i) {
        const TempNote* note = p.note(p.temps[sequence[i]]);
        rank[i] = note && !note->section.empty() ? section_rank.at(note->section) : section_rank.size();
        std::set<ex, GiNaC::ex_is_less> operands;
        used_symbols(p.definitions[sequence[i]], operands);
        for (const auto& o : operands) {
            auto it = index_of.find(o);
            if (it == index_of.end()) continue;
            const size_t j = position.at(it->second);
            users[j].push_back(i);
            ++waiting[i];
        }
    }
    std::set<std::pair<size_t, size_t>> ready;  // (rank, place in sequence)
    for (size_t i = 0; i < sequence.size(); ++i)
        if (waiting[i] == 0) ready.insert({rank[i], i});
    std::vector<size_t> out;
    out.reserve(sequence.size());
    while (!ready.empty()) {
        const size_t i = ready.begin()->second;
        ready.erase(ready.begin());
        out.push_back(sequence[i]);
        for (size_t u : users[i])
            if (--waiting[u] == 0) ready.insert({rank[u], u});
    }
    return out;
}

}  // namespace

Program specialise(const Program& p, const GiNaC::exmap& values) {
    GiNaC::exmap map = values;
    ProgramBuilder b("_s");
    for (size_t i = 0; i < p.temps.size(); ++i) {
        const ex d = p.definitions[i].subs(map, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product);
        map[p.temps[i]] = define_noted(b, d, p.note(p.temps[i]));
    }
    Program out = std::move(b.program());
    for (const auto& o : p.outputs) out.outputs.push_back(o.subs(map, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product));
    return out;
}

Program prepare_for_code(const Program& p, const std::string& prefix, const std::set<std::string>& taken) {
    return order_for_code(lower_for_code(p), prefix, taken);
}

Program lower_for_code(const Program& p) {
    // 1. Fold and hoist, with value numbering, into temporaries named _l0, _l1, ...
    ProgramBuilder b("_l");
    Lowerer lowerer(b);
    GiNaC::exmap map;
    for (size_t i = 0; i < p.temps.size(); ++i) {
        const TempNote* note = p.note(p.temps[i]);
        b.set_section(note ? note->section : "");  // for the temporaries that lowering adds
        const ex d = lowerer.lower(p.definitions[i].subs(map, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product));
        map[p.temps[i]] = define_noted(b, d, note);
    }
    b.set_section("");
    std::vector<ex> outputs;
    for (const auto& o : p.outputs)
        outputs.push_back(o.subs(map, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product));
    // All outputs at once: one that is all noise beside the others is 0.
    outputs = without_rounding_noise(outputs, &b.magnitudes());
    for (auto& o : outputs) o = lowerer.lower(o);
    Program lowered = std::move(b.program());
    lowered.outputs = std::move(outputs);
    return lowered;
}

Program order_for_code(const Program& lowered, const std::string& prefix, const std::set<std::string>& taken) {
    const std::vector<ex>& outputs = lowered.outputs;
    // 2. Liveness, backwards from the outputs.
    std::set<ex, GiNaC::ex_is_less> live;
    for (const auto& o : outputs) used_symbols(o, live);
    std::vector<bool> keep(lowered.temps.size(), false);
    for (size_t k = lowered.temps.size(); k-- > 0;) {
        if (!live.count(lowered.temps[k])) continue;
        keep[k] = true;
        used_symbols(lowered.definitions[k], live);
    }

    // 3. Order the live ones canonically: depth first from the outputs, operands in
    //    CanonicalOrder (GiNaC's own order varies from run to run), ...
    GiNaC::exmap definition_of;
    std::map<ex, size_t, GiNaC::ex_is_less> index_of;
    for (size_t k = 0; k < lowered.temps.size(); ++k) {
        definition_of[lowered.temps[k]] = lowered.definitions[k];
        index_of[lowered.temps[k]] = k;
    }
    CanonicalOrder order(&definition_of);
    std::vector<size_t> sequence;
    std::set<const GiNaC::basic*> visited;
    std::vector<ex> keep_alive;
    std::vector<bool> numbered(lowered.temps.size(), false);
    std::function<void(const ex&)> visit = [&](const ex& e) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            auto it = index_of.find(e);
            if (it == index_of.end() || numbered[it->second]) return;
            numbered[it->second] = true;  // definitions never refer to themselves
            visit(lowered.definitions[it->second]);
            sequence.push_back(it->second);
            return;
        }
        if (!visited.insert(&GiNaC::ex_to<GiNaC::basic>(e)).second) return;
        keep_alive.push_back(e);
        for (const auto& o : order.operands(e)) visit(o);
    };
    for (const auto& o : outputs) visit(o);
    sequence = grouped_by_section(lowered, sequence, index_of);

    // 4. ... and name them: a noted quantity by its name (w2_x), a sine or cosine of
    //    a symbol after it (sin_q2), the others prefix0, prefix1, ... in order.
    std::set<std::string> used = taken;
    long counter = 0;
    Program out;
    GiNaC::exmap rename;
    for (size_t k : sequence) {
        const TempNote* note = lowered.note(lowered.temps[k]);
        std::string wanted = note ? note->name : "";
        const ex& d = lowered.definitions[k];
        if (wanted.empty() && (GiNaC::is_a<GiNaC::function>(d)) && d.nops() == 1 && GiNaC::is_a<GiNaC::symbol>(d.op(0)) &&
            !index_of.count(d.op(0))) {
            const std::string fn = GiNaC::ex_to<GiNaC::function>(d).get_name();
            if (fn == "sin" || fn == "cos") wanted = fn + "_" + GiNaC::ex_to<GiNaC::symbol>(d.op(0)).get_name();
        }
        std::string name = wanted;
        if (name.empty() || used.count(name) || is_numbered(name, prefix)) {
            do name = prefix + std::to_string(counter++);
            while (used.count(name));
        }
        used.insert(name);
        const GiNaC::symbol t(name);
        rename[lowered.temps[k]] = t;
        if (note && !note->section.empty()) out.notes[t] = {name == wanted ? name : "", note->section};
    }
    for (size_t k : sequence) {
        out.temps.push_back(GiNaC::ex_to<GiNaC::symbol>(rename[lowered.temps[k]]));
        out.definitions.push_back(lowered.definitions[k].subs(rename, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product));
    }
    for (const auto& o : outputs) out.outputs.push_back(o.subs(rename, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product));
    return out;
}

namespace {

// A term c·x·y or c·x² (c numeric, x and y symbols): its product without c, else 0.
ex two_factor_product(const ex& term) {
    auto is_square = [](const ex& e) {
        return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::symbol>(e.op(0)) && e.op(1).is_equal(2);
    };
    if (is_square(term)) return term;
    if (!GiNaC::is_a<GiNaC::mul>(term)) return 0;
    std::vector<ex> factors;
    for (size_t i = 0; i < term.nops(); ++i) {
        const ex& f = term.op(i);
        if (GiNaC::is_a<GiNaC::numeric>(f)) continue;
        if (!GiNaC::is_a<GiNaC::symbol>(f) && !is_square(f)) return 0;
        factors.push_back(f);
    }
    if (factors.size() == 1 && is_square(factors[0])) return factors[0];
    if (factors.size() != 2 || is_square(factors[0]) || is_square(factors[1])) return 0;
    return factors[0] * factors[1];
}

// The terms of e (itself when it is not a sum).
std::vector<ex> terms_of(const ex& e) {
    std::vector<ex> t;
    if (GiNaC::is_a<GiNaC::add>(e))
        for (size_t i = 0; i < e.nops(); ++i) t.push_back(e.op(i));
    else
        t.push_back(e);
    return t;
}

}  // namespace

Program share_repeated_products(const Program& p, const std::string& prefix) {
    // Occurrences, and each product's first use (expressions in program order, the
    // terms of each in CanonicalOrder: the decisions do not follow GiNaC's hash order).
    CanonicalOrder order;
    std::map<ex, size_t, GiNaC::ex_is_less> count;
    std::vector<std::pair<ex, size_t>> first_use;  // (product, index of the expression using it first)
    const size_t n_defs = p.definitions.size();
    auto scan = [&](const ex& e, size_t at) {
        std::vector<ex> terms = GiNaC::is_a<GiNaC::add>(e) ? order.operands(e) : terms_of(e);
        for (const ex& t : terms) {
            const ex k = two_factor_product(t);
            if (k.is_zero()) continue;
            if (count[k]++ == 0) first_use.push_back({k, at});
        }
    };
    for (size_t i = 0; i < n_defs; ++i) scan(p.definitions[i], i);
    for (size_t i = 0; i < p.outputs.size(); ++i) scan(p.outputs[i], n_defs + i);

    // Where each shared product is defined: right after the last definition of its factors.
    std::map<ex, size_t, GiNaC::ex_is_less> index_of;
    for (size_t i = 0; i < n_defs; ++i) index_of[p.temps[i]] = i + 1;
    std::vector<std::vector<std::pair<ex, size_t>>> before(n_defs + 1);  // by place: (product, first use)
    for (const auto& [k, at] : first_use) {
        if (count[k] < 2) continue;
        size_t place = 0;
        std::set<ex, GiNaC::ex_is_less> operands;
        used_symbols(k, operands);
        for (const ex& o : operands)
            if (auto it = index_of.find(o); it != index_of.end()) place = std::max(place, it->second);
        before[place].push_back({k, at});
    }

    Program out;
    out.notes = p.notes;
    std::map<ex, ex, GiNaC::ex_is_less> shared;  // product -> its temporary
    GiNaC::exmap alias;                          // a definition that was a shared product -> its temporary
    // The terms matched as they were scanned (in the original temporaries), the rest
    // with the aliases substituted.
    auto rewrite = [&](const ex& e) {
        ex sum = 0;
        for (const ex& t : terms_of(e)) {
            const ex k = two_factor_product(t);
            auto it = k.is_zero() ? shared.end() : shared.find(k);
            sum += it == shared.end() ? t.subs(alias, GiNaC::subs_options::no_pattern) : bounded_expand(t / k, "the generated code") * it->second;
        }
        return sum;
    };
    long counter = 0;
    auto define_shared = [&](size_t place) {
        for (const auto& [k, at] : before[place]) {
            const GiNaC::symbol t(prefix + std::to_string(counter++));
            out.temps.push_back(t);
            out.definitions.push_back(k.subs(alias, GiNaC::subs_options::no_pattern));
            if (at < n_defs)
                if (const TempNote* note = p.note(p.temps[at]); note && !note->section.empty())
                    out.notes[t] = TempNote{"", note->section};
            shared[k] = t;
        }
    };
    define_shared(0);
    for (size_t i = 0; i < n_defs; ++i) {
        const ex d = rewrite(p.definitions[i]);
        if (GiNaC::is_a<GiNaC::symbol>(d) && shared.count(p.definitions[i])) {
            alias[p.temps[i]] = d;  // the product itself: its temporary in its place
            out.notes.erase(p.temps[i]);
        } else {
            out.temps.push_back(p.temps[i]);
            out.definitions.push_back(d);
        }
        define_shared(i + 1);
    }
    for (const ex& o : p.outputs) out.outputs.push_back(rewrite(o));
    return out;
}

Program concatenate(const std::vector<Program>& programs, const std::string& prefix) {
    ProgramBuilder b(prefix);
    Program out;
    std::vector<ex> outputs;
    for (const auto& p : programs) {
        GiNaC::exmap map;
        for (size_t i = 0; i < p.temps.size(); ++i)
            map[p.temps[i]] = define_noted(b, p.definitions[i].subs(map, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product),
                                           p.note(p.temps[i]));
        for (const auto& o : p.outputs) outputs.push_back(o.subs(map, GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product));
    }
    out = std::move(b.program());
    out.outputs = std::move(outputs);
    return out;
}

long total_operations(const OperationCount& c) { return c.multiplications + c.additions + c.divisions + c.calls; }

}  // namespace eomgen
