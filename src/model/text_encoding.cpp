#include "model/text_encoding.hpp"

namespace eomgen {

std::optional<TextProblem> text_problem(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const std::string where = " at position " + std::to_string(i + 1) + ")";
        if (c < 0x80) {
            if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
                return TextProblem{i, "has a control character (byte " + std::to_string(c) + where};
            ++i;
            continue;
        }
        const int length = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xc2 && c <= 0xdf ? 2 : 0;
        bool ok = length > 0 && i + static_cast<size_t>(length) <= s.size();
        for (int k = 1; ok && k < length; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
        if (ok && length == 3) {  // no overlong forms, no surrogates
            const unsigned char d = static_cast<unsigned char>(s[i + 1]);
            ok = !(c == 0xe0 && d < 0xa0) && !(c == 0xed && d >= 0xa0);
        }
        if (ok && length == 4) {
            const unsigned char d = static_cast<unsigned char>(s[i + 1]);
            ok = !(c == 0xf0 && d < 0x90) && !(c == 0xf4 && d >= 0x90);
        }
        if (!ok) return TextProblem{i, "is not valid UTF-8 (byte " + std::to_string(c) + where};
        i += static_cast<size_t>(length);
    }
    return std::nullopt;
}

}  // namespace eomgen
