"""The README's Python session, run verbatim (as a doctest: every output line must match)."""
import doctest
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
README = os.path.join(HERE, "..", "..", "README.md")


def session():
    text = open(README).read()
    m = re.search(r"<!-- python-session -->\n```\n(.*?)```", text, re.S)
    assert m, "the README has no python session block"
    return m.group(1)


def test_readme_session():
    block = session()
    lines = block.splitlines()
    assert lines[0].startswith("PYTHONPATH=build/python /usr/bin/python3"), lines[0]
    src = "\n".join(lines[1:]) + "\n"
    test = doctest.DocTestParser().get_doctest(src, {}, "README", README, 0)
    assert len(test.examples) >= 5
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.failures == 0
