// The notes on a program's temporaries (cse.hpp TempNote: the quantity's name and
// the recursion's section) through ProgramBuilder and the passes of
// program_transforms.hpp, which the generated code shows as `w2_x` under
// `// link 'link2': ...`. The values of the programs never change.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "simplification/program_builder.hpp"
#include "simplification/program_transforms.hpp"

namespace eomgen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

// The inlined outputs of `a` and `b` are the same expressions.
void expect_same_values(const Program& a, const Program& b) {
    const auto x = inline_program(a), y = inline_program(b);
    ASSERT_EQ(x.size(), y.size());
    for (size_t i = 0; i < x.size(); ++i) EXPECT_TRUE((x[i] - y[i]).expand().is_zero()) << x[i] << " vs " << y[i];
}

TEST(ProgramBuilder, NamesAndSectionsAreNotedOnItsTemporaries) {
    const symbol a("a"), b("b"), c("c");
    ProgramBuilder builder("t");
    builder.set_section("first");
    const ex ab = builder.define(a * b);
    builder.name(ab, "w1_x");
    builder.name(ab, "other");  // the first name stays
    builder.set_section("second");
    const ex minus = builder.define(-(a + c));  // kept as a + c, used negated?
    builder.name(minus, "w2_y");
    builder.name(builder.define(a), "not_a_temporary");  // a symbol: nothing to name
    builder.name(ex(3), "three");
    const Program& p = builder.program();
    ASSERT_EQ(p.temps.size(), 2u);
    ASSERT_NE(p.note(p.temps[0]), nullptr);
    EXPECT_EQ(p.note(p.temps[0])->name, "w1_x");
    EXPECT_EQ(p.note(p.temps[0])->section, "first");
    ASSERT_NE(p.note(p.temps[1]), nullptr);
    EXPECT_EQ(p.note(p.temps[1])->section, "second");
    // The temporary holds w2_y itself, or its negative when define returned -t.
    const bool negated = GiNaC::is_a<GiNaC::mul>(minus);
    EXPECT_EQ(p.note(p.temps[1])->name, negated ? "neg_w2_y" : "w2_y");
    EXPECT_EQ(p.notes.size(), 2u);

    // A sign-flipped copy of a named temporary: naming it "neg_X" names nothing new,
    // and naming -t "neg_X" gives t the name X.
    ProgramBuilder other("u");
    const ex t = other.define(a * c);
    const ex back = other.define(-a * c);
    EXPECT_TRUE(back.is_equal(-t));
    other.name(back, "neg_f3_z");
    EXPECT_EQ(other.program().note(t)->name, "f3_z");
}

TEST(ProgramTransforms, SectionsComeTogetherInTheOrderTheProgramDefinesThem) {
    // Two sections whose temporaries the outputs' depth-first order would
    // interleave: out = (s1 + u1) * (s2 + u2) + ..., s1, u1 in "link 1", s2, u2 in
    // "link 2".
    const symbol q1("q1"), q2("q2"), m("m");
    ProgramBuilder b("_b");
    b.set_section("link 1");
    const ex s1 = b.define(GiNaC::sin(q1));
    const ex w1 = b.define(m * s1 + q2);
    b.name(w1, "w1_x");
    b.set_section("link 2");
    const ex s2 = b.define(GiNaC::cos(q2));
    const ex w2 = b.define(w1 * s2 + m);
    b.name(w2, "w2_x");
    const ex u2 = b.define(w2 * w2 * m + q1);
    b.set_section("");
    Program raw = b.program();
    raw.outputs = {u2 * w1 + s2, w2 - w1 * q1};
    const Program p = prepare_for_code(raw, "x");
    expect_same_values(p, raw);
    // Every temporary noted with its section, link 1's before link 2's.
    std::vector<std::string> sections;
    for (const auto& t : p.temps) {
        ASSERT_NE(p.note(t), nullptr) << t;
        sections.push_back(p.note(t)->section);
    }
    EXPECT_TRUE(std::is_sorted(sections.begin(), sections.end())) << "link 1 then link 2";
    // Names: the noted ones, sines and cosines after their argument, the rest numbered.
    std::set<std::string> names;
    for (const auto& t : p.temps) names.insert(t.get_name());
    for (const char* expected : {"w1_x", "w2_x", "sin_q1", "cos_q2", "x0"}) EXPECT_TRUE(names.count(expected)) << expected;
    EXPECT_EQ(p.temps.size(), 5u);
}

