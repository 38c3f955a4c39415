"""The README's Python example runs as written (in a scratch folder)."""
import pathlib
import re

import greenpack  # noqa: F401  (the example imports it; this marks the case as needing the module)

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)
    assert len(blocks) == 1
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], str(README), "exec"), {})
    assert (tmp_path / "response.xyz").exists()
    printed = capsys.readouterr().out.split("\n")
    assert printed[0].startswith("236 ")  # N = 4 * 4^3 - 20
