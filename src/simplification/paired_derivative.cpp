#include "simplification/paired_derivative.hpp"

#include <map>

namespace eomgen {

using GiNaC::ex;

REGISTER_FUNCTION(lanes, dummy())

bool is_lanes_call(const ex& e) {
    return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_serial() == lanes_SERIAL::serial;
}

namespace {

// A tangent of one direction as E + Σ c_t · dt_t: E and the c_t free of tangents,
// t the primal temporary whose tangent dt_t is (an index).
struct Linear {
    ex free = 0;
    std::map<size_t, ex> coefficient;
};

class Decomposer {
public:
    // `tangent_of`: this direction's tangent symbols -> their primal temporary.
    explicit Decomposer(const std::map<ex, size_t, GiNaC::ex_is_less>& tangent_of) : tangent_of_(tangent_of) {}

    std::optional<Linear> operator()(const ex& e) const {
        Linear r;
        const size_t n = GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
        for (size_t i = 0; i < n; ++i) {
            const ex term = GiNaC::is_a<GiNaC::add>(e) ? e.op(i) : e;
            if (auto t = tangent_of_.find(term); t != tangent_of_.end()) {
                add(r, t->second, 1);
                continue;
            }
            if (GiNaC::is_a<GiNaC::mul>(term)) {
                std::optional<size_t> which;
                GiNaC::exvector rest;
                for (size_t j = 0; j < term.nops(); ++j) {
                    auto t = tangent_of_.find(term.op(j));
                    if (t == tangent_of_.end()) {
                        if (reads_tangent(term.op(j))) return std::nullopt;
                        rest.push_back(term.op(j));
                    } else {
                        if (which) return std::nullopt;  // a product of two tangents
                        which = t->second;
                    }
                }
                if (which) {
                    add(r, *which, GiNaC::mul(rest));
                    continue;
                }
                r.free += term;
                continue;
            }
            if (reads_tangent(term)) return std::nullopt;  // inside a call or a power
            r.free += term;
        }
        return r;
    }

private:
    static void add(Linear& r, size_t t, const ex& c) {
        auto [it, fresh] = r.coefficient.emplace(t, c);
        if (!fresh) it->second += c;
    }

    bool reads_tangent(const ex& e) const {
        for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
            if (GiNaC::is_a<GiNaC::symbol>(*it) && tangent_of_.count(*it)) return true;
        return false;
    }

