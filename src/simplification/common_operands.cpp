#include "simplification/common_operands.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "simplification/canonical_order.hpp"
#include "simplification/program_transforms.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using Key = std::uint64_t;
// (kind, key of the first operand, key of the second, and in sums the keys of their
// coefficients, the first made positive); kind 1 for sums, 2 for products.
using PairKey = std::array<Key, 5>;

struct Operand {
    ex value;             // a symbol, or an expression without sums and products to share
    Key key;              // CanonicalOrder key of value (a counter for the new temporaries)
    numeric coefficient;  // the term is coefficient * value (sums; 1 in products)
    Key plus, minus;      // the keys of coefficient and -coefficient (sums)
};

// A sum of its operands' terms, or coefficient times the product of its operands;
// `name` is the temporary (or the stand-in symbol) whose value it is.
struct Node {
    bool sum = false;
    numeric coefficient = 1;
    std::vector<Operand> operands;
    GiNaC::symbol name;
    bool frozen = false;  // takes no part in pairing
};

// (-1, x) for -x, (1, e) otherwise.
std::pair<int, ex> split_sign(const ex& e) {
    if (GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2) {
        for (size_t i = 0; i < 2; ++i)
            if (e.op(i).is_equal(-1)) return {-1, e.op(1 - i)};
    }
    return {1, e};
}

class Sharer {
public:
    // The input's temporaries are keyed through their definitions, the new ones by
    // what they stand for: no key (and so no choice) depends on a temporary's name.
    Sharer(const Program& p, std::string prefix, const CommonOperandLimits& limits)
        : prefix_(std::move(prefix)), limits_(limits), definitions_(definitions_of(p)), order_(&definitions_) {}

    static GiNaC::exmap definitions_of(const Program& p) {
        GiNaC::exmap d;
        for (size_t i = 0; i < p.temps.size(); ++i) d[p.temps[i]] = p.definitions[i];
        return d;
    }

    Key key_of(const ex& e) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            auto it = new_keys_.find(e);
            if (it != new_keys_.end()) return it->second;
        }
        return order_.key(e);
    }

    Program run(const Program& p) {
        // 1. Nodes, from every sum and product of the definitions and outputs.
        // Only the temporaries that the outputs need (a lowered program keeps the others).
        std::set<ex, GiNaC::ex_is_less> live;
        for (const ex& o : p.outputs) symbols_of(o, live);
        std::vector<bool> needed(p.temps.size(), false);
        for (size_t i = p.temps.size(); i-- > 0;)
            if (live.count(p.temps[i])) {
                needed[i] = true;
                symbols_of(p.definitions[i], live);
                live_operations_ += total_operations(count_operations(p.definitions[i]));
            }
        for (const ex& o : p.outputs) live_operations_ += total_operations(count_operations(o));
        for (size_t i = 0; i < p.temps.size(); ++i) {
            if (!needed[i]) continue;
            originals_.insert(p.temps[i]);
            const ex d = resolve(p.definitions[i]);
            if (is_node(d)) {
                const Key m = order_.magnitude(d);
                auto it = defined_.find(m);
                if (it != defined_.end()) {
                    alias(p.temps[i], order_.sign(d) > 0 ? it->second : ex(-it->second));
                } else {
                    // The node is d as it is, named by its temporary; its sign-normal
                    // form is sign(d) times it.
                    make_node(d, 1, p.temps[i]);
                    defined_.emplace(m, order_.sign(d) > 0 ? ex(p.temps[i]) : ex(-p.temps[i]));
                }
            } else {
                alias(p.temps[i], d);
            }
        }
        std::vector<ex> outputs;
        for (const ex& o : p.outputs) outputs.push_back(flatten(resolve(o)));

        // 2. Greedy pairing.
        for (size_t n = 0; n < nodes_.size(); ++n) {
            if (nodes_[n].frozen || nodes_[n].operands.size() > limits_.max_operands) {
                nodes_[n].frozen = true;
                continue;
            }
            const size_t k = nodes_[n].operands.size();
            if (pair_entries_ + k * (k - 1) / 2 > limits_.max_pairs) {
                nodes_[n].frozen = true;
                continue;
            }
            pair_entries_ += k * (k - 1) / 2;
            register_pairs(n);
        }
        bool shared = false;
        while (!ranked_.empty()) {
            const PairKey pk = ranked_.begin()->second;
            merge(pk);
            shared = true;
        }
        if (!shared && !reused_) return p;

        // 3. The program again: single-use new temporaries inlined, every temporary
        //    after those it reads.
        for (const Node& n : nodes_) rebuilt_[n.name] = rebuild(n);
        for (const auto& [s, d] : rebuilt_) count_uses(d);
        for (const auto& [s, d] : opaque_) count_uses(d);
        for (const ex& o : outputs) count_uses(o);
        for (size_t i = 0; i < p.temps.size(); ++i) {
            const TempNote* note = p.note(p.temps[i]);
            section_ = note ? note->section : "";
            emit(p.temps[i]);
        }
        section_.clear();
        for (const ex& o : outputs) {
            const ex e = expanded(o);
            emit_symbols(e);
            out_.outputs.push_back(e);
        }
        for (const auto& [t, note] : p.notes)
            if (emitted_.count(t)) out_.notes.emplace(t, note);
        // A noted temporary that became a new one gives it its note (w2_x; neg_w2_x
        // where it is the negated one).
        for (const GiNaC::symbol& t : p.temps) {
            const TempNote* note = p.note(t);
            if (!note || note->name.empty() || !definition(t)) continue;
            const bool alias = aliases_.count(t), copy = !alias && originals_.count(t) && inlined(t);
            if (!alias && !copy) continue;
            const auto [sign, v] = split_sign(alias ? aliases_.at(t) : body(t));
            if (originals_.count(v) || !emitted_.count(v)) continue;
            TempNote& target = out_.notes[v];
            if (!target.name.empty()) continue;
            const std::string neg = "neg_";
            target.name = sign > 0 ? note->name
                                   : note->name.compare(0, neg.size(), neg) == 0 ? note->name.substr(neg.size())
                                                                                 : neg + note->name;
            if (target.section.empty()) target.section = note->section;
        }
        // Fewer operations by construction; a sign left alone (x = -t) can cost one.
        if (total_operations(count_operations(out_)) >= live_operations_) return p;
        return std::move(out_);
    }

