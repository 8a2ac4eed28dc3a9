// Input text inside generated code: a model's title, doc strings and file name in
// comments, names in string literals. Nothing a user typed (or a file name someone
// else chose) may end a comment or a literal, start a line of code, or make the file
// unreadable to its compiler or interpreter; these are the only ways the emitters
// (C++, C, Python, MATLAB/Octave) put free text into code.
//
// Every character that is not printable as it is — a control character (line breaks
// among them), the Unicode line and paragraph separators, the bidirectional
// formatting characters (which make code read differently from how it compiles,
// CVE-2021-42574) and bytes that are not UTF-8 — is shown as an escape (\n, \x1b,
// \u202e), so the text stays readable and its origin recognisable.
#pragma once

#include <string>

namespace eomgen {

enum class CodeLanguage { Cpp, C, Python, Matlab };

/// `text` for a comment of any of the languages (the line comments //, #, %, and
/// C's /* */): white space at either end dropped, one line, unprintable characters
/// escaped, no "*/", no trigraph, and no backslash at its end (before the line
/// break, a backslash continues a C or C++ comment onto the next line).
std::string comment_text(const std::string& text);

/// `text` as a string literal of `language`, quotes included: "..." in C, C++ and
/// Python, '...' in MATLAB (with [... char(10) ...] for a control character). The
/// literal's value is `text` itself, byte for byte, with two exceptions: in Python,
/// whose strings hold characters, a byte that is not UTF-8 becomes the character of
/// its value (U+0080-U+00FF); in MATLAB, whose characters are UTF-16 units but
/// Octave's are bytes, an unprintable character beyond ASCII (U+202E) or a stray byte
/// is shown as its escape, the text \u202e.
std::string string_literal(const std::string& text, CodeLanguage language);

/// Whether `c` is shown as an escape in comments and documents: a control
/// character, U+2028, U+2029, or a bidirectional formatting character.
bool is_unprintable(char32_t c);

/// `text` with each unprintable character and each byte that is not UTF-8 replaced by
/// `escape` of it (the code point; for a stray byte, the byte's value and false).
std::string escape_unprintable(const std::string& text, std::string (*escape)(char32_t value, bool is_character));

/// The escape comment_text uses: \n, \r, \t, \xHH (a control character below U+0080
/// or a stray byte), \uHHHH.
std::string c_style_escape(char32_t value, bool is_character);

/// The escape of documents (LaTeX, HTML): a line break or tab is a space, anything
/// else as c_style_escape.
std::string document_escape(char32_t value, bool is_character);

}  // namespace eomgen
