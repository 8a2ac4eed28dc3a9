// Whether text is valid UTF-8 without control characters: the model file's free
// text (titles, doc strings) and a whole URDF file before urdfdom reads it (its XML
// parser, tinyxml, trusts a UTF-8 lead byte and reads past the end of the text after
// one that is cut off).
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

}  // namespace eomgen