    const std::map<ex, size_t, GiNaC::ex_is_less>& tangent_of_;
};

}  // namespace

std::vector<std::pair<int, int>> pairing(const ForwardTangents& tangents) {
    // Each direction's non-zero tangents and outputs.
    const size_t m = tangents.directions.size();
    std::vector<std::vector<bool>> support(m);
    std::vector<size_t> size(m, 0);
    for (size_t k = 0; k < m; ++k) {
        const ForwardTangents::Direction& d = tangents.directions[k];
        for (const auto& t : d.tangent) support[k].push_back(t.has_value());
        for (const auto& o : d.outputs) support[k].push_back(!o.is_zero());
        for (bool b : support[k]) size[k] += b;
    }
    std::vector<std::vector<size_t>> shared(m, std::vector<size_t>(m, 0));
    for (size_t a = 0; a < m; ++a)
        for (size_t b = a + 1; b < m; ++b)
            for (size_t i = 0; i < support[a].size(); ++i) shared[a][b] += support[a][i] && support[b][i];
    // Greedily, the two directions that share the most, of those left (the first
    // such in the variables' order on a tie); a direction that is 0 throughout in
    // none.
    std::vector<bool> left(m);
    for (size_t k = 0; k < m; ++k) left[k] = size[k] > 0;
    std::vector<std::pair<int, int>> pairs;
    for (;;) {
        long best = -1;
        size_t a = 0, b = 0;
        for (size_t i = 0; i < m; ++i)
            for (size_t j = i + 1; j < m; ++j)
                if (left[i] && left[j] && static_cast<long>(shared[i][j]) > best) {
                    best = static_cast<long>(shared[i][j]);
                    a = i;
                    b = j;
                }
        if (best < 0) break;
        pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
        left[a] = left[b] = false;
    }
    for (size_t k = 0; k < m; ++k)
        if (left[k]) pairs.emplace_back(static_cast<int>(k), -1);
    return pairs;
}

std::optional<PairedProgram> pair_tangents(const Program& p, const std::vector<GiNaC::symbol>& variables,
                                           const ForwardTangents& tangents, const std::string& prefix) {
    PairedProgram r;
    r.program.temps = p.temps;
    r.program.definitions = p.definitions;
    r.program.notes = p.notes;
    const size_t n = p.temps.size();
    size_t counter = n;
    r.directions = pairing(tangents);
    for (const auto& [k1, k2] : r.directions) {
        const ForwardTangents::Direction* lane[2] = {&tangents.directions[static_cast<size_t>(k1)],
                                                     k2 >= 0 ? &tangents.directions[static_cast<size_t>(k2)] : nullptr};
        std::map<ex, size_t, GiNaC::ex_is_less> tangent_of[2];
        for (int l = 0; l < 2; ++l)
            if (lane[l])
                for (size_t i = 0; i < n; ++i)
                    if (lane[l]->tangent[i]) tangent_of[l].emplace(lane[l]->tangent[i]->first, i);
        const Decomposer decompose[2] = {Decomposer(tangent_of[0]), Decomposer(tangent_of[1])};
        const auto exists = [&](int l, size_t t) { return lane[l] && lane[l]->tangent[t].has_value(); };
        std::vector<ex> pair_of(n);  // primal temporary -> the symbol of its pair (where non-zero)
        // The pair of two tangents (either may be 0) over the earlier pairs.
        const auto paired = [&](const ex& a, const ex& b) -> std::optional<ex> {
            std::optional<Linear> part[2] = {Linear{}, Linear{}};
            if (!a.is_zero()) part[0] = decompose[0](a);
            if (!b.is_zero()) part[1] = decompose[1](b);
            if (!part[0] || !part[1]) return std::nullopt;
            std::map<size_t, std::pair<ex, ex>> terms;
            for (int l = 0; l < 2; ++l)
                for (const auto& [t, c] : part[l]->coefficient) {
                    auto& slot = terms.emplace(t, std::make_pair(ex(0), ex(0))).first->second;
                    (l == 0 ? slot.first : slot.second) = c;
                }
            ex sum = 0;
            for (const auto& [t, c] : terms) {
                const auto& [c1, c2] = c;
                ex factor;
                if (c1.is_equal(c2) || (c2.is_zero() && !exists(1, t)))
                    factor = c1;
                else if (c1.is_zero() && !exists(0, t))
                    factor = c2;
                else
                    factor = lanes(c1, c2);
                sum += factor * pair_of[t];
            }
            if (!part[0]->free.is_zero() || !part[1]->free.is_zero()) sum += lanes(part[0]->free, part[1]->free);
            return sum;
        };
        for (size_t i = 0; i < n; ++i) {
            if (!exists(0, i) && !exists(1, i)) continue;
            const std::optional<ex> d = paired(exists(0, i) ? lane[0]->tangent[i]->second : ex(0),
                                               exists(1, i) ? lane[1]->tangent[i]->second : ex(0));
            if (!d) return std::nullopt;
            GiNaC::symbol dt(prefix + std::to_string(counter++));
            pair_of[i] = dt;
            r.program.temps.push_back(dt);
            r.program.definitions.push_back(*d);
            if (const TempNote* note = p.note(p.temps[i]))
                r.program.notes[dt] = {note->name.empty() ? ""
                                                          : "d" + note->name + "_d" + variables[static_cast<size_t>(k1)].get_name() +
                                                                (k2 >= 0 ? "_" + variables[static_cast<size_t>(k2)].get_name() : ""),
                                       note->section};
        }
        for (size_t o = 0; o < p.outputs.size(); ++o) {
            const std::optional<ex> d = paired(lane[0]->outputs[o], lane[1] ? lane[1]->outputs[o] : ex(0));
            if (!d) return std::nullopt;
            r.program.outputs.push_back(*d);
        }
    }
    return r;
}

GiNaC::exset paired_temporaries(const Program& p) {
    GiNaC::exset pairs;
    for (size_t i = 0; i < p.temps.size(); ++i) {
        const ex& d = p.definitions[i];
        for (GiNaC::const_preorder_iterator it = d.preorder_begin(); it != d.preorder_end(); ++it)
            if (is_lanes_call(*it) || (GiNaC::is_a<GiNaC::symbol>(*it) && pairs.count(*it))) {
                pairs.insert(p.temps[i]);
                break;
            }
    }
    return pairs;
}

}  // namespace eomgen
