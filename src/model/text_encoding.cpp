#include "model/text_encoding.hpp"

namespace eomgen {

std::optional<Utf8Character> utf8_character(const std::string& s, std::size_t at) {
    if (at >= s.size()) return std::nullopt;
    const unsigned char c = static_cast<unsigned char>(s[at]);
    if (c < 0x80) return Utf8Character{c, 1};
    const std::size_t length = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xc2 && c <= 0xdf ? 2 : 0;
    if (length == 0 || at + length > s.size()) return std::nullopt;
    char32_t code = c & (length == 2 ? 0x1f : length == 3 ? 0x0f : 0x07);
    for (std::size_t k = 1; k < length; ++k) {
        const unsigned char d = static_cast<unsigned char>(s[at + k]);
        if ((d & 0xc0) != 0x80) return std::nullopt;
        code = (code << 6) | (d & 0x3f);
    }
    // No overlong forms, no surrogates, nothing past U+10FFFF.
    if ((length == 3 && (code < 0x800 || (code >= 0xd800 && code <= 0xdfff))) ||
        (length == 4 && (code < 0x10000 || code > 0x10ffff)))
        return std::nullopt;
    return Utf8Character{code, length};
}

bool is_control_character(char32_t c) { return c < 0x20 || (c >= 0x7f && c <= 0x9f); }

std::optional<TextProblem> text_problem(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const std::string where = " at position " + std::to_string(i + 1) + ")";
        const auto character = utf8_character(s, i);
        if (!character) return TextProblem{i, "is not valid UTF-8 (byte " + std::to_string(c) + where};
        const char32_t code = character->code_point;
        if (code < 0x80 && is_control_character(code) && code != '\t' && code != '\n' && code != '\r')
            return TextProblem{i, "has a control character (byte " + std::to_string(c) + where};
        i += character->length;
    }
    return std::nullopt;
}

}  // namespace eomgen
