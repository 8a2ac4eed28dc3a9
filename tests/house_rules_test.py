#!/usr/bin/env python3
"""House rules that a reader of the source relies on (docs/design.md, "House rules"):
no text of the project cites an issue number or a file that users do not have (the
tracker and the maintainers' notes are not shipped). Fails naming the file and the
line.

usage: house_rules_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

CHECKED = ["src", "include", "tests", "templates", "docs", "scripts", "bench", "cmake", ".ci"]
TOP_FILES = ["README.md", "CMakeLists.txt"]
# Third-party text kept unchanged (published robot descriptions, fuzz inputs).
SKIPPED = ["tests/urdf/published", "tests/fuzz/corpus"]
SUFFIXES = {".cpp", ".hpp", ".h", ".in", ".md", ".txt", ".cmake", ".sh", ".py", ".yaml", ".urdf", ".xml", ""}
RULES = [
    (re.compile(r"\b[Ii]ssues? #?\d+\b"), "cites an issue number (say what the code does and why instead)"),
    (re.compile(r"\.\./shared\b|\bcontract\.md\b"), "points to a file users do not have"),
]
# Rules for the tests' and benchmarks' C++ only: a tolerance check must fail on a NaN.
# std::max(worst, e) keeps `worst` when e is NaN (every comparison with NaN is false)
# and Eigen's maxCoeff() of an error drops a NaN likewise, so an all-NaN result would
# pass: accumulate with test::worst_of and compare with test::rel_err or test::close
# (tests/support/compare.hpp), which map a NaN to +inf.
TEST_RULES = [
    (re.compile(r"\b(\w+) = std::max\(\1,"), "accumulates with std::max, which drops a NaN (use test::worst_of)"),
    (re.compile(r"\([^()]*-[^()]*\)(\.cwiseAbs\(\))?\.maxCoeff\(\)"),
     "an error's maxCoeff() drops a NaN (use test::rel_err or test::close)"),
]
# One naming style for tests: Google Test's suites and tests in CamelCase, without
# underscores (which Google Test reserves: a name with one can collide with another
# once the suite's and the test's are joined), named for what they establish.
TEST_RULES.append((re.compile(r"\b(?:TEST|TEST_P|TEST_F|TYPED_TEST)\(\s*(?:\w*_\w*|[a-z]\w*)\s*,"
                              r"|\b(?:TEST|TEST_P|TEST_F|TYPED_TEST)\(\s*\w+\s*,\s*(?:\w*_\w*|[a-z]\w*)\s*\)"
                              r"|\bINSTANTIATE_TEST_SUITE_P\(\s*(?:\w*_\w*|[a-z]\w*)\s*,"),
                   "a test or suite name not in CamelCase (no underscores)"))
TEST_RULE_DIRS = ["tests/", "bench/"]
TEST_RULE_SUFFIXES = {".cpp", ".hpp"}
# Where std::max's NaN behaviour is itself the subject (the NaN-safe helpers and their test).
TEST_RULE_EXEMPT = ["tests/support/compare.cpp", "tests/compare_test.cpp"]


# No function in src/ longer than about 120 lines: one function per step of an
# algorithm, named for it. A function is found by its head (a line ending in ") {",
# "const {", an initializer list's "{", at the indentation of a namespace's or a
# class's members: 0 or 4 spaces) and ends at the next "}" at the head's
# indentation; control statements and lambdas assigned to a variable are not heads.
FUNCTION_LINES = 120
HEAD_END = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>&*, ()]+)?\s*\{\s*$|^\s*:\s.*\{\s*$")
STATEMENT_END = re.compile(r"[;{}]\s*$|^\s*$|^\s*//|^\s*#|^\s*(public|private|protected):")
NOT_A_HEAD = re.compile(r"^\s*(if|for|while|switch|else|do|namespace|struct|class|enum|return|case)\b")


def long_functions(rel: str, lines: list) -> list:
    problems = []
    i = 0
    while i < len(lines):
        if HEAD_END.search(lines[i]):
            start = i
            while start > 0 and not STATEMENT_END.search(lines[start - 1]):
                start -= 1
            head = re.match(r"^( {0,4})[A-Za-z_~]", lines[start])
            if head and not NOT_A_HEAD.match(lines[start]) and not re.search(r"=\s*\[", " ".join(lines[start:i + 1])):
                end = i + 1
                while end < len(lines) and not re.match("^" + head.group(1) + r"\}", lines[end]):
                    end += 1
                length = end - start + 1
                if length > FUNCTION_LINES:
                    problems.append(f"{rel}:{start + 1}: a function of {length} lines (at most {FUNCTION_LINES}: "
                                    f"split it into named steps): {lines[start].strip()[:80]}")
                i = end
        i += 1
    return problems


def problems_of(source_dir: str) -> list:
    root = pathlib.Path(source_dir)
    paths = [root / f for f in TOP_FILES if (root / f).is_file()]
    for d in CHECKED:
        if (root / d).is_dir():
            paths += [p for p in sorted((root / d).rglob("*")) if p.is_file()]
    problems = []
    for path in paths:
        rel = path.relative_to(root).as_posix()
        if any(rel.startswith(s) for s in SKIPPED) or path.suffix not in SUFFIXES or rel == "tests/house_rules_test.py":
            continue
        try:
            lines = path.read_text(encoding="utf-8").splitlines()
        except UnicodeDecodeError:
            continue
        if rel.startswith("src/") and path.suffix in {".cpp", ".hpp"}:
            problems += long_functions(rel, lines)
        rules = RULES
        if (any(rel.startswith(d) for d in TEST_RULE_DIRS) and path.suffix in TEST_RULE_SUFFIXES
                and rel not in TEST_RULE_EXEMPT):
            rules = RULES + TEST_RULES
        for number, line in enumerate(lines, 1):
            for pattern, what in rules:
                if pattern.search(line):
                    problems.append(f"{rel}:{number}: {what}: {line.strip()[:100]}")
    return problems


def self_test() -> None:
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        (pathlib.Path(d) / "src").mkdir()
        (pathlib.Path(d) / "src" / "a.cpp").write_text("// fine\n// the race of issue 31\n// see ../shared/x\n")
        found = problems_of(d)
        assert len(found) == 2 and found[0].startswith("src/a.cpp:2:") and found[1].startswith("src/a.cpp:3:"), found
        (pathlib.Path(d) / "src" / "a.cpp").write_text("worst = std::max(worst, e);\n")
        (pathlib.Path(d) / "tests").mkdir()
        (pathlib.Path(d) / "tests" / "t.cpp").write_text(
            "worst = std::max(worst, e);\nworst = test::worst_of(worst, e);\n"
            "const double s = std::max(1.0, b.norm());\nerr = (a - b).cwiseAbs().maxCoeff();\n"
            "TEST(Suite, NamedForWhatItShows) {\nTEST(snake_suite, Name) {\nTEST_P(Suite, snake_name) {\n"
            "INSTANTIATE_TEST_SUITE_P(lower, Suite, x);\n")
        found = problems_of(d)
        assert [f.split(":")[:2] for f in found] == [["tests/t.cpp", n] for n in ["1", "4", "6", "7", "8"]], found
        body = "".join(f"    x += {k};\n" for k in range(125))
        (pathlib.Path(d) / "tests" / "t.cpp").write_text("")
        (pathlib.Path(d) / "src" / "a.cpp").write_text(
            "namespace a {\n\nint long_one(int x,\n             int y) {\n" + body + "    return x;\n}\n\n"
            "struct S {\n    S() : x_(0) {}\n    int short_one() const {\n        if (x_) {\n            return 1;\n"
            "        }\n        return 0;\n    }\n    int x_;\n};\n\n}  // namespace a\n")
        found = problems_of(d)
        assert len(found) == 1 and found[0].startswith("src/a.cpp:3: a function of 129 lines"), found


if __name__ == "__main__":
    sys.path.insert(0, str(pathlib.Path(__file__).parent))
    from rule_check import run
    sys.exit(run(self_test, problems_of, sys.argv[1], "house rules: {count} line(s) against them", "house rules: kept"))
