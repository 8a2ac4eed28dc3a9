#include "emitters/linearize_json.hpp"

#include <cmath>

namespace eomgen {

namespace {

using Json = nlohmann::ordered_json;

Json expressions(const ExMatrix& m, GinacSyntax& str) {
    if (m.empty()) return nullptr;
    Json out = Json::array();
    for (const auto& row : m) {
        Json r = Json::array();
        for (const auto& e : row) r.push_back(str(e));
        out.push_back(r);
    }
    return out;
}

// A finite number, or null (an infinite ω², an undefined ζ).
Json number(double v) { return std::isfinite(v) ? Json(v == 0 ? 0.0 : v) : Json(nullptr); }

Json numbers(const std::vector<std::vector<double>>& m) {
    if (m.empty()) return nullptr;
    Json out = Json::array();
    for (const auto& row : m) {
        Json r = Json::array();
        for (double v : row) r.push_back(number(v));
        out.push_back(r);
    }
    return out;
}

}  // namespace

Json linearization_json(const Linearization& lin, GinacSyntax& str) {
    Json j;
    Json at = Json::object();
    for (const auto& [name, value] : lin.point) at[name] = str(value);
    j["at"] = at;
    j["exact"] = lin.exact;
    j["M0"] = expressions(lin.M0, str);
    j["K"] = expressions(lin.K, str);
    j["D0"] = expressions(lin.D0, str);
    Json w2 = Json::array();
    for (const auto& e : lin.omega2) w2.push_back(str(e));
    j["omega2"] = w2;
    j["infinite_frequencies"] = lin.infinite;
    Json modes = Json::array();
    for (const auto& m : lin.modes) {
        Json mode;
        mode["omega2"] = number(m.omega2);
        mode["omega"] = m.omega2 >= 0 ? number(std::sqrt(m.omega2)) : Json(nullptr);
        mode["shape"] = m.shape;
        mode["zeta"] = number(m.zeta);
        modes.push_back(mode);
    }
    j["modes"] = modes;
    j["proportional_damping"] = lin.modes.empty() ? Json(nullptr) : Json(lin.proportional);
    Json zeta = Json::array();
    for (const auto& m : lin.exact_modes)
        zeta.push_back({{"coordinate", lin.point[m.coordinate].first}, {"omega2", str(m.omega2)}, {"zeta", str(m.zeta)}});
    j["damping_ratios"] = zeta;
    j["A"] = expressions(lin.A, str);
    j["B"] = expressions(lin.B, str);
    if (lin.M0_numeric.empty()) {
        j["values"] = nullptr;
    } else {
        Json v;
        v["M0"] = numbers(lin.M0_numeric);
        v["K"] = numbers(lin.K_numeric);
        v["D0"] = numbers(lin.D0_numeric);
        Json o = Json::array();
        for (double x : lin.omega2_numeric) o.push_back(number(x));
        v["omega2"] = o;
        v["A"] = numbers(lin.A_numeric);
        v["B"] = numbers(lin.B_numeric);
        Json eig = Json::array();
        for (const auto& l : lin.eigenvalues) eig.push_back({l.real() == 0 ? 0.0 : l.real(), l.imag() == 0 ? 0.0 : l.imag()});
        v["eigenvalues"] = lin.A_numeric.empty() ? Json(nullptr) : eig;
        j["values"] = v;
    }
    return j;
}

}  // namespace eomgen
