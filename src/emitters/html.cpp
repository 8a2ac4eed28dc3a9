#include "emitters/html.hpp"

#include <cmath>
#include <functional>
#include <optional>
#include <iomanip>
#include <sstream>

#include "emitters/mathml_notation.hpp"
#include "emitters/mathml_syntax.hpp"
#include "emitters/notation.hpp"
#include "emitters/templates.hpp"
#include "model/geometry.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

std::string mi(const std::string& text) { return "<mi>" + xml_escape(text) + "</mi>"; }
std::string mo(const std::string& text) { return "<mo>" + text + "</mo>"; }
std::string mrow(const std::string& content) { return "<mrow>" + content + "</mrow>"; }
/// base with a subscript of digits, letters and commas: sub(mi("M"), "11"), sub(mi("x"), "c1"), sub(mi("A"), "3,1").
std::string sub(const std::string& base, const std::string& index) {
    std::string s;
    for (size_t i = 0; i < index.size();) {
        size_t j = i;
        if (index[i] == ',') {
            s += mo(",");
            ++i;
            continue;
        }
        const bool digit = std::isdigit(static_cast<unsigned char>(index[i]));
        while (j < index.size() && index[j] != ',' && (std::isdigit(static_cast<unsigned char>(index[j])) != 0) == digit) ++j;
        const std::string part = index.substr(i, j - i);
        s += digit ? "<mn>" + part + "</mn>" : mi(part);
        i = j;
    }
    return "<msub>" + base + mrow(s) + "</msub>";
}
std::string sup(const std::string& base, const std::string& exponent) {
    return "<msup>" + mrow(base) + mrow(exponent) + "</msup>";
}
std::string dotted(const std::string& base) { return "<mover accent=\"true\">" + base + "<mo>&#x2D9;</mo></mover>"; }
std::string math(const std::string& content) { return "<math>" + content + "</math>"; }
const std::string kTau = "<mi>&#x3C4;</mi>", kOmega = "<mi>&#x3C9;</mi>", kGamma = "<mi>&#x3B3;</mi>",
                  kLagrangian = "<mi mathvariant=\"script\">L</mi>", kPartial = "<mo>&#x2202;</mo>";
std::string idx(int i) { return std::to_string(i + 1); }
std::string partial(const std::string& of, const std::string& by) {
    return "<mfrac>" + mrow(kPartial + of) + mrow(kPartial + by) + "</mfrac>";
}
std::string column(int n, const std::function<std::string(int)>& s) {
    std::string rows;
    for (int i = 0; i < n; ++i) rows += "<mtr><mtd>" + s(i) + "</mtd></mtr>";
    return "<mrow><mo>[</mo><mtable>" + rows + "</mtable><mo>]</mo></mrow>";
}
std::string symbol_matrix(int r, int c, const std::function<std::string(int, int)>& s) {
    std::string rows;
    for (int i = 0; i < r; ++i) {
        rows += "<mtr>";
        for (int j = 0; j < c; ++j) rows += "<mtd>" + s(i, j) + "</mtd>";
        rows += "</mtr>";
    }
    return "<mrow><mo>[</mo><mtable>" + rows + "</mtable><mo>]</mo></mrow>";
}

std::string number_text(double v) {
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
}

const char* joint_type(JointType t) {
    return t == JointType::Revolute ? "revolute" : t == JointType::Prismatic ? "prismatic" : "fixed";
}

class Writer {
public:
    Writer(const Model& model, const Dynamics& d) : model_(model), d_(d), notation_(model), mn_(notation_) {}

    struct Eq {
        std::string lhs;  // MathML
        ex rhs;
        std::string id;
    };

    std::string q(int i) const { return mathml_identifier(model_.coordinate(i).name); }
    std::string qd(int i) const { return mathml_identifier(model_.coordinate(i).name + "_dot"); }
    std::string qdd(int i) const { return mathml_identifier(model_.coordinate(i).name + "_ddot"); }
    /// Inline math of an expression in lecture notation.
    std::string m(const ex& e) const { return math(mn_.terms(e)); }
    std::string row3(const Vec3& v) const {
        return "<mrow><mo>(</mo>" + mrow(mn_.terms(v[0])) + mo(",") + mrow(mn_.terms(v[1])) + mo(",") +
               mrow(mn_.terms(v[2])) + "<mo>)</mo></mrow>";
    }
    std::string tuple(const Vec3& v) const { return math(row3(v)); }

