"""The frame of the source-rule tests (layer_rule_test.py, house_rules_test.py): the
check's own self-test first, then every problem on stderr and exit status 1, or the
all-clear on stdout and 0."""
import sys


def run(self_test, problems_of, source_dir: str, failed: str, kept: str) -> int:
    self_test()
    problems = problems_of(source_dir)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(failed.format(count=len(problems)), file=sys.stderr)
        return 1
    print(kept)
    return 0
