#include "model/text_encoding.hpp"
#include "model/input_file.hpp"
#include "model/urdf_import.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "model/cpp_names.hpp"
#include "model/expression.hpp"
#include "model/geometry.hpp"
#include "model/joint_coupling.hpp"
#include "model/physical_checks.hpp"
#include "model/right_angles.hpp"
#include "model/text_location.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Collects urdfdom's error messages (console_bridge) while a file is parsed, so that
// they become part of the ModelError instead of going to the terminal.
class CapturedLog : public console_bridge::OutputHandler {
public:
    CapturedLog() { console_bridge::useOutputHandler(this); }
    ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
    }
    std::string errors;
};

// The elements of the URDF text and their attributes, found in one pass by a small
// scanner (no regular expression: std::regex recursed once a character and a 40 KB
// attribute overflowed the stack, and searching the whole text again for each link
// made the import quadratic), and the line of any offset by binary search.
class UrdfText {
public:
    struct Attribute {
        std::string element, name, value;
        size_t offset;       // of the attribute's name
        std::string parent;  // the element that holds `element` ("" at the top)
    };

    explicit UrdfText(const std::string& text) : lines_(text) { scan(text); }

    /// Where the first element <KIND ... name="NAME"> starts (npos if nowhere).
    size_t element(const std::string& kind, const std::string& name) const {
        const auto it = named_.find({kind, name});
        return it == named_.end() ? std::string::npos : it->second;
    }

    SourceLocation location(const std::string& file, size_t offset) const { return lines_.location(file, offset); }

    const std::vector<Attribute>& attributes() const { return attributes_; }

private:
    static bool name_char(char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.';
    }

