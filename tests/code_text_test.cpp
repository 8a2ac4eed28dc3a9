// Input text inside generated code and documents (emitters/code_text.hpp): no title,
// doc string or file name can end a comment or a literal, start a line of code or
// markup, or make a file unreadable, in any emitter. Unit tests of the
// escapes, then every output of `eomgen derive` for a model whose file name, title
// and doc strings hold newlines, comment terminators, quotes, backslashes, trigraphs,
// markup and bidirectional overrides: each compiled, imported, run or typeset by its
// real consumer, which would run or stop at the payload had it got through.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "emitters/code_text.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace {

using eomgen::CodeLanguage;
using eomgen::comment_text;
using eomgen::string_literal;

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size()) ++n;
    return n;
}

}  // namespace

TEST(CodeText, CommentTextIsOneLineWithEscapes) {
    EXPECT_EQ(comment_text("plain text, π"), "plain text, π");
    EXPECT_EQ(comment_text("a\nb\rc\td"), "a\\nb\\rc\\td");
    EXPECT_EQ(comment_text("  a folded doc\n"), "a folded doc");
    EXPECT_EQ(comment_text(std::string("nul\0x", 5)), "nul\\x00x");
    EXPECT_EQ(comment_text("esc\x1b[31m"), "esc\\x1b[31m");
    EXPECT_EQ(comment_text("bad \xff byte"), "bad \\xff byte");
    EXPECT_EQ(comment_text("cut \xe2\x82"), "cut \\xe2\\x82");
    EXPECT_EQ(comment_text("rlo \xe2\x80\xae here"), "rlo \\u202e here");
    EXPECT_EQ(comment_text("line\xe2\x80\xa8sep"), "line\\u2028sep");
    EXPECT_EQ(comment_text("nel\xc2\x85"), "nel\\u0085");
}

TEST(CodeText, CommentTextEndsNoCommentAndContinuesNone) {
    EXPECT_EQ(comment_text("a */ b"), "a * / b");
    EXPECT_EQ(comment_text("**/"), "** /");
    EXPECT_EQ(comment_text("ends in a backslash\\"), "ends in a backslash");
    EXPECT_EQ(comment_text("backslash and spaces\\ \\  "), "backslash and spaces");
    EXPECT_EQ(comment_text("trigraph ?\?/"), "trigraph ? ?/");
    EXPECT_EQ(comment_text("?\?\?/"), "? ? ?/");
    EXPECT_EQ(comment_text("a\\\nb"), "a\\\\nb");
    for (const std::string s : {"?\?/", "x?\?/", "?\?\?", "\\\\", "*/*/", "?\\"}) {
        const std::string out = comment_text(s);
        EXPECT_EQ(out.find("?\?"), std::string::npos) << s;
        EXPECT_EQ(out.find("*/"), std::string::npos) << s;
        EXPECT_TRUE(out.empty() || out.back() != '\\') << s;
    }
}

TEST(CodeText, StringLiteralsOfCAndCpp) {
    for (CodeLanguage l : {CodeLanguage::C, CodeLanguage::Cpp}) {
        EXPECT_EQ(string_literal("link1", l), "\"link1\"");
        EXPECT_EQ(string_literal("a\"b\\c", l), "\"a\\\"b\\\\c\"");
        EXPECT_EQ(string_literal("a\nb", l), "\"a\\012b\"");
        // Octal, three digits: a digit after the escape stays a digit.
        EXPECT_EQ(string_literal("\x01" "2", l), "\"\\0012\"");
        EXPECT_EQ(string_literal("?\?/\"", l), "\"?\\?/\\\"\"");
        EXPECT_EQ(string_literal("π", l), "\"π\"");
        EXPECT_EQ(string_literal("\xe2\x80\xae", l), "\"\\342\\200\\256\"");
        EXPECT_EQ(string_literal("\xff", l), "\"\\377\"");
    }
}