TEST(ProgramTransforms, NamesThatAreTakenOrLookNumberedAreNotGiven) {
    const symbol q1("q1"), a("a");
    ProgramBuilder b("_b");
    b.set_section("link 1");
    const ex s = b.define(GiNaC::sin(q1));
    const ex t1 = b.define(a * s + 1);
    b.name(t1, "w1_x");
    const ex t2 = b.define(t1 * t1 + a);
    b.name(t2, "x7");  // the form of a numbered temporary
    Program raw = b.program();
    raw.outputs = {t2 * a + t1};
    const Program p = prepare_for_code(raw, "x", {"w1_x", "sin_q1"});
    expect_same_values(p, raw);
    std::set<std::string> names;
    for (const auto& t : p.temps) names.insert(t.get_name());
    EXPECT_EQ(names, (std::set<std::string>{"x0", "x1", "x2"}));
}

TEST(ProgramTransforms, AProgramWithoutNotesIsNumberedInOrder) {
    const symbol x("x"), y("y");
    const std::vector<ex> outputs{GiNaC::sin(x) * GiNaC::pow(x + y, 2) + GiNaC::cos(y), GiNaC::pow(x + y, 3) * y};
    const Program cse = eliminate_common_subexpressions(outputs, "t");
    const Program p = prepare_for_code(cse, "v");
    expect_same_values(p, cse);
    long k = 0;
    for (const auto& t : p.temps) {
        const std::string name = t.get_name();
        if (name.rfind("sin_", 0) == 0 || name.rfind("cos_", 0) == 0) continue;
        EXPECT_EQ(name, "v" + std::to_string(k++));
    }
    EXPECT_TRUE(p.notes.empty());
}

TEST(ProgramTransforms, RepeatedProductsAreMultipliedOnce) {
    // a·b is a term of t0 and t1 (3·a·b) and all of t2; t0·d of t1 and of an output
    // (2·t0·d); a² of two outputs. Each becomes a temporary: 10 multiplications to 6.
    const symbol a("a"), b("b"), c("c"), d("d");
    const symbol t0("t0"), t1("t1"), t2("t2");
    Program p;
    p.temps = {t0, t1, t2};
    p.definitions = {a * b + c, 3 * a * b + t0 * d, a * b};
    p.outputs = {t1 + t2 * c, 2 * t0 * d + GiNaC::pow(a, 2), GiNaC::pow(a, 2) - c, b * c};
    p.notes[t0] = TempNote{"w1_x", "link 'one'"};
    EXPECT_EQ(count_operations(p).multiplications, 11);
    const Program shared = share_repeated_products(p, "s");
    expect_same_values(shared, p);
    EXPECT_EQ(count_operations(shared).multiplications, 7);  // b·c occurs once: not shared
    EXPECT_EQ(shared.temps.size(), 5u);                      // t0, t1, a·b, a², t0·d (t2 is a·b's)
    for (size_t i = 0; i < shared.temps.size(); ++i)         // each defined before it is used
        for (size_t j = i; j < shared.temps.size(); ++j) EXPECT_FALSE(shared.definitions[i].has(shared.temps[j]));
    ASSERT_NE(shared.note(t0), nullptr);
    EXPECT_EQ(shared.note(t0)->name, "w1_x");
    const Program code = prepare_for_code(shared, "v");
    expect_same_values(code, p);
    EXPECT_EQ(count_operations(code).multiplications, 7);
}