    // The five predefined XML entities and character references, as tinyxml reads them.
    static std::string decoded(const std::string& v) {
        if (v.find('&') == std::string::npos) return v;
        static const std::pair<const char*, char> entities[] = {
            {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
        std::string out;
        for (size_t i = 0; i < v.size();) {
            bool replaced = false;
            for (const auto& [entity, c] : entities)
                if (v.compare(i, std::strlen(entity), entity) == 0) {
                    out += c;
                    i += std::strlen(entity);
                    replaced = true;
                    break;
                }
            if (!replaced) out += v[i++];
        }
        return out;
    }

    void scan(const std::string& t) {
        const size_t n = t.size();
        auto skip_past = [&](size_t from, const char* end) {
            const size_t e = t.find(end, from);
            return e == std::string::npos ? n : e + std::strlen(end);
        };
        std::vector<std::string> open;  // the elements open at i
        for (size_t i = t.find('<'); i < n; i = t.find('<', i)) {
            if (t.compare(i, 4, "<!--") == 0) { i = skip_past(i + 4, "-->"); continue; }
            if (t.compare(i, 9, "<![CDATA[") == 0) { i = skip_past(i + 9, "]]>"); continue; }
            if (t.compare(i, 2, "<?") == 0) { i = skip_past(i + 2, "?>"); continue; }
            if (t.compare(i, 2, "</") == 0) {
                if (!open.empty()) open.pop_back();
                i = skip_past(i + 2, ">");
                continue;
            }
            if (t.compare(i, 2, "<!") == 0) { i = skip_past(i + 2, ">"); continue; }
            const size_t start = i++;
            const size_t kind_begin = i;
            while (i < n && name_char(t[i])) ++i;
            const std::string kind = t.substr(kind_begin, i - kind_begin);
            while (i < n && t[i] != '>') {
                if (!name_char(t[i])) { ++i; continue; }
                const size_t name_begin = i;
                while (i < n && name_char(t[i])) ++i;
                const std::string name = t.substr(name_begin, i - name_begin);
                while (i < n && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
                if (i >= n || t[i] != '=') continue;
                ++i;
                while (i < n && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
                if (i >= n || (t[i] != '"' && t[i] != '\'')) continue;
                const char quote = t[i++];
                const size_t close = t.find(quote, i);
                if (close == std::string::npos) return;  // unterminated: urdfdom reports it
                const std::string value = decoded(t.substr(i, close - i));
                i = close + 1;
                if (name == "name") named_.emplace(std::make_pair(kind, value), start);
                attributes_.push_back(Attribute{kind, name, value, name_begin, open.empty() ? "" : open.back()});
            }
            if (!(i > 0 && i < n && t[i - 1] == '/')) open.push_back(kind);  // <kind ...> (not <kind .../>)
        }
    }

    LineIndex lines_;
    std::map<std::pair<std::string, std::string>, size_t> named_;
    std::vector<Attribute> attributes_;
};

// Where urdfdom's first complaint points: it names the element as "Link [NAME]" or
// "Joint [NAME]" ("Could not parse visual element for Link [bob]", "Joint [j] has no
// known type [revolte]"); the file without a line when it names none.
SourceLocation urdfdom_error_location(const UrdfText& index, const std::string& file, const std::string& errors) {
    size_t best = std::string::npos, found = std::string::npos;
    for (const auto& [word, kind] : {std::pair<const char*, const char*>{"Link [", "link"}, {"link [", "link"},
                                     {"Joint [", "joint"}, {"joint [", "joint"}}) {
        const size_t at = errors.find(word);
        if (at == std::string::npos || at >= best) continue;
        const size_t begin = at + std::strlen(word), end = errors.find(']', begin);
        if (end == std::string::npos) continue;
        const size_t element = index.element(kind, errors.substr(begin, end - begin));
        if (element == std::string::npos) continue;
        best = at;
        found = element;
    }
    return index.location(file, found);
}

// urdfdom reads "nan", "inf" and "1e999" in a number attribute as such (or logs an
// error and keeps 0): every number of the attributes the import uses must be finite.
void check_finite_numbers(const UrdfText& index, const std::string& file) {
    static const std::set<std::pair<std::string, std::string>> numeric{
        {"mass", "value"}, {"inertia", "ixx"}, {"inertia", "ixy"}, {"inertia", "ixz"}, {"inertia", "iyy"},
        {"inertia", "iyz"}, {"inertia", "izz"}, {"origin", "xyz"}, {"origin", "rpy"}, {"axis", "xyz"}};
    for (const auto& a : index.attributes()) {
        if (!numeric.count({a.element, a.name})) continue;
        std::istringstream words(a.value);
        for (std::string w; words >> w;) {
            errno = 0;
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            const bool number = end != w.c_str() && *end == '\0';
            // 1e999 overflows (ERANGE, HUGE_VAL); 1e-999 underflows to a harmless 0.
            if (number && std::isfinite(v) && !(errno == ERANGE && std::fabs(v) > 1)) continue;
            const auto shorten = [](const std::string& x) { return x.size() > 40 ? x.substr(0, 40) + "..." : x; };
            throw ModelError(index.location(file, a.offset), "<" + a.element + " " + a.name + "=\"" + shorten(a.value) +
                                                                 "\">: '" + shorten(w) + "' is not " +
                                                                 (number ? "a finite number" : "a number"));
        }
    }
}

// The double urdfdom read, as the exact rational of its shortest decimal form.
ex exact_number(double v, const SourceLocation& where, const std::string& what) {
    if (!std::isfinite(v)) throw ModelError(where, what + " is not a finite number");
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return parse_expression(std::string(buf.data(), res.ptr), {}, where);
}

Vec3 exact_vector(const urdf::Vector3& v, const SourceLocation& where, const std::string& what) {
    return {exact_number(v.x, where, what), exact_number(v.y, where, what), exact_number(v.z, where, what)};
}

// The exact value of a rotation-matrix entry when it is one of 0, ±1/2, ±√2/2,
// ±√3/2, ±1 (to 1e-12), else nullopt.
std::optional<ex> exact_entry(double v) {
    const std::array<ex, 5> candidates{ex(0), GiNaC::numeric(1, 2), GiNaC::sqrt(ex(2)) / 2, GiNaC::sqrt(ex(3)) / 2,
                                       ex(1)};
    for (const ex& c : candidates) {
        const double d = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c)).to_double();
        if (std::fabs(v - d) < 1e-12) return c;
        if (std::fabs(v + d) < 1e-12) return -c;
    }
    return std::nullopt;
}

// The rotation of a URDF pose (stored by urdfdom as a quaternion): exact when every
// entry is, else in floating point.
Mat3 rotation_of(const urdf::Rotation& q) {
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    Mat3 exact, approx;
    bool all_exact = true;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            approx[r][c] = to_working_precision(GiNaC::numeric(R[r][c]));
            if (auto e = exact_entry(R[r][c]))
                exact[r][c] = *e;
            else
                all_exact = false;
        }
    return all_exact ? exact : approx;
}

Transform transform_of(const urdf::Pose& pose, const SourceLocation& where, const std::string& what) {
    return Transform{rotation_of(pose.rotation), exact_vector(pose.position, where, what + " xyz")};
}

// [A-Za-z_][A-Za-z0-9_]* from a URDF name: other characters become '_', a run of
// '_' one (C++ reserves "__"), leading ones dropped (and "_Upper"); a name that starts
// with a digit keeps one '_' before it ("_0", which C++ leaves free).
std::string identifier_from(const std::string& name) {
    std::string s;
    for (char c : name) {
        const char k = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
        if (k == '_' && (s.empty() || s.back() == '_')) continue;
        s += k;
    }
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
    return s;
}

bool reserved(const std::string& s) {
    auto ends_with = [&](const std::string& suffix) {
        return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    return s == "t" || s == "pi" || s == "Pi" || s == "I" || s == "g" || ends_with("_dot") || ends_with("_ddot");
}

// The model's names for a URDF's links and joints: valid identifiers that C++ can
// declare, unique, never a reserved name ("base" is the fixed base's, "g" gravity's):
// the identifier itself, else with "_" appended (base -> base_), else numbered
// (a_b, a_b_: "a-b" and "a.b" map alike). Every name is found, so no valid file
// is refused for its names.
class UrdfNames {
public:
    explicit UrdfNames(std::set<std::string> taken) : taken_(std::move(taken)) {}
    std::string take(const std::string& urdf_name) {
        const std::string wanted = identifier_from(urdf_name);
        auto usable = [&](const std::string& s) { return !taken_.count(s) && !reserved(s) && cpp_name_problem(s).empty(); };
        // Else a stem that "_N" always leaves a name C++ can declare: no '_' at its end
        // (no "__"), and "n" before a prefix of the C library's macros (M_PI, DBL_MAX),
        // which no ending mends. Then "_", then a number: finitely many names are taken,
        // so the loop ends.
        std::string name = wanted;
        if (!usable(name)) {
            std::string stem = wanted;
            while (!stem.empty() && stem.back() == '_') stem.pop_back();
            if (stem.empty()) stem = "n";
            if (!cpp_name_problem(stem + "_1").empty()) stem = "n" + stem;
            name = stem + "_";
            for (int k = 2; !usable(name); ++k) name = stem + "_" + std::to_string(k);
        }
        taken_.insert(name);
        return name;
    }

private:
    std::set<std::string> taken_;
};

// A URDF's rpy angles within kNearRightAngle of a multiple of π/2 without being one
// (1.57079632679): the rotation keeps entries of the distance's size where the
// multiple gives exact zeros (model/right_angles.hpp). A warning at the attribute,
// unless the distance is below rotation_of's 1e-12, which makes those entries exact.
void warn_near_right_angles(const UrdfText& index, const std::string& file, std::vector<ModelWarning>& warnings) {
    for (const auto& a : index.attributes()) {
        // (a joint's placement and a link's inertial frame: not a visual's or a collision's)
        if (a.element != "origin" || a.name != "rpy" || (a.parent != "joint" && a.parent != "inertial")) continue;
        std::istringstream words(a.value);
        for (std::string w; words >> w;) {
            const double v = std::strtod(w.c_str(), nullptr);
            const double k = std::round(v / (M_PI / 2));
            if (std::fabs(v - k * (M_PI / 2)) < 1e-12) continue;
            ex angle;
            try {
                angle = parse_expression(w, {}, index.location(file, a.offset));
            } catch (const ModelError&) {
                continue;  // not a number: urdfdom has refused the file already
            }
            const auto message = near_right_angle(angle, w);
            if (!message) continue;
            std::array<char, 32> digits{};
            const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), k * (M_PI / 2)).ptr;
            warnings.push_back(ModelWarning{
                index.location(file, a.offset),
                message->substr(0, message->find(';')) +
                    ": the rotation keeps entries of that size where the right angle gives exact zeros (results "
                    "differ from the right angle's by about 1e-13, relative); write " +
                    std::string(digits.data(), end) + " (the double nearest " + right_angle_text(static_cast<long>(k)) +
                    ") to make them exact"});
        }
    }
}