    /// One display equation in its own horizontally scrolling box.
    void display(const std::string& content, const std::string& id = "") {
        out << "<div class=\"eq\"" << (id.empty() ? "" : " id=\"" + id + "\"") << "><math display=\"block\">" << content
            << "</math></div>\n";
    }
    void equations(const std::vector<Eq>& eqs) {
        for (const auto& e : eqs) display(mrow(e.lhs) + mo("=") + mrow(mn_.terms(e.rhs)), e.id);
    }
    /// One equation per entry (the upper triangle, M12 = M21, when symmetric), box ids `id`+row+column.
    void matrix(const ExMatrix& A, const std::function<std::string(int, int)>& name, const std::string& id,
                bool symmetric) {
        std::vector<Eq> eqs;
        for (size_t i = 0; i < A.size(); ++i)
            for (size_t j = symmetric ? i : 0; j < A[i].size(); ++j) {
                const int r = static_cast<int>(i), c = static_cast<int>(j);
                std::string l = name(r, c);
                if (symmetric && i != j) l += mo("=") + name(c, r);
                eqs.push_back({l, A[i][j], id.empty() ? "" : id + idx(r) + idx(c)});
            }
        equations(eqs);
    }
    void vector(const ExVector& v, const std::function<std::string(int)>& name, const std::string& id) {
        std::vector<Eq> eqs;
        for (size_t i = 0; i < v.size(); ++i)
            eqs.push_back({name(static_cast<int>(i)), v[i], id.empty() ? "" : id + idx(static_cast<int>(i))});
        equations(eqs);
    }

    /// The abbreviations used so far, one equation each.
    std::string legend() {
        if (notation_.legend().empty()) return "";
        std::ostringstream s;
        s << "<p>Abbreviations:</p>\n";
        for (const auto& [abbr, meaning] : notation_.legend()) {
            const AbbreviationMeaning am = abbreviation_meaning(meaning);
            std::string arg;
            for (const auto& c : am.coordinates) arg += (arg.empty() ? "" : mo("+")) + mathml_identifier(c);
            if (am.coordinates.size() > 1) arg = "<mrow><mo>(</mo>" + mrow(arg) + "<mo>)</mo></mrow>";
            s << "<div class=\"eq\" id=\"legend-" << abbr << "\"><math display=\"block\">"
              << MathmlNotation::abbreviation(abbr) << mo("=") << "<mrow>" << mi(am.is_sin ? "sin" : "cos")
              << "<mo>&#x2061;</mo>" << arg << "</mrow></math></div>\n";
        }
        return s.str();
    }

    const Model& model_;
    const Dynamics& d_;
    Notation notation_;
    MathmlNotation mn_;
    std::ostringstream out;
    // Where the legend of abbreviations goes (known once the whole body is written);
    // a position, not a marker in the text, which a model's doc could hold too.
    std::optional<std::streamoff> legend_at;
};

