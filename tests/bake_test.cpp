// Substituting into a model and baking parameters (model/bake.hpp): every
// expression a model holds is substituted into (placements, axes, springs, damping,
// rotors, friction, masses, centres of mass, inertias, gravity), nothing else
// changes, baked parameters leave Model::parameters, and the --bake names resolve
// (or are refused with their messages).
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "model/bake.hpp"

namespace eomgen {
namespace {

// Every parameter in some field of some link: DH (pre and post), origin xyz and rpy,
// spring, damping, rotor, friction, mass, com, inertia and gravity. `p` has no
// default value.
const char* kEveryField = R"(name: every_field
gravity: [0, 0, -g]
parameters:
  g: {value: 9.81}
  a: {value: 0.5}
  al: {value: 0.25}
  m: {value: 2}
  c: {value: 0.1}
  i: {value: 0.01}
  k: {value: 30}
  q0: {value: 0.2}
  b: {value: 0.3}
  jm: {value: 1/100000}
  r: {value: 40}
  bv: {value: 0.05}
  fc: {value: 0.4}
  eps: {value: 0.02}
  p: {doc: 'no default value'}
links:
  - name: l1
    joint: {name: theta1, spring: {stiffness: k, rest: q0}, damping: b, rotor: {inertia: jm, gear_ratio: r}}
    dh: {a: a, alpha: al}
    mass: m + p
    com: [c, 0, 0]
    inertia: {ixx: i, iyy: i, izz: i}
  - name: l2
    joint: {name: x2, type: prismatic, axis: [1, 0, 0], friction: {viscous: bv, coulomb: fc, smoothing: eps}}
    origin: {xyz: [a, 0, 0], rpy: [al, 0, 0]}
    mass: m
    com: [0, c, 0]
    inertia: {ixx: i, iyy: i, izz: i}
)";

Model every_field() {
    Model m = parse_model(kEveryField, "every_field.yaml");
    // Model files give axes as numbers; a model built in code may use a parameter.
    m.links[1].joint.axis = {m.find_parameter("a")->symbol * 2, 0, 0};
    return m;
}

void collect(const GiNaC::ex& e, std::set<std::string>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) out.insert(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    for (size_t k = 0; k < e.nops(); ++k) collect(e.op(k), out);
}
void collect(const Vec3& v, std::set<std::string>& out) {
    for (const auto& e : v) collect(e, out);
}
void collect(const Mat3& a, std::set<std::string>& out) {
    for (const auto& row : a) collect(row, out);
}

// The names of the symbols in the model's expressions, field by field.
std::set<std::string> symbols_in(const Model& m) {
    std::set<std::string> out;
    collect(m.gravity, out);
    for (const Link& l : m.links) {
        collect(l.pre.R, out);
        collect(l.pre.p, out);
        collect(l.post.R, out);
        collect(l.post.p, out);
        collect(l.mass, out);
        collect(l.com, out);
        collect(l.inertia, out);
        const Joint& j = l.joint;
        collect(j.axis, out);
        if (j.spring_stiffness) collect(*j.spring_stiffness, out);
        collect(j.spring_rest, out);
        if (j.damping) collect(*j.damping, out);
        if (j.rotor) {
            collect(j.rotor->inertia, out);
            collect(j.rotor->gear_ratio, out);
        }
        if (j.friction) {
            collect(j.friction->viscous, out);
            collect(j.friction->coulomb, out);
            collect(j.friction->smoothing, out);
        }
    }
    return out;
}

std::vector<std::string> names_of(const Model& m) {
    std::vector<std::string> out;
    for (const auto& p : m.parameters) out.push_back(p.name);
    return out;
}

TEST(Bake, SubstituteIntoModelReachesEveryExpression) {
    const Model m = every_field();
    const std::set<std::string> all{"g", "a", "al", "m", "c", "i", "k", "q0", "b", "jm", "r", "bv", "fc", "eps", "p"};
    ASSERT_EQ(symbols_in(m), all);
    const Model s = substitute_into_model(m, m.default_values());
    EXPECT_EQ(symbols_in(s), std::set<std::string>{"p"});  // the one without a value
    EXPECT_EQ(names_of(s), names_of(m));                   // the parameters stay
    EXPECT_EQ(s.name, m.name);
    EXPECT_EQ(s.coordinate_links, m.coordinate_links);
    EXPECT_TRUE(s.links[1].pre.p[0].is_equal(GiNaC::numeric(1, 2)));
    EXPECT_TRUE(s.links[1].joint.axis[0].is_equal(1));
    EXPECT_TRUE(s.links[0].joint.rotor->inertia.is_equal(GiNaC::numeric(1, 100000)));
    EXPECT_TRUE((s.links[0].mass - m.find_parameter("p")->symbol - 2).is_zero());
}

TEST(Bake, SubstituteIntoModelChangesOnlyWhatIsNamed) {
    const Model m = every_field();
    const GiNaC::ex a = m.find_parameter("a")->symbol, g = m.find_parameter("g")->symbol;
    const Model s = substitute_into_model(m, {{a, 3}, {g, m.find_parameter("m")->symbol}});
    std::set<std::string> expected = symbols_in(m);
    expected.erase("a");
    expected.erase("g");
    EXPECT_EQ(symbols_in(s), expected);
    EXPECT_TRUE(s.gravity[2].is_equal(-m.find_parameter("m")->symbol));
    EXPECT_TRUE(s.links[1].joint.axis[0].is_equal(6));
    const Model same = substitute_into_model(m, {});
    EXPECT_EQ(symbols_in(same), symbols_in(m));
    EXPECT_TRUE(same.links[0].post.p[0].is_equal(m.links[0].post.p[0]));
}

TEST(Bake, BakedParametersLeaveTheModel) {
    const Model m = every_field();
    const Model b = bake_parameters(m, {"a", "m"});
    EXPECT_EQ(names_of(b), (std::vector<std::string>{"g", "al", "c", "i", "k", "q0", "b", "jm", "r", "bv", "fc",
                                                     "eps", "p"}));
    std::set<std::string> expected = symbols_in(m);
    expected.erase("a");
    expected.erase("m");
    EXPECT_EQ(symbols_in(b), expected);
    EXPECT_TRUE(b.links[1].mass.is_equal(2));
    EXPECT_EQ(names_of(bake_parameters(m, {})), names_of(m));
}

TEST(Bake, BakeNamesResolveInModelOrder) {
    const Model m = every_field();
    EXPECT_EQ(inertial_parameters(m), (std::vector<std::string>{"m", "c", "i", "p"}));
    EXPECT_EQ(resolve_bake_names(m, {"k", "", "g", "k"}), (std::vector<std::string>{"g", "k"}));
    EXPECT_EQ(resolve_bake_names(m, {"non-inertial"}),
              (std::vector<std::string>{"g", "a", "al", "k", "q0", "b", "jm", "r", "bv", "fc", "eps"}));
    auto message = [&](const std::vector<std::string>& names) {
        try {
            resolve_bake_names(m, names);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(message({"g", "zz"}), "--bake: 'zz' is not a parameter of model every_field");
    EXPECT_EQ(message({"all"}), "--bake: parameter 'p' has no default value");
    EXPECT_EQ(message({"m", "p"}), "--bake: parameter 'p' has no default value");
}

}  // namespace
}  // namespace eomgen