// A unit axis: exact when |axis|² is 1, a perfect square or a small integer.
Vec3 unit_axis(const Vec3& axis, const SourceLocation& where, const std::string& joint) {
    ex n2 = 0;
    for (const ex& a : axis) n2 += a * a;
    if (!(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(n2)).to_double() > 1e-24))
        throw ModelError(where, "the axis of joint '" + joint + "' is zero");
    if (n2.is_equal(1)) return axis;
    ex inv = 1 / GiNaC::sqrt(n2);
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(n2);
    const bool small_integer = n.is_integer() && n <= 100;
    if (!GiNaC::is_a<GiNaC::numeric>(GiNaC::sqrt(n2)) && !small_integer) inv = to_working_precision(inv);
    return {axis[0] * inv, axis[1] * inv, axis[2] * inv};
}

const char* type_name(int type) {
    switch (type) {
        case urdf::Joint::FLOATING: return "floating";
        case urdf::Joint::PLANAR: return "planar";
        default: return "of unknown type";
    }
}


// Where an element of the file is, for messages.
struct Where {
    const UrdfText& text;
    const std::string& file;
    SourceLocation link(const std::string& name) const { return text.location(file, text.element("link", name)); }
    SourceLocation joint(const std::string& name) const { return text.location(file, text.element("joint", name)); }
};