void model_section(Writer& w) {
    const Model& m = w.model_;
    auto& out = w.out;
    out << "<h2>The model</h2>\n<p>Model <code>" << xml_escape(m.name) << "</code>";
    if (!m.source.empty() && m.source != "<built-in>") out << ", read from <code>" << xml_escape(m.source) << "</code>";
    out << ". Gravity " << math("<mi mathvariant=\"bold\">g</mi>" + mo("=") + w.row3(m.gravity))
        << " in the base frame.</p>\n";
    out << "<div class=\"wide\"><table>\n<tr><th>Link</th><th>Parent</th><th>Joint</th><th>Mass</th>"
           "<th>Centre of mass (link frame)</th><th>Inertia about the centre of mass</th></tr>\n";
    static const char* axes[3] = {"x", "y", "z"};
    for (const auto& link : m.links) {
        out << "<tr><td><code>" << xml_escape(link.name) << "</code></td><td>"
            << (link.parent < 0 ? std::string("base") : "<code>" + xml_escape(m.links[link.parent].name) + "</code>")
            << "</td><td>";
        if (link.joint.type == JointType::Fixed) {
            out << "fixed";
        } else {
            out << math(mathml_identifier(link.joint.name)) << ", " << joint_type(link.joint.type) << " along "
                << w.tuple(link.joint.axis);
            if (link.placement != PlacementKind::Origin)
                out << " (" << (link.placement == PlacementKind::DH ? "DH" : "modified DH") << ")";
            if (link.joint.spring_stiffness) out << "; spring " << w.m(*link.joint.spring_stiffness);
            if (link.joint.damping) out << "; damping " << w.m(*link.joint.damping);
            if (const auto& c = link.joint.mimic)
                out << "; coupled: " << w.m(c->multiplier * GiNaC::ex(c->q) + c->offset) << " (offset in its placement)";
        }
        out << "</td><td>" << w.m(link.mass) << "</td><td>" << w.tuple(link.com) << "</td><td>";
        if (!link.has_inertia) {
            out << "point mass";
        } else {
            std::string entries;
            for (int i = 0; i < 3; ++i)
                for (int j = i; j < 3; ++j)
                    if (!link.inertia[i][j].is_zero())
                        entries += (entries.empty() ? "" : ", ") +
                                   math(sub(mi("I"), std::string(axes[i]) + axes[j]) + mo("=") + w.mn_.terms(link.inertia[i][j]));
            out << (entries.empty() ? "0" : entries);
        }
        out << "</td></tr>\n";
    }
    out << "</table></div>\n";
    out << "<div class=\"wide\"><table>\n<tr><th>Parameter</th><th>Name</th><th>Default</th><th>Meaning</th></tr>\n";
    for (const auto& p : m.parameters)
        out << "<tr><td>" << math(mathml_identifier(p.name)) << "</td><td><code>" << xml_escape(p.name) << "</code></td><td>"
            << (p.value ? number_text(*p.value) : "&#x2014;") << "</td><td>" << xml_escape(p.doc) << "</td></tr>\n";
    out << "</table></div>\n<h3>Generalized coordinates</h3>\n<p>";
    for (int i = 0; i < m.dof(); ++i) {
        const auto& link = m.links[m.coordinate_links[i]];
        out << (i ? "; " : "") << math(w.q(i)) << ", the " << joint_type(link.joint.type) << " joint of <code>"
            << xml_escape(link.name) << "</code>";
    }
    out << ". Velocities " << math(w.qd(0)) << ", &#x2026;, accelerations " << math(w.qdd(0)) << ", &#x2026;.</p>\n";
    if (const std::string renamed = m.renamed_text(); !renamed.empty())
        out << "<p>The file's names made identifiers: " << xml_escape(renamed) << ".</p>\n";
    if (const std::string coupled = m.couplings_text(); !coupled.empty())
        out << "<p>Coupled joints (mimic), with no coordinates of their own: " << xml_escape(coupled)
            << ". Their motion enters the kinematics through their leaders' coordinates, and each one's joint torque, "
               "times its multiplier, is in its leader's row of the equations.</p>\n";
    w.legend_at = out.tellp();
}

void links_section(Writer& w, const std::vector<LinkEnergy>& links) {
    auto& out = w.out;
    out << "<h2>Kinetic and potential energy of each link</h2>\n<p>For link <i>i</i> with mass <i>m<sub>i</sub></i>, "
           "T<sub>i</sub> = &#xBD; m<sub>i</sub> v<sub>ci</sub><sup>2</sup> + &#xBD; &#x3C9;<sub>i</sub><sup>T</sup> "
           "I<sub>i</sub> &#x3C9;<sub>i</sub> and V<sub>i</sub> = &#x2212;m<sub>i</sub> g&#xB7;p<sub>ci</sub> (plus "
           "&#xBD;k(q&#x2212;q<sub>0</sub>)<sup>2</sup> for a spring at its joint); the velocity is the time derivative "
           "of the position by the chain rule.</p>\n";
    for (size_t i = 0; i < links.size(); ++i) {
        const LinkEnergy& e = links[i];
        const std::string k = std::to_string(i + 1);
        out << "<h3>Link " << k << ": <code>" << xml_escape(e.link) << "</code></h3>\n";
        if (!e.has_mass && !e.has_inertia) out << "<p>A massless link: it carries no kinetic or gravitational energy.</p>\n";
        std::vector<Writer::Eq> eqs;
        for (const auto& [label, value] : link_energy_equations(e, static_cast<int>(i) + 1)) {
            const std::string kernel = mathml_identifier(label.kernel);
            const std::string name = sub(label.dot ? dotted(kernel) : kernel, label.subscript);
            eqs.push_back({label.power != 1 ? sup(name, "<mn>" + std::to_string(label.power) + "</mn>") : name, value, ""});
        }
        w.equations(eqs);
    }
}

