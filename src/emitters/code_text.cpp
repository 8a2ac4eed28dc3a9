#include "emitters/code_text.hpp"

#include <cstdio>
#include <vector>

#include "model/text_encoding.hpp"

namespace eomgen {

bool is_unprintable(char32_t c) {
    return is_control_character(c) || c == 0x2028 || c == 0x2029 || (c >= 0x202a && c <= 0x202e) ||
           (c >= 0x2066 && c <= 0x2069) || c == 0x200e || c == 0x200f || c == 0x061c || c == 0xfeff;
}

std::string escape_unprintable(const std::string& text, std::string (*escape)(char32_t, bool)) {
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size();) {
        const auto c = utf8_character(text, i);
        if (!c) {
            out += escape(static_cast<unsigned char>(text[i]), false);
            ++i;
            continue;
        }
        if (is_unprintable(c->code_point))
            out += escape(c->code_point, true);
        else
            out.append(text, i, c->length);
        i += c->length;
    }
    return out;
}

std::string c_style_escape(char32_t value, bool is_character) {
    if (is_character && value == '\n') return "\\n";
    if (is_character && value == '\r') return "\\r";
    if (is_character && value == '\t') return "\\t";
    char buf[16];
    if (!is_character || value < 0x80)
        std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(value));
    else
        std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(value));
    return buf;
}

std::string document_escape(char32_t value, bool is_character) {
    if (is_character && (value == '\n' || value == '\r' || value == '\t')) return " ";
    return c_style_escape(value, is_character);
}

namespace {

void replace_every(std::string& s, const std::string& from, const std::string& to) {
    // Resumes inside the replacement, so that "???" loses every "??".
    for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size() - 1) s.replace(at, from.size(), to);
}

// The octal escape of a byte (three digits: unlike \x, it cannot run on into the
// digits that follow).
std::string octal(unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned>(c));
    return buf;
}

}  // namespace

std::string comment_text(const std::string& text) {
    // (a YAML block scalar's final line break is no part of the text to show)
    const size_t first = text.find_first_not_of(" \t\r\n"), last = text.find_last_not_of(" \t\r\n");
    std::string out = first == std::string::npos ? "" : escape_unprintable(text.substr(first, last - first + 1), c_style_escape);
    // "*/" ends a C comment; "??/" is a backslash where trigraphs are read (C99).
    replace_every(out, "*/", "* /");
    replace_every(out, "??", "? ?");
    while (!out.empty() && (out.back() == '\\' || out.back() == ' ')) out.pop_back();
    return out;
}

std::string string_literal(const std::string& text, CodeLanguage language) {
    // Each character (or stray byte) as the literal writes it; `plain` where as it is.
    struct Piece {
        std::string text;
        bool plain;
    };
    std::vector<Piece> pieces;
    for (size_t i = 0; i < text.size();) {
        const auto c = utf8_character(text, i);
        const size_t n = c ? c->length : 1;
        const char32_t value = c ? c->code_point : static_cast<unsigned char>(text[i]);
        std::string as_is = text.substr(i, n), escaped;
        if (!c || is_unprintable(value)) {
            if (language == CodeLanguage::Matlab && c && value < 0x80)
                escaped = "char(" + std::to_string(static_cast<unsigned long>(value)) + ")";
            else if (language == CodeLanguage::Matlab)
                as_is = c_style_escape(value, c.has_value());  // shown: see string_literal's doc
            else if (language == CodeLanguage::Python)
                escaped = c_style_escape(value, c.has_value());
            else
                for (char b : as_is) escaped += octal(static_cast<unsigned char>(b));
        } else if (language == CodeLanguage::Matlab) {
            if (value == '\'') as_is = "''";
        } else if (value == '"' || value == '\\') {
            as_is = "\\" + as_is;
        } else if (value == '?' && language != CodeLanguage::Python && i + 1 < text.size() && text[i + 1] == '?') {
            as_is = "?\\";  // ?\? : no trigraph
        }
        pieces.push_back(escaped.empty() ? Piece{as_is, true} : Piece{escaped, false});
        i += n;
    }
    if (language != CodeLanguage::Matlab) {
        std::string out = "\"";
        for (const Piece& p : pieces) out += p.text;
        return out + "\"";
    }
    // A MATLAB character vector holds no escapes: what it cannot hold is joined in,
    // ['a' char(10) 'b'].
    std::string out;
    bool open = false, joined = false;
    for (const Piece& p : pieces) {
        if (p.plain && !open) out += out.empty() ? "'" : " '";
        if (!p.plain) {
            out += std::string(open ? "'" : "") + (out.empty() ? "" : " ") + p.text;
            joined = true;
        } else {
            out += p.text;
        }
        open = p.plain;
    }
    if (open) out += "'";
    if (out.empty()) return "''";
    return joined ? "[" + out + "]" : out;
}

}  // namespace eomgen
