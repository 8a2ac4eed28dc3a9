#include "dynamics/measurements.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include "model/model.hpp"

namespace eomgen {

namespace {

struct Field {
    std::string text;
    int column;  // 1-based
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<Field> split(const std::string& line) {
    std::vector<Field> out;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t lead = raw.find_first_not_of(" \t");
        out.push_back({trim(raw), static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1});
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

[[noreturn]] void fail_at(const std::string& file, int line, int column, const std::string& message) {
    throw ModelError({file, line, column}, message);
}

std::vector<std::string> text_lines(const std::string& text) {
    std::vector<std::string> lines;
    for (size_t start = 0; start < text.size();) {
        const size_t nl = text.find('\n', start);
        lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
        start = nl == std::string::npos ? text.size() : nl + 1;
    }
    return lines;
}

// The header's columns: per coordinate q, q_dot, q_ddot (when every coordinate has
// one), tau; and t.
struct Columns {
    std::vector<Field> header;
    std::vector<size_t> q, qd, qdd, tau;
    std::optional<size_t> t;
    bool have_qdd = true;
};

Columns read_header(const std::string& line, const std::string& file, const std::vector<std::string>& coordinates) {
    Columns c;
    c.header = split(line);
    std::map<std::string, size_t> index;
    for (size_t k = 0; k < c.header.size(); ++k) {
        if (c.header[k].text.empty()) fail_at(file, 1, c.header[k].column, "empty column name");
        if (!index.emplace(c.header[k].text, k).second)
            fail_at(file, 1, c.header[k].column, "column '" + c.header[k].text + "' appears twice");
    }
    auto find = [&](const std::string& name) -> std::optional<size_t> {
        const auto it = index.find(name);
        if (it == index.end()) return std::nullopt;
        return it->second;
    };
    const size_t n = coordinates.size();
    for (const auto& q : coordinates) c.have_qdd = c.have_qdd && find(q + "_ddot");
    std::vector<std::string> missing;
    c.q.resize(n);
    c.qd.resize(n);
    c.qdd.resize(n);
    c.tau.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const std::string& q = coordinates[i];
        for (const auto& [name, slot] :
             {std::pair<std::string, size_t*>{q, &c.q[i]}, {q + "_dot", &c.qd[i]}, {"tau_" + q, &c.tau[i]}}) {
            if (auto k = find(name))
                *slot = *k;
            else
                missing.push_back(name);
        }
        if (c.have_qdd) c.qdd[i] = *find(q + "_ddot");
    }
    c.t = find("t");
    if (!c.have_qdd && !c.t) missing.push_back("t (or the accelerations " + coordinates[0] + "_ddot, ...)");
    if (!missing.empty()) {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        fail_at(file, 1, 1, "missing column" + std::string(missing.size() > 1 ? "s " : " ") + list);
    }
    return c;
}

// The data rows' needed columns (q, qd, qdd if read, tau, t if needed) and their lines.
struct Rows {
    std::vector<std::vector<double>> values;
    std::vector<int> line;
};

Rows read_rows(const std::vector<std::string>& lines, const std::string& file, const Columns& c) {
    std::vector<size_t> needed;
    for (const auto* cols : {&c.q, &c.qd, &c.qdd, &c.tau})
        if (cols != &c.qdd || c.have_qdd) needed.insert(needed.end(), cols->begin(), cols->end());
    if (!c.have_qdd) needed.push_back(*c.t);
    Rows rows;
    for (size_t l = 1; l < lines.size(); ++l) {
        const int line = static_cast<int>(l) + 1;
        if (trim(lines[l]).empty()) continue;
        const std::vector<Field> f = split(lines[l]);
        if (f.size() != c.header.size())
            fail_at(file, line, static_cast<int>(lines[l].size()) + 1,
                    "expected " + std::to_string(c.header.size()) + " fields as in the header, found " +
                        std::to_string(f.size()));
        std::vector<double> row;
        for (size_t k : needed) {
            const std::string& s = f[k].text;
            char* end = nullptr;
            const double v = s.empty() ? 0 : std::strtod(s.c_str(), &end);
            if (s.empty() || end != s.c_str() + s.size())
                fail_at(file, line, f[k].column, "column '" + c.header[k].text + "': expected a number, found '" + s + "'");
            if (!std::isfinite(v)) fail_at(file, line, f[k].column, "column '" + c.header[k].text + "': not a finite number");
            row.push_back(v);
        }
        rows.values.push_back(std::move(row));
        rows.line.push_back(line);
    }
    if (rows.values.empty()) fail_at(file, static_cast<int>(lines.size()) + 1, 1, "no data rows after the header");
    return rows;
}

}  // namespace

Measurements parse_measurements(const std::string& text, const std::string& file,
                                const std::vector<std::string>& coordinates) {
    const std::vector<std::string> lines = text_lines(text);
    if (lines.empty() || trim(lines[0]).empty())
        fail_at(file, 1, 1, "expected a header line of column names (t, q, q_dot, ...)");
    const Columns c = read_header(lines[0], file, coordinates);
    const Rows read = read_rows(lines, file, c);
    const std::vector<std::vector<double>>& rows = read.values;
    const std::vector<int>& row_line = read.line;
    const size_t n = coordinates.size();
    const bool have_qdd = c.have_qdd;

    Measurements m;
    m.rows_read = static_cast<int>(rows.size());
    m.qdd_estimated = !have_qdd;
    const int first = have_qdd ? 0 : 1;
    const int count = static_cast<int>(rows.size()) - 2 * first;
    if (count < 1)
        fail_at(file, row_line.back(), 1, "estimating the accelerations by central differences needs at least 3 rows");
    const int un = static_cast<int>(n);
    m.q.resize(count, un);
    m.qd.resize(count, un);
    m.qdd.resize(count, un);
    m.tau.resize(count, un);
    const size_t tau_at = have_qdd ? 3 * n : 2 * n, t_at = 3 * n;
    if (!have_qdd)
        for (size_t k = 1; k < rows.size(); ++k)
            if (!(rows[k][t_at] > rows[k - 1][t_at]))
                fail_at(file, row_line[k], split(lines[static_cast<size_t>(row_line[k] - 1)])[*c.t].column,
                        "the times t must increase strictly (needed to estimate the accelerations)");
    m.file = file;
    for (int s = 0; s < count; ++s) {
        const auto& r = rows[static_cast<size_t>(s + first)];
        m.lines.push_back(row_line[static_cast<size_t>(s + first)]);
        for (size_t i = 0; i < n; ++i) {
            const int ii = static_cast<int>(i);
            m.q(s, ii) = r[i];
            m.qd(s, ii) = r[n + i];
            m.tau(s, ii) = r[tau_at + i];
            if (have_qdd) {
                m.qdd(s, ii) = r[2 * n + i];
                continue;
            }
            const auto& a = rows[static_cast<size_t>(s)];
            const auto& b = rows[static_cast<size_t>(s + 2)];
            m.qdd(s, ii) = (b[n + i] - a[n + i]) / (b[t_at] - a[t_at]);
            // (times so close, or velocities so far apart, that the quotient overflows)
            if (!std::isfinite(m.qdd(s, ii)))
                fail_at(file, m.lines.back(), 1,
                        "the acceleration of " + coordinates[i] + " estimated here by central differences is not "
                        "finite (the times around this row are too close for the velocities' change); give the " +
                            coordinates[i] + "_ddot column");
        }
    }
    return m;
}

}  // namespace eomgen