void lagrange_section(Writer& w, const ex* lagrangian) {
    const Dynamics& d = w.d_;
    auto& out = w.out;
    const int n = w.model_.dof();
    out << "<h2>The Lagrangian and the Lagrange equations</h2>\n";
    if (!lagrangian) {
        out << "<p class=\"note\">The intermediate steps (the per-link energies and the literal Lagrange derivatives) are "
               "left out"
            << (d.simplified ? " for a model of " + std::to_string(n) + " coordinates; the results follow."
                             : ": the expressions are too large to print (see --json or --cpp).")
            << "</p>\n";
        return;
    }
    out << "<p>Summing over the links, T = &#x3A3; T<sub>i</sub> and V = &#x3A3; V<sub>i</sub>:</p>\n";
    w.equations({{mi("T"), d.T, ""}, {mi("V"), d.V, ""}, {kLagrangian + mo("=") + mi("T") + mo("&#x2212;") + mi("V"),
                                                         *lagrangian, ""}});
    out << "<p>For each coordinate, "
        << math(sub(kTau, "i") + mo("=") + "<mfrac><mi>d</mi><mrow><mi>d</mi><mi>t</mi></mrow></mfrac>" +
                partial(kLagrangian, sub(dotted(mi("q")), "i")) + mo("&#x2212;") + partial(kLagrangian, sub(mi("q"), "i")))
        << " (plus the damping force where a joint has one).</p>\n";
    for (int i = 0; i < n; ++i) {
        const LagrangeSteps& s = d.steps[i];
        out << "<h3>Coordinate " << math(w.q(i)) << "</h3>\n";
        w.equations({{partial(kLagrangian, w.qd(i)), s.dL_dqd, ""},
                     {"<mfrac><mi>d</mi><mrow><mi>d</mi><mi>t</mi></mrow></mfrac>" + partial(kLagrangian, w.qd(i)),
                      s.ddt_dL_dqd, ""},
                     {partial(kLagrangian, w.q(i)), s.dL_dq, ""},
                     {sub(kTau, idx(i)), s.tau, ""}});
    }
}

void newton_euler_section(Writer& w, const std::vector<LinkMotion>& motion) {
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    out << "<h2>Newton&#x2013;Euler: force and moment balance of each link</h2>\n<p>For link <i>i</i> with parent "
           "<i>p</i>, every vector in base-frame components: the parent's force f<sub>p,i</sub> and moment "
           "n<sub>p,i</sub> on the link balance gravity, the children's forces and the link's inertia; solving from "
           "the tip inward eliminates the interaction forces, and each joint torque is the projection on the joint "
           "axis.</p>\n";
    if (motion.size() != m.links.size() || d.reactions.size() != m.links.size()) {
        out << "<p class=\"note\">The per-link quantities are left out for a model of this size; the results follow.</p>\n";
        return;
    }
    static const char* axis[3] = {"x", "y", "z"};
    for (size_t i = 0; i < m.links.size(); ++i) {
        const LinkMotion& lm = motion[i];
        const std::string k = std::to_string(i + 1);
        const std::string parent = m.links[i].parent < 0 ? "0" : std::to_string(m.links[i].parent + 1);
        out << "<h3>Link " << k << ": <code>" << xml_escape(m.links[i].name) << "</code></h3>\n";
        auto three = [&](const std::string& base, const Vec3& v) {
            for (int c = 0; c < 3; ++c)
                w.equations({{sub("<mrow><mo>(</mo>" + base + "<mo>)</mo></mrow>", axis[c]), v[c], ""}});
        };
        three(sub(kOmega, k), lm.omega);
        three(sub(dotted(kOmega), k), lm.omega_dot);
        three(sub(dotted(mi("v")), "c" + k), lm.acceleration);
        three("<msub><mi>f</mi><mrow><mn>" + parent + "</mn><mo>,</mo><mn>" + k + "</mn></mrow></msub>", lm.force);
        three("<msub><mi>n</mi><mrow><mn>" + parent + "</mn><mo>,</mo><mn>" + k + "</mn></mrow></msub>", lm.moment);
        const int qi = m.coordinate_index(static_cast<int>(i));
        if (qi >= 0) w.equations({{sub(kTau, idx(qi)), d.tau[qi], ""}});
    }
}