TEST(CodeText, StringLiteralsOfPythonAndMatlab) {
    EXPECT_EQ(string_literal("m1", CodeLanguage::Python), "\"m1\"");
    EXPECT_EQ(string_literal("a\"b\\c\n", CodeLanguage::Python), "\"a\\\"b\\\\c\\n\"");
    EXPECT_EQ(string_literal("?\?/", CodeLanguage::Python), "\"?\?/\"");
    EXPECT_EQ(string_literal("\xe2\x80\xae\xff", CodeLanguage::Python), "\"\\u202e\\xff\"");
    EXPECT_EQ(string_literal("theta1", CodeLanguage::Matlab), "'theta1'");
    EXPECT_EQ(string_literal("it's", CodeLanguage::Matlab), "'it''s'");
    EXPECT_EQ(string_literal("", CodeLanguage::Matlab), "''");
    EXPECT_EQ(string_literal("a\nb", CodeLanguage::Matlab), "['a' char(10) 'b']");
    EXPECT_EQ(string_literal("\n", CodeLanguage::Matlab), "[char(10)]");
    EXPECT_EQ(string_literal("a\xe2\x80\xae\xff", CodeLanguage::Matlab), "'a\\u202e\\xff'");
    EXPECT_EQ(string_literal("\na'", CodeLanguage::Matlab), "[char(10) 'a''']");
}

