#include "simulation/value_parser.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/expression.hpp"

namespace eomgen {

namespace {

std::string trim(std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
}

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(text);
    while (std::getline(in, item, sep)) out.push_back(trim(item));
    if (!text.empty() && text.back() == sep) out.push_back("");
    return out;
}

}  // namespace

ValueParser::ValueParser(const Model& model, const std::vector<double>& values) {
    for (size_t i = 0; i < model.parameters.size(); ++i) {
        const auto& p = model.parameters[i];
        table_[p.name] = p.symbol;
        // A parameter without a value (NaN) stays a symbol: a value that uses it is
        // not a number, and the caller names what is missing.
        if (!std::isnan(values[i])) values_[p.symbol] = values[i];
    }
}

double ValueParser::value(const std::string& option, const std::string& text) const {
    if (text.empty()) throw std::invalid_argument(option + ": empty value");
    try {
        const SourceLocation where{option, 0, 0};
        return numeric_value(parse_expression(text, table_, where).subs(values_), where, "value");
    } catch (const ModelError& e) {
        throw std::invalid_argument(option + ": '" + text + "': " + e.message());
    }
}

std::vector<double> ValueParser::list(const std::string& option, const std::string& text) const {
    std::vector<double> out;
    for (const auto& item : split(text, ',')) out.push_back(value(option, item));
    return out;
}

std::vector<double> ValueParser::joints(const std::string& option, const std::string& text, const Model& m,
                                        bool actuated_only) const {
    std::vector<double> v = list(option, text);
    std::string names;
    int count = 0;
    bool passive = false;
    for (int i = 0; i < m.dof(); ++i) {
        if (actuated_only && !m.coordinate(i).actuated) {
            passive = true;
            continue;
        }
        names += (count++ ? ", " : "") + m.coordinate(i).name;
    }
    if (static_cast<int>(v.size()) != count)
        throw std::invalid_argument(option + ": expected " + std::to_string(count) + " comma-separated values (" +
                                    names + (passive ? ": the actuated joints only" : "") + "), got " +
                                    std::to_string(v.size()));
    return v;
}

std::vector<std::vector<double>> ValueParser::points(const std::string& option, const std::string& text,
                                                     const Model& model, bool actuated_only) const {
    std::vector<std::vector<double>> out;
    for (const auto& p : split(text, ';')) out.push_back(joints(option, p, model, actuated_only));
    return out;
}

std::vector<std::pair<size_t, std::string>> parameter_assignments(const std::string& option,
                                                                  const std::string& text, const Model& model,
                                                                  const char* value_name) {
    std::vector<std::pair<size_t, std::string>> out;
    for (const auto& item : split(text, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos) throw std::invalid_argument(option + ": expected NAME=" + value_name + ", got '" + item + "'");
        const std::string name = trim(item.substr(0, eq));
        const Parameter* p = model.find_parameter(name);
        if (!p) throw std::invalid_argument(option + ": '" + name + "' is not a parameter of " + model.name);
        out.emplace_back(static_cast<size_t>(p - model.parameters.data()), trim(item.substr(eq + 1)));
    }
    return out;
}

std::vector<double> run_parameter_values(const Model& model, const std::string& set) {
    std::vector<double> values(model.parameters.size(), std::nan(""));
    for (size_t i = 0; i < model.parameters.size(); ++i)
        if (model.parameters[i].value) values[i] = *model.parameters[i].value;
    {
        const ValueParser defaults(model, values);
        for (const auto& [i, text] : parameter_assignments("--set", set, model)) values[i] = defaults.value("--set", text);
    }
    for (size_t i = 0; i < values.size(); ++i)
        if (std::isnan(values[i]))
            throw std::invalid_argument("parameter '" + model.parameters[i].name +
                                        "' has no default value: give it with --set " + model.parameters[i].name +
                                        "=VALUE");
    return values;
}

std::vector<double> plant_parameter_values(const Model& model, const std::vector<double>& values,
                                           const std::string& mismatch) {
    const ValueParser parse(model, values);
    std::vector<double> plant = values;
    for (const auto& [i, text] : parameter_assignments("--mismatch", mismatch, model, "FACTOR")) {
        const double f = parse.value("--mismatch", text);
        if (!std::isfinite(f)) throw std::invalid_argument("--mismatch: factors must be finite");
        plant[i] *= f;
    }
    return plant;
}

}  // namespace eomgen
