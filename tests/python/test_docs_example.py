"""The example of docs/python.md runs as it stands (its first python block), in a scratch folder."""
import os
import re
import runpy

from conftest import SOURCE_DIR


def test_the_docs_example_runs(tmp_path, capsys, monkeypatch):
    with open(os.path.join(SOURCE_DIR, "docs", "python.md")) as f:
        block = re.search(r"```python\n(.*?)```", f.read(), re.S).group(1)
    script = tmp_path / "example.py"
    script.write_text(block)
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(script), run_name="__main__")
    out = capsys.readouterr().out
    print(out)
    assert "iteration 000, E=" in out and "<sparsedg.Result: dg, K = 3, 12 frames, 105 vertices>" in out
    assert (tmp_path / "strip.h5").exists()