// The loads' generalized forces by virtual work (latex.cpp's loads_section).
void loads_section(Writer& w, const std::vector<AppliedLoad>& loads) {
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    out << "<h2>External loads: generalized forces by virtual work</h2>\n"
           "<p>The loads, in base axes: each force <i>F</i> acts at the point <i>p</i> of its link and each torque "
           "<i>N</i> on the link as a whole.</p>\n";
    for (size_t k = 0; k < loads.size(); ++k) {
        const AppliedLoad& l = loads[k];
        out << "<h3>Load " << k + 1 << ": on link <code>" << xml_escape(m.links[static_cast<size_t>(l.link)].name)
            << "</code></h3>\n";
        const std::string K = std::to_string(k + 1);
        if (!is_zero(l.force)) {
            w.display(sub(mi("F"), K) + mo("=") + w.row3(l.force));
            w.display(sub(mi("p"), K) + mo("=") + w.row3(l.point));
        }
        if (!is_zero(l.torque)) w.display(sub(mi("N"), K) + mo("=") + w.row3(l.torque));
    }
    out << "<p>In a virtual displacement &#x03B4;<i>q</i> the loads do the work &#x03B4;<i>W</i> = &#x2211;<sub>k</sub> "
           "(<i>F</i><sub>k</sub>&#x22C5;&#x03B4;<i>p</i><sub>k</sub> + <i>N</i><sub>k</sub>&#x22C5;&#x03B4;&#x03C6;<sub>k</sub>)"
           " = &#x2211;<sub>j</sub> <i>Q</i><sub>j</sub> &#x03B4;<i>q</i><sub>j</sub>, with "
           "<i>Q</i><sub>j</sub> = &#x2211;<sub>k</sub> (<i>F</i><sub>k</sub>&#x22C5;&#x2202;<i>p</i><sub>k</sub>/&#x2202;<i>q</i><sub>j</sub>"
           " + <i>N</i><sub>k</sub>&#x22C5;<i>J</i><sub>&#x03C9;k,j</sub>); they enter the equations as "
           "&#x03C4; = <i>M</i>q&#x308; + <i>H</i> + <i>G</i> + <i>D</i> &#x2212; <i>Q</i>:</p>\n";
    if (!d.simplified) {
        out << "<p><em>(not printed: too large)</em></p>\n";
        return;
    }
    w.vector(d.Q, [](int i) { return sub(mi("Q"), idx(i)); }, "Q");
}

void results_section(Writer& w) {
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    const int n = m.dof();
    bool damped = false;
    for (const auto& e : d.D) damped = damped || !e.is_zero();
    auto Mij = [&](int i, int j) { return sub(mi("M"), idx(i) + idx(j)); };
    auto named = [](const std::string& kernel) { return [kernel](int i) { return sub(mi(kernel), idx(i)); }; };
    const std::string tau = column(n, [&](int i) { return sub(kTau, idx(i)); });
    const std::string qdd = column(n, [&](int i) { return w.qdd(i); });
    out << "<h2>Equations of motion</h2>\n";
    w.display(tau + mo("=") + symbol_matrix(n, n, Mij) + qdd + mo("+") + column(n, named("H")) + mo("+") +
              column(n, named("G")) + (damped ? mo("+") + column(n, named("D")) : ""));
    out << "<p>with the mass matrix M (effective and coupling inertias), the centrifugal and Coriolis terms H and the "
           "gravity (and spring) terms G"
        << (damped ? ", and the damping D" : "") << ":</p>\n";
    if (!d.simplified) {
        out << "<p class=\"note\">(not printed: the expressions are too large; see --json or --cpp)</p>\n";
        return;
    }
    w.matrix(d.M, Mij, "M", true);
    w.vector(d.H, named("H"), "H");
    w.vector(d.G, named("G"), "G");
    if (damped) w.vector(d.D, named("D"), "D");

    const auto pair_of = coriolis_pairs(n);
    const int pairs = static_cast<int>(pair_of.size());
    out << "<h3>In the form of the generalized inertia, centripetal and Coriolis matrices</h3>\n<p>Collecting H by the "
           "squares of the velocities (centripetal terms) and their products (Coriolis terms):</p>\n";
    if (n <= kMaxStepsDof)
        w.display(tau + mo("=") + symbol_matrix(n, n, Mij) + qdd + mo("+") +
                  symbol_matrix(n, n, [&](int i, int j) { return sub(mi("h"), idx(i) + idx(j)); }) +
                  column(n, [&](int j) { return sup(w.qd(j), "<mn>2</mn>"); }) +
                  (pairs > 0 ? mo("+") + symbol_matrix(n, pairs, [&](int i, int p) { return sub(mi("c"), idx(i) + idx(p)); }) +
                                   column(pairs, [&](int p) { return w.qd(pair_of[p].first) + w.qd(pair_of[p].second); })
                             : "") +
                  mo("+") + column(n, [&](int i) { return sub(kGamma, idx(i)); }));
    int zeros = 0;
    std::vector<Writer::Eq> eqs;
    for (const auto& c : coefficient_equations(d, n, zeros)) {
        if (c.kind == CoefficientEquation::Gravity)
            eqs.push_back({sub(kGamma, idx(c.i)), c.value, "gamma" + idx(c.i)});
        else {
            const std::string k = c.kind == CoefficientEquation::Centripetal ? "h" : "c";
            eqs.push_back({sub(mi(k), idx(c.i) + idx(c.j)), c.value, k + idx(c.i) + idx(c.j)});
        }
    }
    out << "<p>The centripetal coefficients h<sub>ij</sub> (of the j-th velocity squared in &#x3C4;<sub>i</sub>), the "
           "Coriolis coefficients c<sub>ip</sub> (of the p-th product) and the gravity vector &#x3B3; = G are</p>\n";
    w.equations(eqs);
    if (zeros > 0) out << "<p>and the other " << zeros << " coefficients are zero.</p>\n";
}

