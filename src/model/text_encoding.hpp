// UTF-8 text: whether a text is valid UTF-8 without control characters (the model
// file's free text, titles and doc strings, and a whole URDF file before urdfdom
// reads it: its XML parser, tinyxml, trusts a UTF-8 lead byte and reads past the
// end of the text after one that is cut off), and the decoding of one character,
// which the emitters use to show what they cannot print as it is (emitters/code_text.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace eomgen {

struct TextProblem {
    std::size_t offset;  // of the offending byte
    std::string what;    // "is not valid UTF-8 (byte 228 at position 1923)", ...
};

/// Why `s` is not valid UTF-8 text without control characters (tabs and line breaks
/// allowed), or none.
std::optional<TextProblem> text_problem(const std::string& s);

/// The character of `s` that starts at byte `at` and its length in bytes, or none
/// where the bytes there are not valid UTF-8 (a stray continuation byte, a lead byte
/// cut off or of no sequence, an overlong form, a surrogate, beyond U+10FFFF).
struct Utf8Character {
    char32_t code_point;
    std::size_t length;
};
std::optional<Utf8Character> utf8_character(const std::string& s, std::size_t at);

/// Whether `c` is a control character: C0 (below U+0020), DEL, C1 (U+0080-U+009F).
bool is_control_character(char32_t c);

}  // namespace eomgen