// urdfdom accepts joints that close a loop (a link its own parent, a link that is the
// child of two joints, or a chain back to an ancestor), on which the walks of
// parse_urdf would never end: an error at the joint that closes it.
void check_tree(const urdf::ModelInterface& urdf, const UrdfText& index_of_text, const Where& where) {
    std::map<std::string, std::string> parent_joint_of;  // link -> the first joint (in the file) naming it child
    std::vector<urdf::JointSharedPtr> joints;
    for (const auto& [name, joint] : urdf.joints_) joints.push_back(joint);
    std::stable_sort(joints.begin(), joints.end(), [&](const auto& a, const auto& b) {
        return index_of_text.element("joint", a->name) < index_of_text.element("joint", b->name);
    });
    for (const auto& joint : joints) {
        if (joint->parent_link_name == joint->child_link_name)
            throw ModelError(where.joint(joint->name), "joint '" + joint->name + "' closes a loop through link '" +
                                                           joint->child_link_name + "' (a URDF describes a tree)");
        const auto [first, fresh] = parent_joint_of.emplace(joint->child_link_name, joint->name);
        if (!fresh)
            throw ModelError(where.joint(joint->name), "link '" + joint->child_link_name + "' is the child of joint '" +
                                                           first->second + "' and of joint '" + joint->name +
                                                           "' (a URDF describes a tree)");
    }
    for (const auto& [name, link] : urdf.links_) {
        size_t steps = 0;
        for (urdf::LinkConstSharedPtr l = link->getParent(); l; l = l->getParent())
            if (++steps > urdf.links_.size())
                throw ModelError(where.joint(link->parent_joint->name),
                                 "joint '" + link->parent_joint->name + "' closes a loop through link '" + name +
                                     "' (a URDF describes a tree)");
    }

}

// The links kept, parents before children: the chain from the root to --tip, or
// every link below the root (--root, or the URDF's), depth first, children in the
// order of their joints in the file.
std::vector<urdf::LinkConstSharedPtr> kept_links(const urdf::ModelInterface& urdf, const UrdfOptions& options,
                                                 const UrdfText& index_of_text, const Where& where) {
    const std::string& file = where.file;
    urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (!options.root.empty()) {
        root = urdf.getLink(options.root);
        if (!root) throw ModelError(SourceLocation{file, 0, 0}, "--root: the URDF has no link '" + options.root + "'");
    }
    if (!root) throw ModelError(SourceLocation{file, 0, 0}, "the URDF has no root link");
    std::vector<urdf::LinkConstSharedPtr> kept;
    if (!options.tip.empty()) {
        urdf::LinkConstSharedPtr tip = urdf.getLink(options.tip);
        if (!tip) throw ModelError(SourceLocation{file, 0, 0}, "--tip: the URDF has no link '" + options.tip + "'");
        for (urdf::LinkConstSharedPtr l = tip; l != root; l = l->getParent()) {
            if (!l->getParent())
                throw ModelError(where.link(options.tip), "--tip: link '" + options.tip + "' is not below the root link '" +
                                                              root->name + "'");
            kept.insert(kept.begin(), l);
        }
        if (kept.empty()) throw ModelError(where.link(options.tip), "--tip: link '" + options.tip + "' is the root link");
    } else {
        std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& l) {
            std::vector<urdf::LinkSharedPtr> children = l->child_links;
            std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
                return index_of_text.element("joint", a->parent_joint->name) <
                       index_of_text.element("joint", b->parent_joint->name);
            });
            for (const auto& c : children) {
                kept.push_back(c);
                visit(c);
            }
        };
        visit(root);
    }

    return kept;
}

