// Reading and validating the model file (docs/model-file.md).
//
// Every check reports the YAML node it concerns (`FILE:LINE:COL: error: ...`);
// nothing is written by the callers until the whole model has been accepted.
// What is accepted with a warning (an inconsistent inertia that the model or the
// caller allows, a decimal angle just off a multiple of pi/2) goes to
// Model::warnings, located the same way, for the commands to print.
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "model/joint_coupling.hpp"
#include "model/input_file.hpp"
#include "model/text_encoding.hpp"
#include "model/cpp_names.hpp"
#include "model/expression.hpp"
#include "model/geometry.hpp"
#include "model/latex_whitelist.hpp"
#include "model/model.hpp"
#include "model/physical_checks.hpp"
#include "model/right_angles.hpp"
#include "model/yaml_limits.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    // yaml-cpp marks an empty value (`mass:` with nothing after it) at the next token,
    // often on a later line; such values are reported at their key instead.
    void index_empty_values(const YAML::Node& node) {
        if (node.IsMap()) {
            for (auto it = node.begin(); it != node.end(); ++it) {
                if (it->second.IsNull())
                    empty_values_.emplace_back(it->second, it->first.Mark());
                else
                    index_empty_values(it->second);
            }
        } else if (node.IsSequence()) {
            for (const auto& item : node) index_empty_values(item);
        }
    }

    SourceLocation at(const YAML::Node& node) const {
        if (node.IsDefined() && node.IsNull())
            for (const auto& [value, key_mark] : empty_values_)
                if (value.is(node)) return SourceLocation{file_, key_mark.line + 1, key_mark.column + 1};
        const YAML::Mark m = node.Mark();
        if (m.is_null()) return SourceLocation{file_, 0, 0};
        return SourceLocation{file_, m.line + 1, m.column + 1};
    }

    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
        throw ModelError(at(node), message);
    }

    void allow_keys(const YAML::Node& map, const std::set<std::string>& keys, const std::string& what) const {
        std::set<std::string> seen;
        for (auto it = map.begin(); it != map.end(); ++it) {
            const std::string key = it->first.Scalar();
            if (keys.count(key) && !seen.insert(key).second)
                fail(it->first, "duplicate key '" + key + "' in " + what);
            if (!keys.count(key)) {
                std::string list;
                for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
                fail(it->first, "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
            }
        }
    }

    void require_map(const YAML::Node& node, const std::string& what) const {
        if (!node.IsMap()) fail(node, what + " must be a mapping");
    }

    std::string scalar(const YAML::Node& node, const std::string& what) const {
        if (!node.IsScalar()) fail(node, what + " must be a scalar");
        return node.Scalar();
    }

    // Free text (a title, a doc string): valid UTF-8 without control characters, as
    // the JSON, C++ and LaTeX outputs need.
    std::string text(const YAML::Node& node, const std::string& what) const {
        const std::string s = scalar(node, what);
        if (const std::optional<TextProblem> problem = text_problem(s)) fail(node, what + " " + problem->what);
        return s;
    }

    std::string identifier(const YAML::Node& node, const std::string& what) const {
        const std::string s = scalar(node, what);
        if (!is_identifier(s)) fail(node, what + " '" + s + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
        return s;
    }

    // An identifier that the generated C++ can use as a name (model/cpp_names.hpp).
    std::string cpp_name(const YAML::Node& node, const std::string& what) const {
        const std::string s = identifier(node, what);
        if (const std::string problem = cpp_name_problem(s); !problem.empty())
            fail(node, what + " '" + s + "' " + problem + ": the generated C++ cannot use it; choose another name");
        return s;
    }

    ex expression(const YAML::Node& node, const GiNaC::symtab& table, const std::string& what) const {
        if (!node.IsScalar()) fail(node, what + " must be a number or an expression");
        std::string s = node.Scalar();
        std::string lower;
        for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        static const std::set<std::string> non_finite{".inf", "+.inf", "-.inf", ".nan", "inf", "-inf",
                                                      "+inf", "nan", "infinity", "-infinity"};
        if (non_finite.count(lower)) fail(node, what + " is not a finite number ('" + s + "')");
        ex e = parse_expression(s, table, at(node));
        // A literal that overflows a double is not finite either.
        if (GiNaC::is_a<GiNaC::numeric>(e)) {
            const double d = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double();
            if (!std::isfinite(d)) fail(node, what + " is not a finite number ('" + s + "')");
        }
        if (defaults_) check_at_defaults(node, e, what);
        return e;
    }

    /// From now on, every expression read is evaluated at these parameter values
    /// (where it has no other symbols) and must give a finite real number.
    void evaluate_at(const GiNaC::exmap& defaults) { defaults_ = defaults; }

    // A YAML boolean (true/false, also True, TRUE, False, FALSE).
    bool boolean(const YAML::Node& node, const std::string& what) const {
        static const std::set<std::string> yes{"true", "True", "TRUE"}, no{"false", "False", "FALSE"};
        if (node.IsScalar() && yes.count(node.Scalar())) return true;
        if (node.IsScalar() && no.count(node.Scalar())) return false;
        fail(node, what + " must be true or false" + (node.IsScalar() ? ", not '" + node.Scalar() + "'" : std::string()));
    }

    Vec3 vector3(const YAML::Node& node, const GiNaC::symtab& table, const std::string& what) const {
        if (!node.IsSequence() || node.size() != 3) fail(node, what + " must be a list of 3 values");
        return Vec3{expression(node[0], table, what), expression(node[1], table, what),
                    expression(node[2], table, what)};
    }

    const std::string& file() const { return file_; }

private:
    // 1/(a-1) at a = 1, tan(a) at a = pi/2, sqrt(a) at a = -1, exp(a) at a = 10^6: the
    // model is refused here, at the value's line, rather than by GiNaC later on.
    void check_at_defaults(const YAML::Node& node, const ex& e, const std::string& what) const {
        const std::string s = node.Scalar();
        check_powers_at(e, *defaults_, at(node), s);
        ex v;
        try {
            v = GiNaC::evalf(e.subs(*defaults_));
        } catch (const std::exception& error) {
            const std::string why = error.what();
            fail(node, what + " '" + s + "' cannot be evaluated at the parameters' values (" +
                           (why.find("division by zero") != std::string::npos ? "division by zero"
                            : why.find("pole") != std::string::npos           ? "a pole of a function"
                                                                              : why) +
                           ")");
        }
        if (!GiNaC::is_a<GiNaC::numeric>(v)) return;  // depends on the coordinates (a spring's rest)
        const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(v);
        if (!n.is_real()) fail(node, what + " '" + s + "' is not a real number at the parameters' values");
        if (!std::isfinite(n.to_double())) fail(node, what + " '" + s + "' is not finite at the parameters' values");
    }

    std::string file_;
    std::vector<std::pair<YAML::Node, YAML::Mark>> empty_values_;
    std::optional<GiNaC::exmap> defaults_;
};

bool reserved_name(const std::string& s) {
    auto ends_with = [&](const std::string& suffix) {
        return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    return s == "t" || s == "pi" || s == "Pi" || s == "I" || ends_with("_dot") || ends_with("_ddot");
}

std::optional<double> at_defaults(const ex& e, const GiNaC::exmap& defaults) {
    return value_at_defaults(e, defaults);
}

// A joint's `rotor: {inertia, gear_ratio}` and `friction: {viscous, coulomb, model,
// smoothing}` (docs/model-file.md); values checked at the parameters' defaults.
void read_actuator(const Reader& r, const YAML::Node& jn, const GiNaC::symtab& table,
                   const GiNaC::exmap& defaults, Joint& joint) {
    auto non_negative = [&](const YAML::Node& node, const ex& e, const std::string& what) {
        if (auto v = at_defaults(e, defaults); v && *v < 0)
            r.fail(node, "negative " + what + " (" + std::to_string(*v) + ")");
    };
    if (joint.type == JointType::Fixed && (jn["rotor"] || jn["friction"]))
        r.fail(jn["rotor"] ? jn["rotor"] : jn["friction"], "a fixed joint cannot have a rotor or friction");
    if (jn["rotor"]) {
        const YAML::Node rn = jn["rotor"];
        r.require_map(rn, "rotor");
        r.allow_keys(rn, {"inertia", "gear_ratio"}, "a rotor");
        if (!rn["inertia"]) r.fail(rn, "rotor has no 'inertia'");
        Rotor rotor;
        rotor.inertia = r.expression(rn["inertia"], table, "rotor inertia");
        non_negative(rn["inertia"], rotor.inertia, "rotor inertia");
        rotor.gear_ratio = rn["gear_ratio"] ? r.expression(rn["gear_ratio"], table, "gear ratio") : ex(1);
        if (auto v = at_defaults(rotor.gear_ratio, defaults); v && *v == 0)
            r.fail(rn["gear_ratio"], "the gear ratio is zero");
        joint.rotor = rotor;
    }
    if (jn["friction"]) {
        const YAML::Node fn = jn["friction"];
        r.require_map(fn, "friction");
        r.allow_keys(fn, {"viscous", "coulomb", "model", "smoothing"}, "friction");
        Friction f;
        if (fn["viscous"]) {
            f.viscous = r.expression(fn["viscous"], table, "viscous friction");
            non_negative(fn["viscous"], f.viscous, "viscous friction");
        }
        if (fn["coulomb"]) {
            f.coulomb = r.expression(fn["coulomb"], table, "Coulomb friction");
            non_negative(fn["coulomb"], f.coulomb, "Coulomb friction");
        }
        if (fn["model"]) {
            const std::string model = r.scalar(fn["model"], "friction model");
            if (model == "smooth")
                f.model = CoulombModel::Smooth;
            else if (model == "sign")
                f.model = CoulombModel::Sign;
            else
                r.fail(fn["model"], "unknown friction model '" + model + "' (expected smooth or sign)");
        }
        if (fn["smoothing"]) {
            if (f.model == CoulombModel::Sign) r.fail(fn["smoothing"], "'smoothing' applies to the smooth model only");
            f.smoothing = r.expression(fn["smoothing"], table, "friction smoothing");
            if (auto v = at_defaults(f.smoothing, defaults); v && !(*v > 0))
                r.fail(fn["smoothing"], "the friction smoothing must be positive");
        }
        joint.friction = f;
    }
}

struct LinkDraft {
    YAML::Node node;
    std::string parent_name;
    YAML::Node parent_node;
    bool parent_given = false;
};

}  // namespace

ModelError::ModelError(SourceLocation where, const std::string& message)
    : std::runtime_error(located_message(where, "error", message)),
      where_(std::move(where)),
      message_(message) {}

namespace {

// The model file, one section at a time (docs/model-file.md): the header keys, the
// parameters, the links (their names and coordinates first, so that any expression
// may use them; then each link's parent, joint, placement and inertia), the extra
// frames, gravity, the loads; then the checks that need the whole model.
class ModelFileParser {
public:
    ModelFileParser(const std::string& text, const std::string& filename, const ModelOptions& options)
        : r(filename), options(options) {
        m.source = filename;
        load(text, filename);
    }

    Model run() {
        read_header();
        read_parameters();
        r.evaluate_at(m.default_values());
        read_link_names();
        index_links();
        for (size_t i = 0; i < links.size(); ++i) {
            const YAML::Node ln = links[i];
            Link& link = m.links[i];
            read_parent(ln, link, i);
            read_joint(ln, link);
            read_placement(ln, link);
            read_inertial(ln, link);
        }
        read_frames();
        read_gravity();
        read_loads();
        warn_unused_parameters();
        check_physics();
        finish();
        return std::move(m);
    }

private:
    // The YAML document, within the limits of yaml_limits.hpp.
    void load(const std::string& text, const std::string& filename) {
        try {
            // Cycles and alias bombs are refused on the parser's events, before any walk.
            check_yaml_limits(text, filename);
            root = YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            throw ModelError(SourceLocation{filename, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
        }
        if (!root || root.IsNull()) throw ModelError(SourceLocation{filename, 1, 1}, "the model file is empty");
        r.require_map(root, "the model");
        r.allow_keys(root, {"name", "title", "gravity", "parameters", "links", "frames", "loads", "allow_inconsistent_inertia"},
                     "the model");
        r.index_empty_values(root);
    }

    // name, title, allow_inconsistent_inertia (the model's own permission, or the
    // caller's: --allow-inconsistent-inertia).
    void read_header() {
        if (!root["name"]) throw ModelError(r.at(root), "missing key 'name'");
        m.name = r.cpp_name(root["name"], "the model name");
        if (root["title"]) {
            m.title = r.text(root["title"], "title");
            m.title_where = r.at(root["title"]);
        }
        allow_inconsistent_inertia = options.allow_inconsistent_inertia;
        if (root["allow_inconsistent_inertia"] &&
            r.boolean(root["allow_inconsistent_inertia"], "allow_inconsistent_inertia"))
            allow_inconsistent_inertia = true;
    }

    // A placement angle written as a decimal just off a multiple of pi/2 is kept, with a warning.
    void check_angle(const YAML::Node& node, const ex& angle) {
        if (auto w = near_right_angle(angle, node.Scalar())) m.warnings.push_back(ModelWarning{r.at(node), *w});
    }

    // `origin: {xyz, rpy}` (a link's or a frame's placement).
    Transform read_origin(const YAML::Node& on, const GiNaC::symtab& symbols) {
        r.require_map(on, "origin");
        r.allow_keys(on, {"xyz", "rpy"}, "origin");
        Vec3 xyz{0, 0, 0}, rpy{0, 0, 0};
        if (on["xyz"]) xyz = r.vector3(on["xyz"], symbols, "origin xyz");
        if (on["rpy"]) {
            rpy = r.vector3(on["rpy"], symbols, "origin rpy");
            for (size_t k = 0; k < 3; ++k) check_angle(on["rpy"][k], rpy[k]);
        }
        return Transform{rot_rpy(rpy), xyz};
    }

    void read_parameters() {
        // Parameters.
        if (root["parameters"] && !root["parameters"].IsNull()) {
            const YAML::Node params = root["parameters"];
            r.require_map(params, "parameters");
            // Values are numbers; the names are known only so that a value using another
            // parameter is reported as "must be a number" rather than as an unknown name.
            GiNaC::symtab names_only;
            for (auto it = params.begin(); it != params.end(); ++it)
                if (it->first.IsScalar() && is_identifier(it->first.Scalar()))
                    names_only[it->first.Scalar()] = GiNaC::symbol(it->first.Scalar());
            for (auto it = params.begin(); it != params.end(); ++it) {
                const std::string name = r.cpp_name(it->first, "parameter name");
                if (reserved_name(name)) r.fail(it->first, "parameter name '" + name + "' is reserved");
                if (table.count(name)) r.fail(it->first, "duplicate parameter '" + name + "'");
                Parameter p;
                p.name = name;
                p.symbol = GiNaC::symbol(name);
                // (A yaml-cpp Node is not re-seated by `=`: that would overwrite the document.)
                const YAML::Node entry = it->second;
                if (entry.IsMap()) {
                    r.allow_keys(entry, {"value", "latex", "doc"}, "parameter '" + name + "'");
                    if (entry["latex"]) {
                        p.latex = r.scalar(entry["latex"], "latex");
                        if (const std::string problem = latex_name_problem(p.latex); !problem.empty())
                            r.fail(entry["latex"], "the latex name '" + p.latex + "' of parameter '" + name + "' " + problem);
                    }
                    if (entry["doc"]) {
                        p.doc = r.text(entry["doc"], "doc");
                        p.doc_where = r.at(entry["doc"]);
                    }
                }
                const YAML::Node value = entry.IsMap() ? entry["value"] : entry;
                if (value && !value.IsNull()) {
                    const ex e = r.expression(value, names_only, "the value of parameter '" + name + "'");
                    p.value = numeric_value(e, r.at(value), "the value of parameter '" + name + "'");
                    p.exact_value = e;
                }
                table[name] = p.symbol;
                parameter_nodes[name] = it->first;
                m.parameters.push_back(std::move(p));
            }
        }
    }

    void read_link_names() {
        // Links: first names and coordinates (so that any expression may use them), then the rest.
        if (!root["links"]) throw ModelError(r.at(root), "missing key 'links'");
        links = root["links"];
        if (!links.IsSequence() || links.size() == 0) r.fail(links, "links must be a non-empty list");
        for (size_t i = 0; i < links.size(); ++i) {
            const YAML::Node ln = links[i];
            r.require_map(ln, "a link");
            r.allow_keys(ln, {"name", "parent", "joint", "origin", "dh", "mdh", "mass", "com", "inertia"}, "a link");
            Link link;
            link.where = r.at(ln);
            if (!ln["name"]) r.fail(ln, "link " + std::to_string(i + 1) + " has no 'name'");
            link.name = r.identifier(ln["name"], "link name");
            if (!link_names.insert(link.name).second) r.fail(ln["name"], "duplicate link name '" + link.name + "'");
            if (!ln["joint"]) r.fail(ln, "link '" + link.name + "' has no 'joint'");
            const YAML::Node jn = ln["joint"];
            r.require_map(jn, "joint");
            r.allow_keys(jn, {"name", "type", "axis", "spring", "damping", "rotor", "friction", "actuated", "mimic"}, "a joint");
            std::string type = "revolute";
            if (jn["type"]) type = r.scalar(jn["type"], "joint type");
            if (type == "revolute" || type == "continuous")
                link.joint.type = JointType::Revolute;
            else if (type == "prismatic")
                link.joint.type = JointType::Prismatic;
            else if (type == "fixed")
                link.joint.type = JointType::Fixed;
            else
                r.fail(jn["type"], "unknown joint type '" + type + "' (expected revolute, prismatic or fixed)");
            if (link.joint.type != JointType::Fixed) {
                if (!jn["name"]) r.fail(jn, "joint of link '" + link.name + "' has no 'name' (the coordinate's name)");
                const std::string q = r.cpp_name(jn["name"], "coordinate name");
                if (reserved_name(q)) r.fail(jn["name"], "coordinate name '" + q + "' is reserved");
                if (table.count(q)) {
                    if (coordinate_names.count(q)) r.fail(jn["name"], "duplicate coordinate name '" + q + "'");
                    r.fail(jn["name"], "coordinate name '" + q + "' is already a parameter");
                }
                link.joint.name = q;
                link.joint.q = GiNaC::symbol(q);
                link.joint.qd = GiNaC::symbol(q + "_dot");
                link.joint.qdd = GiNaC::symbol(q + "_ddot");
                table[q] = link.joint.q;
                table[q + "_dot"] = link.joint.qd;
                table[q + "_ddot"] = link.joint.qdd;
                coordinate_names.insert(q);
            } else if (jn["name"]) {
                link.joint.name = r.identifier(jn["name"], "joint name");
            } else if (jn["spring"] || jn["damping"]) {
                r.fail(jn, "a fixed joint cannot have a spring or damping");
            } else if (jn["rotor"] || jn["friction"]) {
                r.fail(jn, "a fixed joint cannot have a rotor or friction");
            }
            if (jn["actuated"]) {
                if (link.joint.type == JointType::Fixed)
                    r.fail(jn["actuated"], "a fixed joint has no actuator ('actuated' is for moving joints)");
                link.joint.actuated = r.boolean(jn["actuated"], "actuated");
            }
            if (const YAML::Node mn = jn["mimic"]) {
                // Resolved with the whole model (model/joint_coupling.hpp).
                if (link.joint.type == JointType::Fixed)
                    r.fail(mn, "a fixed joint does not move: it cannot mimic another ('mimic' is for moving joints)");
                r.require_map(mn, "mimic");
                r.allow_keys(mn, {"joint", "multiplier", "offset"}, "a mimic");
                if (!mn["joint"]) r.fail(mn, "mimic has no 'joint' (the name of the joint it follows)");
                Coupling c;
                c.leader = r.scalar(mn["joint"], "mimic joint");
                c.where = r.at(mn["joint"]);
                if (mn["multiplier"]) c.multiplier = r.expression(mn["multiplier"], {}, "mimic multiplier");
                if (mn["offset"]) c.offset = r.expression(mn["offset"], {}, "mimic offset");
                link.joint.mimic = c;
            }
            m.links.push_back(std::move(link));
        }
    }

    void index_links() {
        // Coordinates may appear in spring rest values only as constants; geometry and inertia
        // must not depend on them, so those use the parameter table alone.
        for (const auto& p : m.parameters) parameter_table[p.name] = p.symbol;

        for (size_t i = 0; i < m.links.size(); ++i) link_index[m.links[i].name] = static_cast<int>(i);
    }

    void read_parent(const YAML::Node& ln, Link& link, size_t i) {
        // Parent.
        if (ln["parent"]) {
            const std::string parent = r.scalar(ln["parent"], "parent");
            if (parent == "base") {
                link.parent = -1;
            } else {
                auto it = link_index.find(parent);
                if (it == link_index.end()) r.fail(ln["parent"], "parent '" + parent + "' does not exist");
                if (it->second == static_cast<int>(i)) r.fail(ln["parent"], "link '" + link.name + "' is its own parent (a cycle)");
                if (it->second > static_cast<int>(i))
                    r.fail(ln["parent"], "parent '" + parent + "' of link '" + link.name +
                                             "' comes later in the file (a cycle, or links out of order: list parents first)");
                link.parent = it->second;
            }
        } else {
            link.parent = static_cast<int>(i) - 1;
        }
    }

    void read_joint(const YAML::Node& ln, Link& link) {
        // Joint axis, spring, damping.
        const YAML::Node jn = ln["joint"];
        const int placements = (ln["origin"] ? 1 : 0) + (ln["dh"] ? 1 : 0) + (ln["mdh"] ? 1 : 0);
        if (placements > 1) r.fail(ln, "link '" + link.name + "' gives more than one of origin, dh, mdh");
        const bool denavit = ln["dh"] || ln["mdh"];
        Vec3 axis{0, 0, 1};
        if (jn["axis"]) {
            if (denavit) r.fail(jn["axis"], "a joint placed by dh/mdh moves along z: 'axis' is not given");
            const YAML::Node an = jn["axis"];
            axis = r.vector3(an, parameter_table, "axis");
            double norm2 = 0;
            for (int k = 0; k < 3; ++k) {
                const double v = numeric_value(axis[k], r.at(an[k]), "an axis component");
                norm2 += v * v;
            }
            if (!(norm2 > 1e-24)) r.fail(an, "the joint axis is zero");
            ex n2 = 0;
            for (int k = 0; k < 3; ++k) n2 += axis[k] * axis[k];
            if (!n2.is_equal(1)) {
                // Exact for simple norms (sqrt(2), 3/5), floating point otherwise.
                ex inv = 1 / GiNaC::sqrt(n2);
                const bool small_integer = GiNaC::is_a<GiNaC::numeric>(n2) &&
                                           GiNaC::ex_to<GiNaC::numeric>(n2).is_integer() &&
                                           GiNaC::ex_to<GiNaC::numeric>(n2) <= 100;
                if (!GiNaC::is_a<GiNaC::numeric>(GiNaC::sqrt(n2)) && !small_integer) inv = to_working_precision(inv);
                for (int k = 0; k < 3; ++k) axis[k] = axis[k] * inv;
            }
        }
        link.joint.axis = axis;
        if (jn["spring"]) {
            if (link.joint.type == JointType::Fixed) r.fail(jn["spring"], "a fixed joint cannot have a spring");
            const YAML::Node sn = jn["spring"];
            if (sn.IsScalar()) {
                link.joint.spring_stiffness = r.expression(sn, parameter_table, "spring stiffness");
            } else {
                r.require_map(sn, "spring");
                r.allow_keys(sn, {"stiffness", "rest"}, "a spring");
                if (!sn["stiffness"]) r.fail(sn, "spring has no 'stiffness'");
                link.joint.spring_stiffness = r.expression(sn["stiffness"], parameter_table, "spring stiffness");
                if (sn["rest"]) link.joint.spring_rest = r.expression(sn["rest"], parameter_table, "spring rest");
            }
        }
        if (jn["damping"]) {
            if (link.joint.type == JointType::Fixed) r.fail(jn["damping"], "a fixed joint cannot have damping");
            link.joint.damping = r.expression(jn["damping"], parameter_table, "damping");
        }

        read_actuator(r, jn, parameter_table, m.default_values(), link.joint);
    }

    void read_placement(const YAML::Node& ln, Link& link) {
        // Placement.
        const bool prismatic = link.joint.type == JointType::Prismatic;
        const bool denavit = ln["dh"] || ln["mdh"];
        if (ln["origin"]) {
            link.placement = PlacementKind::Origin;
            link.pre = read_origin(ln["origin"], parameter_table);
            link.post = Transform::identity();
        } else if (denavit) {
            const bool modified = static_cast<bool>(ln["mdh"]);
            const YAML::Node dn = modified ? ln["mdh"] : ln["dh"];
            const std::string what = modified ? "mdh" : "dh";
            r.require_map(dn, what);
            r.allow_keys(dn, {"a", "alpha", "d", "theta"}, what);
            auto get = [&](const char* key) -> ex {
                return dn[key] ? r.expression(dn[key], parameter_table, what + " " + key) : ex(0);
            };
            const ex a = get("a"), alpha = get("alpha"), d = get("d"), theta = get("theta");
            if (dn["alpha"]) check_angle(dn["alpha"], alpha);
            if (dn["theta"]) check_angle(dn["theta"], theta);
            const Vec3 ez{0, 0, d};
            const Vec3 ex_{a, 0, 0};
            link.placement = modified ? PlacementKind::MDH : PlacementKind::DH;
            if (!modified) {
                // X = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)   (prismatic: Tz(d + q))
                link.pre = prismatic ? compose(rotation(rot_z(theta)), translation(ez)) : rotation(rot_z(theta));
                const Transform tail = compose(translation(ex_), rotation(rot_x(alpha)));
                link.post = prismatic ? tail : compose(translation(ez), tail);
            } else {
                // X = Rx(alpha) Tx(a) Rz(theta + q) Tz(d)   (prismatic: Tz(d + q))
                const Transform head = compose(compose(rotation(rot_x(alpha)), translation(ex_)), rotation(rot_z(theta)));
                link.pre = prismatic ? compose(head, translation(ez)) : head;
                link.post = prismatic ? Transform::identity() : translation(ez);
            }
        } else {
            link.placement = PlacementKind::Origin;
            link.pre = Transform::identity();
            link.post = Transform::identity();
        }
    }

    void read_inertial(const YAML::Node& ln, Link& link) {
        // Inertial properties.
        if (ln["mass"]) link.mass = r.expression(ln["mass"], parameter_table, "mass");
        if (ln["com"]) link.com = r.vector3(ln["com"], parameter_table, "com");
        link.inertia = mat3_zero();
        if (ln["inertia"]) {
            const YAML::Node in = ln["inertia"];
            r.require_map(in, "inertia");
            r.allow_keys(in, {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}, "inertia");
            auto get = [&](const char* key) -> ex {
                return in[key] ? r.expression(in[key], parameter_table, std::string("inertia ") + key) : ex(0);
            };
            const ex ixx = get("ixx"), iyy = get("iyy"), izz = get("izz");
            const ex ixy = get("ixy"), ixz = get("ixz"), iyz = get("iyz");
            link.inertia = Mat3{{{ixx, ixy, ixz}, {ixy, iyy, iyz}, {ixz, iyz, izz}}};
            link.has_inertia = true;
            if (in.size() == 1 && in["izz"]) izz_only.insert(link.name);
        }
    }

    void read_frames() {
        // Extra frames, each fixed to a link: names distinct from the links' and each other's.
        if (root["frames"] && !root["frames"].IsNull()) {
            const YAML::Node frames = root["frames"];
            if (!frames.IsSequence()) r.fail(frames, "frames must be a list");
            std::set<std::string> frame_names = link_names;
            for (size_t i = 0; i < frames.size(); ++i) {
                const YAML::Node fn = frames[i];
                r.require_map(fn, "a frame");
                r.allow_keys(fn, {"name", "parent", "origin"}, "a frame");
                Frame frame;
                frame.where = r.at(fn);
                if (!fn["name"]) r.fail(fn, "frame " + std::to_string(m.frames.size() + 1) + " has no 'name'");
                frame.name = r.identifier(fn["name"], "frame name");
                if (frame.name == "base" || link_index.count(frame.name))
                    r.fail(fn["name"], "frame name '" + frame.name + "' is already the name of a link");
                if (!frame_names.insert(frame.name).second) r.fail(fn["name"], "duplicate frame name '" + frame.name + "'");
                if (!fn["parent"]) r.fail(fn, "frame '" + frame.name + "' has no 'parent' (the link it is fixed to)");
                const std::string parent = r.scalar(fn["parent"], "parent");
                auto it = link_index.find(parent);
                if (it == link_index.end())
                    r.fail(fn["parent"], "parent '" + parent + "' of frame '" + frame.name + "' is not a link" +
                                             (parent == "base" ? " (a frame is fixed to a link; the base frame is the identity)" : ""));
                frame.parent = it->second;
                frame.origin = fn["origin"] ? read_origin(fn["origin"], parameter_table) : Transform::identity();
                m.frames.push_back(std::move(frame));
            }
        }
    }

    void read_gravity() {
        // Gravity.
        if (root["gravity"]) {
            m.gravity = r.vector3(root["gravity"], parameter_table, "gravity");
        } else {
            const bool added = !parameter_table.count("g");
            if (added) {
                const Parameter p = standard_gravity_parameter("acceleration of gravity (added: the model names no gravity)");
                parameter_table["g"] = p.symbol;
                m.parameters.push_back(p);
            }
            m.gravity = Vec3{0, 0, -GiNaC::ex_to<GiNaC::symbol>(parameter_table["g"])};
            if (added)
                m.warnings.push_back(ModelWarning{r.at(root),
                                                  "the model gives no 'gravity' and no parameter g: gravity is [0, 0, -g] "
                                                  "with a parameter g = 9.81 added (write 'gravity: [0, 0, 0]' for none)"});
        }
    }

    void read_loads() {
        // Loads: forces through points of links and torques on them.
        if (root["loads"]) {
            const YAML::Node loads = root["loads"];
            if (!loads.IsSequence()) r.fail(loads, "loads must be a list");
            std::map<std::string, int> index;
            for (size_t i = 0; i < m.links.size(); ++i) index[m.links[i].name] = static_cast<int>(i);
            for (size_t k = 0; k < loads.size(); ++k) {
                const YAML::Node ld = loads[k];
                r.require_map(ld, "a load");
                r.allow_keys(ld, {"link", "force", "at", "torque", "axes"}, "a load");
                Load load;
                load.where = r.at(ld);
                if (!ld["link"]) r.fail(ld, "load " + std::to_string(k + 1) + " has no 'link'");
                const std::string name = r.identifier(ld["link"], "link name");
                const auto it = index.find(name);
                if (it == index.end())
                    r.fail(ld["link"], "load on link '" + name + "', which does not exist" +
                                           (name == "base" ? std::string(" (a load on the base does no work)") : ""));
                load.link = it->second;
                if (!ld["force"] && !ld["torque"]) r.fail(ld, "a load needs a 'force', a 'torque' or both");
                if (ld["at"] && !ld["force"]) r.fail(ld["at"], "'at' is the point of a force: this load has no 'force'");
                if (ld["force"]) load.force = r.vector3(ld["force"], parameter_table, "force");
                if (ld["at"]) load.point = r.vector3(ld["at"], parameter_table, "load point");
                if (ld["torque"]) load.torque = r.vector3(ld["torque"], parameter_table, "torque");
                if (ld["axes"]) {
                    const std::string axes = ld["axes"].IsScalar() ? ld["axes"].Scalar() : "";
                    if (axes != "base" && axes != "link") r.fail(ld["axes"], "axes must be 'base' or 'link'");
                    load.link_axes = axes == "link";
                }
                m.loads.push_back(std::move(load));
            }
        }
    }

    void warn_unused_parameters() {
        // Parameters that nothing uses (a typo in a name, a leftover): a warning at each.
        {
            const std::vector<ex> used = m.expressions();
            for (const Parameter& p : m.parameters) {
                auto uses = [&](const ex& e) { return e.has(p.symbol); };
                const bool is_used = std::any_of(used.begin(), used.end(), uses);
                if (!is_used && parameter_nodes.count(p.name))
                    m.warnings.push_back(ModelWarning{r.at(parameter_nodes.at(p.name)),
                                                      "parameter '" + p.name + "' is not used by the model: it does not enter the dynamics"});
            }
        }
    }

    void check_physics() {
        // Physical checks on the defaults.
        const GiNaC::exmap defaults = m.default_values();
        for (size_t i = 0; i < m.links.size(); ++i) {
            const YAML::Node ln = links[i];
            const Link& link = m.links[i];
            if (auto mass = at_defaults(link.mass, defaults); mass && *mass < 0)
                r.fail(ln["mass"], "negative mass of link '" + link.name + "' (" + std::to_string(*mass) + ")");
            if (!link.has_inertia) continue;
            // izz alone is the whole tensor for a link that only turns about its z axis
            // (a planar model's links): nothing else of it enters the dynamics.
            const bool only_izz = izz_only.count(link.name) > 0;
            if (only_izz && turns_about_own_z(m, i, defaults)) continue;
            const std::string problem = inertia_problem(link.inertia, defaults);
            if (problem.empty()) continue;
            std::string message = "inertia of link '" + link.name + "' " + problem;
            if (only_izz)
                message += "; only izz is given, which is enough only for a link that turns about its own z axis alone "
                           "(every revolute joint between it and the base parallel to that axis, as in a planar model): "
                           "give ixx and iyy too";
            if (!allow_inconsistent_inertia)
                r.fail(ln["inertia"], message + "; to use it as given, set 'allow_inconsistent_inertia: true' in the model "
                                                "or pass --allow-inconsistent-inertia");
            m.warnings.push_back(ModelWarning{r.at(ln["inertia"]), message + "; used as given (inconsistent inertia allowed)"});
        }
    }

    void finish() {
        std::stable_sort(m.warnings.begin(), m.warnings.end(), [](const ModelWarning& a, const ModelWarning& b) {
            return std::make_pair(a.where.line, a.where.column) < std::make_pair(b.where.line, b.where.column);
        });
        resolve_couplings(m);
        m.index_coordinates();
        if (m.coordinate_links.empty()) r.fail(links, "the model has no moving joint");
    }

    Reader r;
    const ModelOptions& options;
    YAML::Node root, links;
    Model m;
    bool allow_inconsistent_inertia = false;
    GiNaC::symtab table;            // the parameters and the coordinates (and their rates), by name
    GiNaC::symtab parameter_table;  // the parameters alone (geometry and inertia do not depend on q)
    std::map<std::string, YAML::Node> parameter_nodes;
    std::set<std::string> link_names{"base"};
    std::set<std::string> coordinate_names;
    std::set<std::string> izz_only;  // links whose inertia gives izz alone
    std::map<std::string, int> link_index;
};

}  // namespace

Model parse_model(const std::string& text, const std::string& filename, const ModelOptions& options) {
    return ModelFileParser(text, filename, options).run();
}

Model load_model(const std::string& path, const ModelOptions& options) {
    return parse_model(read_input_file(path, kMaxModelFileBytes, "model file"), path, options);
}

}  // namespace eomgen
