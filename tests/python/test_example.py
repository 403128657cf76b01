# The ten-line example of docs/python.md runs as written (the data path and the
# two model files it names made here: a discriminator of walks and runs, a tiny
# walk generator).
import os
import re
import subprocess
import sys

from conftest import SOURCE, cli


def test_the_docs_example_runs(data, tmp_path):
    text = (SOURCE / "docs" / "python.md").read_text()
    section = text[text.index("## Ten lines"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    assert len(code.strip().splitlines()) <= 10
    cli("discriminator", "train", "--manifest", data / "MANIFEST.tsv", "--styles", "walk,run", "-o",
        tmp_path / "styles.disc", "--auto", "off", "--threads", "1")
    cli("generator", "train", "--manifest", data / "MANIFEST.tsv", "--style", "walk", "--subjects", "35", "-o",
        tmp_path / "walk.gen", "--hidden", "8", "--layers", "1", "--epochs", "1", "--threads", "1")
    script = tmp_path / "example.py"
    script.write_text(code.replace("../shared/mocap", str(data)))
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert "motiongen.Recognition style='walk'" in r.stdout
    assert (tmp_path / "ltoes.png").stat().st_size > 1000
    import motiongen
    longer = motiongen.load(str(tmp_path / "longer.bvh"))
    assert len(longer) == 358 + 480