// One kept URDF link with its parent joint, as a model link: the joint (its type,
// name, axis, mimic), the placement, and the inertial (its tensor checked).
Link read_link(const urdf::LinkConstSharedPtr& ul, const Where& where, const ModelOptions& model_options,
               UrdfNames& link_names, UrdfNames& coordinate_names, const std::map<std::string, int>& index,
               std::vector<ModelWarning>& warnings) {
    const urdf::JointConstSharedPtr uj = ul->parent_joint;
    const SourceLocation jw = where.joint(uj->name);
    if (uj->type == urdf::Joint::FLOATING || uj->type == urdf::Joint::PLANAR || uj->type == urdf::Joint::UNKNOWN)
        throw ModelError(jw, "joint '" + uj->name + "' is " + type_name(uj->type) +
                                 ": only revolute, continuous, prismatic and fixed joints are supported "
                                 "(eomgen models fixed-base mechanisms; pick a sub-chain with --root/--tip)");
    if (uj->mimic && uj->type == urdf::Joint::FIXED)
        warnings.push_back(ModelWarning{jw, "fixed joint '" + uj->name + "' mimics joint '" +
                                                  uj->mimic->joint_name + "': a fixed joint does not move, "
                                                  "the <mimic> is ignored"});
    Link link;
    link.where = where.link(ul->name);
    link.name = link_names.take(ul->name);
    if (link.name != ul->name) link.source_name = ul->name;
    const auto parent = index.find(ul->getParent()->name);
    link.parent = parent == index.end() ? -1 : parent->second;

    Joint& j = link.joint;
    j.type = uj->type == urdf::Joint::PRISMATIC ? JointType::Prismatic
             : uj->type == urdf::Joint::FIXED   ? JointType::Fixed
                                                : JointType::Revolute;
    j.axis = Vec3{0, 0, 1};
    if (j.type != JointType::Fixed) {
        j.name = coordinate_names.take(uj->name);
        if (j.name != uj->name) j.source_name = uj->name;
        j.q = GiNaC::symbol(j.name);
        j.qd = GiNaC::symbol(j.name + "_dot");
        j.qdd = GiNaC::symbol(j.name + "_ddot");
        j.axis = unit_axis(exact_vector(uj->axis, jw, "axis"), jw, uj->name);
        if (uj->mimic) {  // resolved with the whole model (model/joint_coupling.hpp)
            Coupling c;
            c.leader = uj->mimic->joint_name;
            c.multiplier = exact_number(uj->mimic->multiplier, jw, "mimic multiplier");
            c.offset = exact_number(uj->mimic->offset, jw, "mimic offset");
            c.where = jw;
            j.mimic = c;
        }
    } else {
        j.name = identifier_from(uj->name);
        if (j.name != uj->name) j.source_name = uj->name;
    }
    link.placement = PlacementKind::Origin;
    link.pre = transform_of(uj->parent_to_joint_origin_transform, jw, "joint origin");
    link.post = Transform::identity();

    link.inertia = mat3_zero();
    if (const auto& in = ul->inertial) {
        const SourceLocation& lw = link.where;
        link.mass = exact_number(in->mass, lw, "mass");
        link.com = exact_vector(in->origin.position, lw, "inertial origin xyz");
        const Mat3 I{{{exact_number(in->ixx, lw, "ixx"), exact_number(in->ixy, lw, "ixy"), exact_number(in->ixz, lw, "ixz")},
                      {exact_number(in->ixy, lw, "ixy"), exact_number(in->iyy, lw, "iyy"), exact_number(in->iyz, lw, "iyz")},
                      {exact_number(in->ixz, lw, "ixz"), exact_number(in->iyz, lw, "iyz"), exact_number(in->izz, lw, "izz")}}};
        const Mat3 R = rotation_of(in->origin.rotation);
        link.inertia = is_identity(R) ? I : mul(mul(R, I), transpose(R));
        for (auto& row : link.inertia)
            for (auto& e : row) e = e.expand();
        link.has_inertia = true;
        if (GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(link.mass)).is_negative())
            throw ModelError(lw, "negative mass of link '" + ul->name + "'");
        if (const std::string problem = inertia_problem(link.inertia, {}); !problem.empty()) {
            const std::string message = "inertia of link '" + ul->name + "' " + problem;
            // A published tensor that breaks the triangle inequality (CAD rounding,
            // a box estimate) still gives a positive definite M: a warning. One that
            // is not positive semi-definite is no rigid body's.
            const bool triangle = problem.rfind("breaks the triangle inequality", 0) == 0;
            if (model_options.allow_inconsistent_inertia)
                warnings.push_back(ModelWarning{lw, message + "; used as given (inconsistent inertia allowed)"});
            else if (triangle && !model_options.strict_inertia)
                warnings.push_back(ModelWarning{lw, message + "; used as given (--strict-inertia refuses it)"});
            else
                throw ModelError(lw, message + "; to use it as given, pass --allow-inconsistent-inertia");
        }
    }
    return link;
}

}  // namespace

