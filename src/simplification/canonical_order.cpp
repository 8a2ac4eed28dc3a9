#include "simplification/canonical_order.hpp"

#include <algorithm>
#include <sstream>
#include <string>

namespace eomgen {

using GiNaC::ex;

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
    // 64-bit FNV-1a style combination, then a final avalanche (splitmix64).
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    return h;
}

std::uint64_t text_hash(const std::string& s) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

}  // namespace

std::uint64_t CanonicalOrder::key(const ex& e) {
    const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
    auto it = memo_.find(node);
    if (it != memo_.end()) return it->second.second;
    std::uint64_t h = 0;
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        auto d = definitions_ ? definitions_->find(e) : GiNaC::exmap::const_iterator();
        if (definitions_ && d != definitions_->end())
            h = mix(1, key(d->second));
        else
            h = mix(2, text_hash(GiNaC::ex_to<GiNaC::symbol>(e).get_name()));
    } else if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
        std::ostringstream s;
        s << e;
        h = mix(3, text_hash(s.str()));
    } else {
        const bool commutative = GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e);
        std::vector<std::uint64_t> ks;
        for (size_t i = 0; i < e.nops(); ++i) ks.push_back(key(e.op(i)));
        if (commutative) std::sort(ks.begin(), ks.end());
        std::uint64_t tag = GiNaC::is_a<GiNaC::add>(e) ? 4 : GiNaC::is_a<GiNaC::mul>(e) ? 5 : GiNaC::is_a<GiNaC::power>(e) ? 6 : 7;
        if (GiNaC::is_a<GiNaC::function>(e)) tag = mix(7, text_hash(GiNaC::ex_to<GiNaC::function>(e).get_name()));
        h = tag;
        for (auto k : ks) h = mix(h, k);
    }
    memo_.emplace(node, std::make_pair(e, h));
    return h;
}

std::vector<ex> CanonicalOrder::operands(const ex& e) {
    std::vector<ex> ops;
    for (size_t i = 0; i < e.nops(); ++i) ops.push_back(e.op(i));
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        std::vector<std::pair<std::uint64_t, ex>> keyed;
        for (const auto& o : ops) keyed.emplace_back(key(o), o);
        std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (size_t i = 0; i < ops.size(); ++i) ops[i] = keyed[i].second;
    }
    return ops;
}

}  // namespace eomgen