void linearize_section(Writer& w, const Linearization& lin) {
    const int n = w.model_.dof();
    auto& out = w.out;
    // M_{0,11}, K_{11}.
    auto entry = [](const std::string& kernel, const std::string& prefix) {
        return [kernel, prefix](int i, int j) { return sub(mi(kernel), prefix + idx(i) + idx(j)); };
    };
    out << "<h2>Small oscillations</h2>\n<p>About the equilibrium ";
    for (int i = 0; i < n; ++i) out << (i ? ", " : "") << math(w.q(i) + mo("=") + w.mn_.expression(lin.point[i].second));
    out << " (where G(q<sub>0</sub>) = 0), with q = q<sub>0</sub> + &#x3B4;q, the equations of motion become to first "
           "order M<sub>0</sub> &#x3B4;q&#x308; + D<sub>0</sub> &#x3B4;q&#x307; + K &#x3B4;q = 0 with M<sub>0</sub> = "
           "M(q<sub>0</sub>), K = &#x2202;G/&#x2202;q and D<sub>0</sub> = &#x2202;D/&#x2202;q&#x307; there:</p>\n";
    w.matrix(lin.M0, entry("M", "0,"), "M0-", true);
    w.matrix(lin.K, entry("K", ""), "K", false);
    w.matrix(lin.D0, entry("D", "0,"), "D0-", false);
    if (lin.coulomb_left_out) out << "<p>(Coulomb friction has no derivative at zero velocity and is left out of D<sub>0</sub>.)</p>\n";
    if (!lin.exact) out << "<p>(M<sub>0</sub> and K at the parameters' default values.)</p>\n";
    out << "<p>The natural frequencies are the roots of det(K &#x2212; &#x3C9;<sup>2</sup> M<sub>0</sub>) = 0";
    if (lin.exact && lin.infinite > 0)
        out << "; M<sub>0</sub> is singular, so " << lin.infinite << " of the " << n << " frequencies "
            << (lin.infinite == 1 ? "is" : "are") << " infinite";
    out << ".</p>\n";
    if (lin.exact && lin.symbolic)
        for (size_t k = 0; k < lin.omega2.size(); ++k)
            w.display(sup(sub(kOmega, std::to_string(k + 1)), "<mn>2</mn>") + mo("=") + mrow(w.mn_.expression(lin.omega2[k])));
    if (!lin.omega2_numeric.empty()) {
        out << "<p>At the parameters' default values:</p>\n<div class=\"wide\"><table>\n<tr><th></th><th>&#x3C9;<sup>2"
               "</sup> (1/s<sup>2</sup>)</th><th>&#x3C9; (rad/s)</th><th>f (Hz)</th></tr>\n";
        for (size_t k = 0; k < lin.omega2_numeric.size(); ++k) {
            const double w2 = lin.omega2_numeric[k];
            out << "<tr><td>" << k + 1 << "</td><td>";
            if (std::isinf(w2)) out << "&#x221E;</td><td>&#x221E;</td><td>&#x221E;";
            else if (w2 < 0) out << number_text(w2) << "</td><td colspan=\"2\">unstable";
            else out << number_text(w2) << "</td><td>" << number_text(std::sqrt(w2)) << "</td><td>" << number_text(std::sqrt(w2) / (2 * M_PI));
            out << "</td></tr>\n";
        }
        out << "</table></div>\n";
    }
    for (const auto& mode : lin.exact_modes)
        w.display(sub("<mi>&#x3B6;</mi>", idx(mode.coordinate)) + mo("=") + mrow(w.mn_.terms(mode.zeta)));
    out << "<h3>State space</h3>\n";
    if (lin.A.empty()) {
        out << "<p>M<sub>0</sub> is singular: the linearized model has no state-space form.</p>\n";
        return;
    }
    out << "<p>With the state x = (&#x3B4;q, &#x3B4;q&#x307;) and the joint torques &#x3C4; as the input, x&#x307; = A x "
           "+ B &#x3C4;, where the upper half of A is [0 I], of B zero, and the lower halves are:</p>\n";
    const ExMatrix A_low(lin.A.begin() + n, lin.A.end()), B_low(lin.B.begin() + n, lin.B.end());
    w.matrix(A_low, [&](int i, int j) { return sub(mi("A"), idx(n + i) + "," + idx(j)); }, "", false);
    w.matrix(B_low, [&](int i, int j) { return sub(mi("B"), idx(n + i) + "," + idx(j)); }, "", false);
    if (!lin.eigenvalues.empty()) {
        out << "<p>At the parameters' default values the eigenvalues of A are ";
        for (size_t k = 0; k < lin.eigenvalues.size(); ++k) {
            const auto l = lin.eigenvalues[k];
            out << (k ? ", " : "") << number_text(l.real() == 0 ? 0.0 : l.real());
            if (l.imag() != 0) out << (l.imag() < 0 ? " &#x2212; " : " + ") << number_text(std::abs(l.imag())) << "i";
        }
        out << ".</p>\n";
    }
}