Model parse_urdf(const std::string& text, const std::string& file, const UrdfOptions& options,
                 const ModelOptions& model_options) {
    urdf::ModelInterfaceSharedPtr urdf;
    // A link that is its own ancestor holds itself through child_links (shared
    // pointers); cleared when this function returns or throws, so that it is freed.
    struct ReleaseLinks {
        const urdf::ModelInterfaceSharedPtr& urdf;
        ~ReleaseLinks() {
            if (!urdf) return;
            for (auto& [name, link] : urdf->links_) {
                link->child_links.clear();
                link->child_joints.clear();
            }
        }
    } release_links{urdf};
    // tinyxml reads past the end of a text cut off inside a UTF-8 sequence.
    if (const std::optional<TextProblem> problem = text_problem(text)) {
        throw ModelError(location_in_text(file, text, problem->offset), "not a valid URDF file: the text " + problem->what);
    }
    std::string errors;
    {
        CapturedLog log;
        urdf = urdf::parseURDF(text);
        errors = log.errors;
    }
    const UrdfText index_of_text(text);
    check_finite_numbers(index_of_text, file);
    if (!urdf || !errors.empty())
        throw ModelError(urdfdom_error_location(index_of_text, file, errors),
                         "not a valid URDF file (urdfdom: " + (errors.empty() ? std::string("no details") : errors) + ")");
    const Where where{index_of_text, file};
    check_tree(*urdf, index_of_text, where);
    const std::vector<urdf::LinkConstSharedPtr> kept = kept_links(*urdf, options, index_of_text, where);

    Model m;
    // The robot's name names the generated namespace: one C++ can declare.
    m.name = identifier_from(urdf->getName());
    if (!cpp_name_problem(m.name).empty()) m.name += "_";
    if (!cpp_name_problem(m.name).empty()) m.name = "robot" + m.name;
    m.title = "URDF robot '" + urdf->getName() + "'";
    m.source = file;
    const Parameter g = standard_gravity_parameter("acceleration of gravity (a URDF names none)");
    m.parameters.push_back(g);
    m.gravity = Vec3{0, 0, -g.symbol};

    warn_near_right_angles(index_of_text, file, m.warnings);
    std::map<std::string, int> index;  // URDF link name -> model link
    UrdfNames link_names({"base"}), coordinate_names({});
    for (const auto& ul : kept) {
        Link link = read_link(ul, where, model_options, link_names, coordinate_names, index, m.warnings);
        index[ul->name] = static_cast<int>(m.links.size());
        m.links.push_back(std::move(link));
    }
    resolve_couplings(m);
    m.index_coordinates();
    if (m.coordinate_links.empty()) {
        const std::string root = options.root.empty() ? urdf->getRoot()->name : options.root;  // (kept_links checked it)
        throw ModelError(where.link(root), "the URDF (below link '" + root + "') has no moving joint");
    }
    return m;
}

Model load_urdf(const std::string& path, const UrdfOptions& options, const ModelOptions& model) {
    return parse_urdf(read_input_file(path, kMaxModelFileBytes, "model file"), path, options, model);
}

}  // namespace eomgen