// GiNaC stores a spring's ½k(s − r)² as ½k(r − s)² in some runs: its hash order,
// seeded with addresses, picks the sign of an even power's base. The base the code
// computes into a temporary is the same either way (and an odd power takes the
// sign out), so the generated bytes are too.
TEST(ProgramTransforms, ThePowerOfASumIsLoweredTheSameWhicheverSignItsBaseHas) {
    const symbol s("s"), r("r");
    // Both signs as runs may have them (held: in one process GiNaC would give both
    // the sign of its own order).
    auto held = [](const ex& base, int n) -> ex { return GiNaC::power(base, n).hold(); };
    auto lowered = [&](const ex& value) {  // value as a temporary's definition, lowered as it is
        const symbol t("t");
        Program p;
        p.temps = {t};
        p.definitions = {value};
        p.outputs = {t};
        return lower_for_code(p);
    };
    for (const int n : {2, 3, -2}) {
        const ex up = held(s - r, n), down = held(r - s, n);
        ASSERT_FALSE(up.op(0).is_equal(down.op(0)));  // the test can fail
        const Program x = lowered(up), y = lowered(down);
        ASSERT_FALSE(x.definitions.empty());
        ASSERT_FALSE(y.definitions.empty());
        // The base's temporary, computed first, is the same sum.
        EXPECT_TRUE(x.definitions[0].is_equal(y.definitions[0])) << x.definitions[0] << " vs " << y.definitions[0];
        EXPECT_TRUE((inline_program(x)[0] - up).expand().is_zero()) << n;
        EXPECT_TRUE((inline_program(y)[0] - down).expand().is_zero()) << n;
    }
}

TEST(ProgramTransforms, SpecialiseAndConcatenateCarryTheNotes) {
    const symbol q("q"), qd("qd"), qdd("qdd"), m("m");
    ProgramBuilder b("_b");
    b.set_section("link 1");
    const ex w = b.define(qd * GiNaC::cos(q) + m);
    b.name(w, "w1_x");
    const ex wd = b.define(qdd * GiNaC::sin(q) + w * qd);
    b.name(wd, "wd1_x");
    const ex f = b.define(m * wd - w * w);
    b.name(f, "f1_x");
    Program raw = b.program();
    raw.outputs = {f * q};

    // At qd = 0, w1_x is m (no temporary); wd1_x and f1_x keep their names.
    const Program at_rest = specialise(raw, {{qd, 0}});
    expect_same_values(at_rest, [&] {
        Program r = raw;
        for (auto& o : r.outputs) o = o.subs(GiNaC::exmap{{qd, 0}});
        for (auto& d : r.definitions) d = d.subs(GiNaC::exmap{{qd, 0}});
        return r;
    }());
    std::set<std::string> names;
    for (const auto& t : at_rest.temps)
        if (const TempNote* note = at_rest.note(t)) {
            EXPECT_EQ(note->section, "link 1");
            names.insert(note->name);
        }
    EXPECT_TRUE(names.count("wd1_x"));
    EXPECT_TRUE(names.count("f1_x"));
    EXPECT_FALSE(names.count("w1_x"));

    const Program both = concatenate({raw, at_rest}, "_c");
    expect_same_values(both, [&] {
        Program r;
        const auto x = inline_program(raw), y = inline_program(at_rest);
        r.outputs = x;
        r.outputs.insert(r.outputs.end(), y.begin(), y.end());
        return r;
    }());
    size_t named = 0;
    for (const auto& t : both.temps)
        if (const TempNote* note = both.note(t); note && !note->name.empty()) ++named;
    EXPECT_GE(named, 3u);
    const Program code = prepare_for_code(both, "x");
    std::set<std::string> code_names;
    for (const auto& t : code.temps) code_names.insert(t.get_name());
    EXPECT_TRUE(code_names.count("w1_x"));
    EXPECT_TRUE(code_names.count("f1_x"));
}

}  // namespace
}  // namespace eomgen