// What each escape means to the language's own reader: the literals compiled and
// printed by gcc (C99, trigraphs on) and g++, and read by Python and Octave, give the
// text back.
TEST(CodeText, StringLiteralsReadBackByTheirLanguages) {
    const std::string text = "q\"uo\\te ?\?/ ?\?' */ \x01" "7 tab\there \xe2\x80\xae end";
    const std::string dir = eomgen::test::make_temp_dir("eomgen_code_text");
    write(dir + "/expected", text);
    write(dir + "/literal.c", "#include <stdio.h>\nint main(void) { fputs(" + string_literal(text, CodeLanguage::C) +
                                  ", stdout); return 0; }\n");
    write(dir + "/literal.cpp", "#include <cstdio>\nint main() { std::fputs(" + string_literal(text, CodeLanguage::Cpp) +
                                    ", stdout); }\n");
    write(dir + "/literal.py", "import sys\nsys.stdout.buffer.write(" + string_literal(text, CodeLanguage::Python) +
                                   ".encode())\n");
    write(dir + "/literal.m", "fwrite(stdout, unicode2native(" + string_literal(text, CodeLanguage::Matlab) +
                                  ", 'UTF-8'));\n");
    const std::string expected = eomgen::test::read_file(dir + "/expected");
    auto run = [&](const std::string& command) {
        const auto r = eomgen::test::run_command("cd " + dir + " && " + command, false);
        EXPECT_EQ(r.status, 0) << command;
        return r.output;
    };
    run(std::string(EOMGEN_TEST_CC) + " -std=c99 -Wall -Wextra -Wpedantic -Werror -o c literal.c 2>&1");
    EXPECT_EQ(run("./c"), expected);
    run(std::string(EOMGEN_TEST_CXX) + " -std=c++17 -Wall -Wextra -Wpedantic -Werror -o cpp literal.cpp 2>&1");
    EXPECT_EQ(run("./cpp"), expected);
    EXPECT_EQ(run(std::string(EOMGEN_TEST_PYTHON) + " -B literal.py"), expected);
    // (MATLAB's characters are UTF-16 units, Octave's bytes: beyond ASCII, an
    // unprintable character is shown as its escape)
    std::string shown = expected;
    shown.replace(shown.find("\xe2\x80\xae"), 3, "\\u202e");
    EXPECT_EQ(run(std::string(EOMGEN_TEST_OCTAVE) + " --no-gui -q --norc --no-history literal.m"), shown);
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

// A model whose file name, title and doc strings carry a payload for each output:
// a line of C or C++ (#error), of Python (SystemExit), of MATLAB (error), LaTeX that
// ends the document, HTML that opens a script, the documents' old legend marker, a
// template placeholder. Every output is written, then compiled with -Werror, imported,
// run or typeset; each payload would stop that (or show in the text) had it got out
// of its comment, literal or text.
TEST(CodeText, EveryEmitterKeepsHostileTextInItsPlace) {
    const std::string payload =
        "x \\ \" ' */ ?\?/\n#error injected into C or C++\nraise SystemExit(7)\nerror('injected into MATLAB')\n"
        "\\end{document} </code><script>alert(1)</script> @LEGEND@ {{title}} \xe2\x80\xae \\";
    const std::string dir = eomgen::test::make_temp_dir("eomgen_code_text");
    // The file name: anything but '/' (so no */ or ?\?/ there).
    const std::string model =
        dir + "/m \" ' \\ \t\n#error injected\nraise SystemExit(7)\nerror('x')\n<b> \xe2\x80\xae \\.yaml";
    std::string yaml_payload;  // as a YAML double-quoted scalar
    for (char c : payload) {
        if (c == '\n') yaml_payload += "\\n";
        else if (c == '"' || c == '\\') yaml_payload += std::string("\\") + c;
        else yaml_payload += c;
    }
    write(model,
          "name: hostile_text\n"
          "title: \"" + yaml_payload + "\"\n"
          "gravity: [0, -g, 0]\n"
          "parameters:\n"
          "  m1: {value: 1.5, doc: \"" + yaml_payload + "\"}\n"
          "  L1: {value: 0.7, doc: \"" + yaml_payload + "\"}\n"
          "  g: 9.81\n"
          "links:\n"
          "  - name: link1\n"
          "    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}\n"
          "    mass: m1\n"
          "    com: [L1/2, 0, 0]\n"
          "    inertia: {izz: m1*L1^2/12}\n");
    ::setenv("EOMGEN_HOSTILE_MODEL", model.c_str(), 1);
    const auto derived = eomgen::test::run_command(
        "cd " + dir + " && " + eomgen::test::eomgen_binary() +
        " derive -q \"$EOMGEN_HOSTILE_MODEL\" --cpp model.hpp --c model.h --python model_module.py --matlab "
        "hostile.m --latex model.tex --pdf model.pdf --html model.html --json model.json");
    ASSERT_EQ(derived.status, 0) << derived.output;

    // C++ and C: compiled with every warning an error (C99 reads trigraphs).
    write(dir + "/use.cpp", "#include \"model.hpp\"\nint main() { return eom::hostile_text::dof == 1 ? 0 : 1; }\n");
    auto r = eomgen::test::run_command("cd " + dir + " && " + EOMGEN_TEST_CXX + " -std=c++17 -Wall -Wextra -Wpedantic -Werror -I" +
                                       EOMGEN_TEST_EIGEN + " -o use_cpp use.cpp && ./use_cpp");
    EXPECT_EQ(r.status, 0) << r.output;
    write(dir + "/use.c", "#include \"model.h\"\nint main(void) { return hostile_text_dof == 1 ? 0 : 1; }\n");
    r = eomgen::test::run_command("cd " + dir + " && " + EOMGEN_TEST_CC +
                                  " -std=c99 -Wall -Wextra -Wpedantic -Werror -o use_c use.c -lm && ./use_c");
    EXPECT_EQ(r.status, 0) << r.output;
    // Python: imported (a payload line would exit with 7).
    r = eomgen::test::run_command("cd " + dir + " && " + EOMGEN_TEST_PYTHON +
                                  " -B -c 'import model_module as m; print(m.DOF, m.DEFAULT_PARAMETERS[\"m1\"])'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 1.5"), std::string::npos) << r.output;
    // MATLAB/Octave: the function file called.
    r = eomgen::test::run_command("cd " + dir + " && " + EOMGEN_TEST_OCTAVE +
                                  " --no-gui -q --norc --no-history --eval 'eom = hostile(); disp(eom.dof)'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find('1'), std::string::npos) << r.output;
    // No line of any code file begins with a payload line.
    for (const char* file : {"model.hpp", "model.h", "model_module.py", "hostile.m"}) {
        const std::string text = eomgen::test::read_file(dir + "/" + file);
        for (const char* line : {"\n#error", "\nraise SystemExit", "\nerror('injected", "\nerror('x')"})
            EXPECT_EQ(text.find(line), std::string::npos) << file << ": " << line;
        EXPECT_EQ(text.find("\xe2\x80\xae"), std::string::npos) << file << ": a raw bidirectional override";
    }
    // LaTeX: one \end{document}; the PDF was typeset (pdflatex reads the file name too).
    const std::string tex = eomgen::test::read_file(dir + "/model.tex");
    EXPECT_EQ(count(tex, "\\end{document}"), 1u);
    EXPECT_GT(count(tex, "@LEGEND@"), 0u) << "the doc text is shown as written";
    EXPECT_TRUE(std::filesystem::exists(dir + "/model.pdf"));
    // HTML: no element from the text; the doc's marker shown, not replaced.
    const std::string html = eomgen::test::read_file(dir + "/model.html");
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<b>"), std::string::npos);
    EXPECT_GT(count(html, "@LEGEND@"), 0u);
    EXPECT_GT(count(html, "{{title}}"), 0u) << "placeholders in the text are not filled";
    // JSON: well formed.
    nlohmann::json json;
    EXPECT_NO_THROW(json = nlohmann::json::parse(eomgen::test::read_file(dir + "/model.json")));
    EXPECT_EQ(json.value("name", ""), "hostile_text");
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}