private:
    static void symbols_of(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            out.insert(e);
            return;
        }
        for (size_t i = 0; i < e.nops(); ++i) symbols_of(e.op(i), out);
    }

    static bool is_node(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e); }

    // e with each symbol s replaced by replace(s) (the nodes that do not change kept).
    template <class Replace>
    static ex with_symbols(const ex& e, Replace&& replace) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) return replace(e);
        if (e.nops() == 0) return e;
        GiNaC::exvector ops;
        bool changed = false;
        for (size_t i = 0; i < e.nops(); ++i) {
            ops.push_back(with_symbols(e.op(i), replace));
            changed = changed || !ops.back().is_equal(e.op(i));
        }
        return changed ? with_operands(e, ops) : e;
    }

    // e with the temporaries that stand for others (aliases) replaced.
    ex resolve(const ex& e) const {
        if (aliases_.empty()) return e;
        return with_symbols(e, [this](const ex& s) {
            auto it = aliases_.find(s);
            return it == aliases_.end() ? s : it->second;
        });
    }

    // Temporary t is `value`: an existing node's value (up to sign) or an expression
    // that is not a node (a call, a power, a symbol, a number).
    void alias(const GiNaC::symbol& t, const ex& value) {
        if (GiNaC::is_a<GiNaC::symbol>(split_sign(value).second) || GiNaC::is_a<numeric>(value)) {
            aliases_[t] = value;
            if (node_names_.count(split_sign(value).second)) reused_ = true;
        } else {
            opaque_[t] = value;
        }
    }

    // e over operands and node names: the value of a sum or product is (up to sign)
    // the name of its node, made once per sign-normal form.
    ex flatten(const ex& e) {
        if (!is_node(e)) return e;
        const Key m = order_.magnitude(e);
        const int s = order_.sign(e);
        auto it = defined_.find(m);
        if (it != defined_.end()) reused_ = true;
        if (it == defined_.end()) {
            const GiNaC::symbol name(prefix_ + std::to_string(counter_++));
            new_keys_[name] = m;
            make_node(e, s, name);
            it = defined_.emplace(m, ex(name)).first;
        }
        return s > 0 ? it->second : ex(-it->second);
    }

    // The node of s*e (e a sum or a product), named `name`.
    void make_node(const ex& e, int s, const GiNaC::symbol& name) {
        Node n;
        n.name = name;
        if (GiNaC::is_a<GiNaC::add>(e)) {
            n.sum = true;
            for (const ex& t : order_.operands(e)) {
                numeric c = s;
                ex x = 1;
                if (GiNaC::is_a<numeric>(t)) {
                    c *= GiNaC::ex_to<numeric>(t);
                } else if (GiNaC::is_a<GiNaC::mul>(t)) {
                    const CanonicalOrder::Product pr = order_.product(t);
                    c *= pr.coefficient;
                    if (pr.factors.size() == 1)
                        x = pr.factors[0];
                    else if (!pr.factors.empty())
                        x = GiNaC::mul(pr.factors);
                    const auto [sign, v] = split_sign(flatten(x));
                    c *= sign;
                    x = v;
                } else {
                    x = t;
                }
                n.operands.push_back(operand(x, key_of(x), c));
            }
        } else {
            const CanonicalOrder::Product pr = order_.product(e);
            n.coefficient = pr.coefficient * s;
            for (const ex& f : pr.factors) {
                const auto [sign, v] = split_sign(flatten(f));
                n.coefficient *= sign;
                n.operands.push_back(operand(v, key_of(v), 1));
            }
        }
        std::set<Key> keys;
        for (const Operand& o : n.operands) keys.insert(o.key);
        n.frozen = keys.size() != n.operands.size();  // the same operand twice
        node_names_[n.name] = nodes_.size();
        nodes_.push_back(std::move(n));
    }

    Operand operand(const ex& value, Key key, const numeric& coefficient) {
        return {value, key, coefficient, coefficient_key(coefficient), coefficient_key(-coefficient)};
    }

    Key coefficient_key(const numeric& c) {
        const ex e = c;
        auto it = coefficient_keys_.find(e);
        if (it == coefficient_keys_.end()) it = coefficient_keys_.emplace(e, order_.key(e)).first;
        return it->second;
    }

    PairKey pair_key(const Node& n, size_t i, size_t j) {
        const Operand* a = &n.operands[i];
        const Operand* b = &n.operands[j];
        if (b->key < a->key) std::swap(a, b);
        if (!n.sum) return {2, a->key, b->key, 0, 0};
        if (a->coefficient.is_negative()) return {1, a->key, b->key, a->minus, b->minus};
        return {1, a->key, b->key, a->plus, b->plus};
    }

    // Adds (+1) or removes (-1) node n as an occurrence of pair pk.
    void update(const PairKey& pk, size_t n, int direction) {
        std::set<size_t>& at = occurrences_[pk];
        if (at.size() >= 2) ranked_.erase({-static_cast<long>(at.size()), pk});
        if (direction > 0)
            at.insert(n);
        else
            at.erase(n);
        if (at.size() >= 2) ranked_.insert({-static_cast<long>(at.size()), pk});
        if (at.empty()) occurrences_.erase(pk);
    }

    // Adds node n's pairs.
    void register_pairs(size_t n) {
        const Node& node = nodes_[n];
        for (size_t i = 0; i < node.operands.size(); ++i)
            for (size_t j = i + 1; j < node.operands.size(); ++j) update(pair_key(node, i, j), n, +1);
    }

    // The pair pk as a new temporary, in every node that has it.
    void merge(const PairKey& pk) {
        const std::set<size_t> at = occurrences_.at(pk);
        const GiNaC::symbol name(prefix_ + std::to_string(counter_++));
        Key key = 0x6a09e667f3bcc909ULL;  // from the pair's keys
        for (Key k : pk) key = (key ^ k) * 0x9e3779b97f4a7c15ULL + (key >> 29);
        new_keys_[name] = key;
        Node pair;
        pair.sum = pk[0] == 1;
        pair.name = name;
        pair.frozen = true;
        bool first = true;
        for (size_t n : at) {
            Node& node = nodes_[n];
            size_t ia = node.operands.size(), ib = ia;
            for (size_t i = 0; i < node.operands.size(); ++i) {
                if (node.operands[i].key == pk[1]) ia = i;
                if (node.operands[i].key == pk[2]) ib = i;
            }
            // The node's pairs with either operand go; its pairs with the new one come.
            update(pk, n, -1);
            for (size_t j = 0; j < node.operands.size(); ++j)
                if (j != ia && j != ib) {
                    update(pair_key(node, ia, j), n, -1);
                    update(pair_key(node, ib, j), n, -1);
                }
            const int o = node.sum && node.operands[ia].coefficient.is_negative() ? -1 : 1;
            if (first) {
                pair.operands = {node.operands[ia], node.operands[ib]};
                for (Operand& x : pair.operands)
                    if (o < 0) x = operand(x.value, x.key, -x.coefficient);
                first = false;
            }
            node.operands.erase(node.operands.begin() + static_cast<long>(std::max(ia, ib)));
            node.operands.erase(node.operands.begin() + static_cast<long>(std::min(ia, ib)));
            node.operands.push_back(operand(name, key, o));
            const size_t t = node.operands.size() - 1;
            for (size_t j = 0; j < t; ++j) update(pair_key(node, j, t), n, +1);
        }
        node_names_[name] = nodes_.size();
        nodes_.push_back(std::move(pair));
    }

    static ex rebuild(const Node& n) {
        GiNaC::exvector ops;
        if (n.sum) {
            for (const Operand& o : n.operands) ops.push_back(o.coefficient * o.value);
            return GiNaC::add(ops);
        }
        ops.push_back(n.coefficient);
        for (const Operand& o : n.operands) ops.push_back(o.value);
        return GiNaC::mul(ops);
    }

    // A temporary read inside a call or a power (as the argument or the base) counts
    // as read twice: it stays a temporary, so that arguments and bases stay atoms.
    void count_uses(const ex& e, long weight = 1) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            uses_[e] += weight;
            return;
        }
        if (!is_node(e)) weight = 2;
        for (size_t i = 0; i < e.nops(); ++i) count_uses(e.op(i), weight);
    }

    static bool is_trivial(const ex& e) {
        return GiNaC::is_a<GiNaC::symbol>(split_sign(e).second) || GiNaC::is_a<numeric>(e);
    }

    // Written where it is read: a new temporary that is read once, and a temporary
    // of the input whose sum or product came down to a copy (x = t, x = -t).
    bool inlined(const ex& s) {
        if (originals_.count(s)) return rebuilt_.count(s) && is_trivial(body(s));
        auto u = uses_.find(s);
        return u == uses_.end() || u->second <= 1;
    }

    const ex* definition(const ex& s) const {
        auto r = rebuilt_.find(s);
        if (r != rebuilt_.end()) return &r->second;
        auto a = opaque_.find(s);
        if (a != opaque_.end()) return &a->second;
        auto b = aliases_.find(s);
        if (b != aliases_.end()) return &b->second;
        return nullptr;
    }

    // The definition of temporary s with what is inlined written in.
    ex body(const ex& s) {
        auto m = memo_.find(s);
        if (m != memo_.end()) return m->second;
        const ex v = expanded(*definition(s));
        memo_.emplace(s, v);
        return v;
    }

    ex expanded(const ex& e) {
        return with_symbols(e, [this](const ex& s) { return definition(s) && inlined(s) ? body(s) : s; });
    }

    void emit_symbols(const ex& e) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            emit(GiNaC::ex_to<GiNaC::symbol>(e));
            return;
        }
        for (size_t i = 0; i < e.nops(); ++i) emit_symbols(e.op(i));
    }

    // Defines s (and first what it reads), unless it is an input or inlined. A
    // temporary that stands for another is not defined: nothing reads it (they read
    // the other).
    void emit(const GiNaC::symbol& s) {
        if (emitted_.count(s) || inlined(s) || aliases_.count(s)) return;
        const ex* d = definition(s);
        if (!d) return;  // an input
        emitted_.insert(s);
        const ex e = body(s);
        emit_symbols(e);
        out_.temps.push_back(s);
        out_.definitions.push_back(e);
        if (!originals_.count(s) && !section_.empty()) out_.notes[s] = {"", section_};
    }

    std::string prefix_;
    CommonOperandLimits limits_;
    GiNaC::exmap definitions_;
    CanonicalOrder order_;
    std::map<ex, Key, GiNaC::ex_is_less> new_keys_;  // of the new temporaries
    long counter_ = 0;
    std::deque<Node> nodes_;  // (a deque: GiNaC's symbols are copied, not moved, when a vector grows)
    std::map<ex, size_t, GiNaC::ex_is_less> node_names_;
    std::unordered_map<Key, ex> defined_;  // magnitude key of a sum or product -> its value
    std::map<ex, ex, GiNaC::ex_is_less> aliases_;  // temporaries that are a symbol or a number (up to sign)
    std::map<ex, ex, GiNaC::ex_is_less> opaque_;   // temporaries defined by calls, powers, ...
    std::set<ex, GiNaC::ex_is_less> originals_;
    bool reused_ = false;  // a sum or product met again
    std::map<ex, Key, GiNaC::ex_is_less> coefficient_keys_;
    std::map<PairKey, std::set<size_t>> occurrences_;
    std::set<std::pair<long, PairKey>> ranked_;  // (-number of nodes, pair): the most shared first
    size_t pair_entries_ = 0;
    long live_operations_ = 0;  // of the input, unused temporaries not counted
    std::map<ex, ex, GiNaC::ex_is_less> rebuilt_;
    std::map<ex, long, GiNaC::ex_is_less> uses_;
    std::map<ex, ex, GiNaC::ex_is_less> memo_;
    std::set<ex, GiNaC::ex_is_less> emitted_;
    std::string section_;
    Program out_;
};

}  // namespace

Program share_common_operands(const Program& p, const std::string& prefix, const CommonOperandLimits& limits) {
    return Sharer(p, prefix, limits).run(p);
}

}  // namespace eomgen
