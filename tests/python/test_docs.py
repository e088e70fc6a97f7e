# Runs the Python code blocks of docs/python.md as written, in order, in one
# namespace, from a temporary copy of the examples (the page runs them from
# the top of the source tree), so that the documentation cannot go stale.
import re
import shutil

from conftest import EXAMPLES, SOURCE_DIR

PAGE = SOURCE_DIR / "docs" / "python.md"


def python_blocks(text):
    return re.findall(r"^```python\n(.*?)^```$", text, flags=re.S | re.M)


def test_python_md_runs_as_written(tmp_path, monkeypatch, capsys):
    blocks = python_blocks(PAGE.read_text())
    assert len(blocks) >= 5
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__docs__"}
    for number, block in enumerate(blocks, 1):
        exec(compile(block, f"{PAGE.name} block {number}", "exec"), namespace)
    # What the example says it writes is there, and nothing else beside the copy.
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "examples", "pendulum-d-retrained.data", "pendulum-d-retrained.xml", "sprinkler.data", "sprinkler.xml"]
    assert capsys.readouterr().out