// The adaptive-control form of the regressor (dynamics/adaptive_regressor.hpp).
void adaptive_regressor_section(Writer& w, bool damped) {
    auto& out = w.out;
    const std::string q = mi("q"), qd = dotted(mi("q")), qdd = "<mover accent=\"true\">" + mi("q") + "<mo>&#xA8;</mo></mover>";
    const std::string qd_r = sub(qd, "r"), qdd_r = sub(qdd, "r"), pi = "<mi>&#x3C0;</mi>", Gamma = "<mi>&#x393;</mi>";
    auto of = [](const std::string& f, const std::string& args) { return f + "<mrow><mo>(</mo>" + args + "<mo>)</mo></mrow>"; };
    out << "<h3>Adaptive-control form</h3>\n";
    out << "<p>For Slotine and Li's adaptive controller, with reference velocities " << math(qd_r)
        << " and accelerations " << math(qdd_r) << " (e.g. "
        << math(qd_r + mo("=") + sub(qd, "d") + mo("&#x2212;") + "<mi>&#x39B;</mi>" + mo("(") + q + mo("&#x2212;") +
                sub(q, "d") + mo(")"))
        << "), the same parameters enter linearly in</p>\n";
    w.display(of(sub(mi("Y"), "r"), q + mo(",") + qd + mo(",") + qd_r + mo(",") + qdd_r) + pi + mo("=") +
              sub(mi("Y"), "r,b") + sub(pi, "b") + mo("=") + of(mi("M"), q) + qdd_r + mo("+") +
              of(mi("C"), q + mo(",") + qd) + qd_r + mo("+") + of(mi("G"), q) +
              (damped ? mo("+") + of(mi("D"), qd) : ""));
    out << "<p>with C of the Christoffel symbols of M,</p>\n";
    // Indices of single letters, each in italics: C_ij, Γ_ijk.
    auto indexed = [](const std::string& base, const std::string& letters) {
        std::string s;
        for (char c : letters) s += mi(std::string(1, c));
        return "<msub>" + base + mrow(s) + "</msub>";
    };
    auto dM = [&](const std::string& ij, const std::string& k) {
        return partial(indexed(mi("M"), ij), indexed(q, k));
    };
    w.display(indexed(mi("C"), "ij") + mo("=") + "<munder><mo>&#x2211;</mo><mi>k</mi></munder>" +
              indexed(Gamma, "ijk") + indexed(qd, "k") + mo(",") + "<mspace width=\"1em\"/>" +
              indexed(Gamma, "ijk") + mo("=") +
              "<mfrac><mn>1</mn><mn>2</mn></mfrac>" + mo("(") + dM("ij", "k") + mo("+") + dM("ik", "j") +
              mo("&#x2212;") + dM("jk", "i") + mo(")"));
    out << "<p>so that " << math(dotted(mi("M")) + mo("&#x2212;") + "<mn>2</mn>" + mi("C")) << " is skew-symmetric"
        << (damped ? "; the friction D acts on the measured " + math(qd) : "") << ". "
        << math(sub(mi("Y"), "r")) << " has the columns of Y and equals it at " << math(qd_r + mo("=") + qd) << ", "
        << math(qdd_r + mo("=") + qdd)
        << ". It comes from the same recursion run with two angular velocities, " << math(kOmega) << " from "
        << math(qd) << " and " << math(sub(kOmega, "r")) << " from " << math(qd_r) << ", each product "
        << math(mi("x") + mi("y")) << " of two velocity terms replaced by "
        << math("<mfrac><mn>1</mn><mn>2</mn></mfrac>" + mo("(") + mi("x") + sub(mi("y"), "r") + mo("+") +
                sub(mi("x"), "r") + mi("y") + mo(")"))
        << ".</p>\n";
}

