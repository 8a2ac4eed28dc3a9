#include "emitters/cpp_declared_names.hpp"

#include <cctype>
#include <vector>

namespace eomgen {

namespace {

// The text without comments, string and character literals, placeholders and
// preprocessor lines (each replaced by a space, so that tokens stay apart).
std::string code_of(const std::string& t) {
    std::string out;
    out.reserve(t.size());
    for (size_t i = 0; i < t.size();) {
        const bool line_start = out.empty() || out.back() == '\n';
        if (t.compare(i, 2, "//") == 0) {
            while (i < t.size() && t[i] != '\n') ++i;
        } else if (t.compare(i, 2, "/*") == 0) {
            const size_t end = t.find("*/", i + 2);
            i = end == std::string::npos ? t.size() : end + 2;
            out += ' ';
        } else if (t.compare(i, 2, "{{") == 0) {
            const size_t end = t.find("}}", i + 2);
            i = end == std::string::npos ? t.size() : end + 2;
            out += ' ';
        } else if (t[i] == '"' || t[i] == '\'') {
            const char quote = t[i++];
            while (i < t.size() && t[i] != quote) i += t[i] == '\\' ? 2 : 1;
            ++i;
            out += ' ';
        } else if (line_start && t[i] == '#') {  // a directive, with its continuation lines
            while (i < t.size() && t[i] != '\n') i += t[i] == '\\' && i + 1 < t.size() ? 2 : 1;
        } else {
            out += t[i++];
        }
    }
    return out;
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::set<std::string> cpp_declared_names(const std::string& text) {
    const std::string code = code_of(text);
    // Tokens: identifiers and single punctuation characters.
    std::vector<std::string> tokens;
    for (size_t i = 0; i < code.size();) {
        if (std::isspace(static_cast<unsigned char>(code[i]))) {
            ++i;
        } else if (ident_char(code[i])) {
            size_t j = i;
            while (j < code.size() && ident_char(code[j])) ++j;
            tokens.push_back(code.substr(i, j - i));
            i = j;
        } else {
            tokens.push_back(std::string(1, code[i++]));
        }
    }
    static const std::set<std::string> not_names = {"inline", "constexpr", "const", "static", "template", "typename",
                                                    "return", "operator", "if", "for", "while", "switch", "sizeof",
                                                    "decltype", "alignas", "static_assert", "noexcept"};
    auto is_ident = [](const std::string& s) { return !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'); };
    std::set<std::string> names;
    // Braces: the depth of the namespaces opened (the model's first), and of everything else.
    std::vector<bool> open_is_namespace;
    int namespaces = 0, parens = 0;
    // A fragment that goes into a header's namespace (the regressor parts) has none of
    // its own: its outermost level is its top.
    bool has_namespace = false;
    for (const std::string& tok : tokens) has_namespace = has_namespace || tok == "namespace";
    const size_t top = has_namespace ? 1 : 0;
    bool namespace_next = false;
    for (size_t k = 0; k < tokens.size(); ++k) {
        const std::string& tok = tokens[k];
        const bool outermost = static_cast<size_t>(namespaces) == top && open_is_namespace.size() == top && parens == 0;
        if (tok == "namespace") {
            namespace_next = true;
            if (outermost && k + 1 < tokens.size() && is_ident(tokens[k + 1])) names.insert(tokens[k + 1]);
        } else if (tok == "{") {
            open_is_namespace.push_back(namespace_next);
            if (namespace_next) ++namespaces;
            namespace_next = false;
        } else if (tok == "}") {
            if (!open_is_namespace.empty()) {
                if (open_is_namespace.back()) --namespaces;
                open_is_namespace.pop_back();
            }
        } else if (tok == "(") {
            ++parens;
        } else if (tok == ")") {
            --parens;
        } else if (tok == ";") {
            namespace_next = false;
        } else if (outermost && (tok == "struct" || tok == "class" || tok == "using") && k + 1 < tokens.size() &&
                   is_ident(tokens[k + 1]) && tokens[k + 1] != "namespace") {
            names.insert(tokens[k + 1]);
        } else if (outermost && is_ident(tok) && !not_names.count(tok) && k > 0 && k + 1 < tokens.size()) {
            // A declarator: NAME after a type (an identifier, `>`, `&` or `*`) and before
            // `(`, `=`, `;`, `[` or `{`.
            const std::string& before = tokens[k - 1];
            const std::string& after = tokens[k + 1];
            const bool after_type = (is_ident(before) && !not_names.count(before) && before != "namespace") ||
                                    before == ">" || before == "&" || before == "*";
            if (after_type && (after == "(" || after == "=" || after == ";" || after == "[" || after == "{"))
                names.insert(tok);
        }
    }
    return names;
}

}  // namespace eomgen
