// libFuzzer harness: bytes as a file name, title or doc string in generated code
// (emitters/code_text.hpp). What comment_text returns can end no comment and start no
// line (no line break, no "*/", no "??", no backslash at its end, valid UTF-8 with
// nothing unprintable); each string literal is one line, quoted, and ends where it
// should. A violation aborts: a finding.
// Build and run: tests/fuzz/run_fuzzers.sh.
#include <cstdlib>
#include <string>

#include "emitters/code_text.hpp"
#include "model/text_encoding.hpp"

namespace {

void require(bool ok) {
    if (!ok) std::abort();
}

// Valid UTF-8 of printable characters only.
bool printable(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const auto c = eomgen::utf8_character(s, i);
        if (!c || eomgen::is_unprintable(c->code_point)) return false;
        i += c->length;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using eomgen::CodeLanguage;
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::string comment = eomgen::comment_text(text);
    require(printable(comment));
    require(comment.find("*/") == std::string::npos && comment.find("??") == std::string::npos);
    require(comment.empty() || (comment.back() != '\\' && comment.back() != ' '));
    for (CodeLanguage l : {CodeLanguage::C, CodeLanguage::Cpp, CodeLanguage::Python}) {
        const std::string lit = eomgen::string_literal(text, l);
        require(printable(lit) && lit.size() >= 2 && lit.front() == '"' && lit.back() == '"');
        // The closing quote is the only unescaped one: every '"' inside follows an odd
        // run of backslashes.
        for (size_t i = 1; i + 1 < lit.size(); ++i) {
            if (lit[i] != '"') continue;
            size_t run = 0;
            while (run < i && lit[i - 1 - run] == '\\') ++run;
            require(run % 2 == 1);
        }
        size_t run = 0;
        while (run + 1 < lit.size() && lit[lit.size() - 2 - run] == '\\') ++run;
        require(run % 2 == 0);
        if (l != CodeLanguage::Python) require(lit.find("??") == std::string::npos);
    }
    const std::string m = eomgen::string_literal(text, CodeLanguage::Matlab);
    require(printable(m) && !m.empty());
    return 0;
}