// The standard and the base inertial parameters (docs/identification.md); each base
// parameter's box has the id pib1, pib2, ...
void regressor_section(Writer& w, const RegressorDocument& r) {
    auto& out = w.out;
    const std::string pi = "<mi>&#x3C0;</mi>";
    out << "<h2>Inertial parameters</h2>\n";
    out << "<p>The equations of motion are linear in the " << r.standard_parameters << " standard parameters "
        << math(pi)
        << ": per link k its mass m<sub>k</sub>, first moments m<sub>k</sub> c<sub>k</sub> and the inertia tensor "
           "I<sub>k</sub> about the link frame's origin (tensor elements, link axes), then the joints' rotor "
           "inertias, friction coefficients and spring constants: "
        << math(kTau + mo("=") + mi("Y") + mo("(") + mi("q") + mo(",") + dotted(mi("q")) + mo(",") +
                "<mover accent=\"true\">" + mi("q") + "<mo>&#xA8;</mo></mover>" + mo(")") + pi)
        << ", with Y from the Newton&#x2013;Euler recursion in its linear form. Only " << r.base.size()
        << " combinations of them are identifiable from joint torques, the base parameters of "
        << math(kTau + mo("=") + sub(mi("Y"), "b") + sub(pi, "b")) << ":</p>\n";
    for (size_t k = 0; k < r.base.size(); ++k) {
        std::string rhs;
        for (const ParameterTerm& t : r.base[k]) {
            const ex& c = t.coefficient;
            const std::string name = mathml_identifier(t.name);
            // A sign of its own unless the coefficient is a sum, as the LaTeX document writes it.
            const std::string minus = "<mo>&#x2212;</mo>";
            bool negative = c.is_equal(-1);
            std::string term = name;
            if (GiNaC::is_a<GiNaC::add>(c)) {
                term = "<mrow><mo>(</mo><mrow>" + w.mn_.terms(c) + "</mrow><mo>)</mo></mrow><mo>&#x2062;</mo>" + name;
            } else if (!c.is_equal(1) && !negative) {
                std::string coefficient = w.mn_.terms(c);
                negative = coefficient.rfind(minus, 0) == 0;
                if (negative) coefficient = coefficient.substr(minus.size());
                term = coefficient + "<mo>&#x2062;</mo>" + name;
            }
            rhs += (negative ? minus : rhs.empty() ? "" : mo("+")) + term;
        }
        w.display(sub(pi, "b," + std::to_string(k + 1)) + mo("=") + mrow(rhs), "pib" + std::to_string(k + 1));
    }
    if (!r.assumptions.empty()) {
        out << "<p>These hold where ";
        for (size_t k = 0; k < r.assumptions.size(); ++k)
            out << (k ? ", " : "") << math(mrow(w.mn_.terms(r.assumptions[k])) + mo("&#x2260;") + "<mn>0</mn>");
        out << ".</p>\n";
    }
    if (r.adaptive) adaptive_regressor_section(w, r.damped);
}

}  // namespace

std::string emit_html(const Model& model, const Dynamics& d, const DocumentPlan& plan, const Linearization* lin) {
    Writer w(model, d);
    print_sections(w, model, d, plan, lin);
    std::string body = w.out.str();
    if (w.legend_at) body.insert(static_cast<size_t>(*w.legend_at), w.legend());
    return fill_template(html_document_template(),
                         {{"version", EOMGEN_VERSION},
                          {"name", xml_escape(model.name)},
                          {"title", xml_escape(model.title.empty() ? model.name : model.title)},
                          {"subtitle", std::string("Generated by eomgen " EOMGEN_VERSION " (") +
                                           (d.method == Method::Lagrange ? "Lagrange&#x2013;Euler" : "Newton&#x2013;Euler") + ")"},
                          {"body", body}});
}

}  // namespace eomgen
