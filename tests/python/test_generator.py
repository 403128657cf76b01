# The generator side from Python: the same bytes as `motiongen generate`, old
# model files, banks, repair and the pipeline.
import shutil

import numpy as np
import pytest

import motiongen
from conftest import FIXTURES, cli, cli_json

CLIPS = FIXTURES / "clips"
MODELS = FIXTURES / "models"


@pytest.mark.parametrize("model", ["gen_v1_32a94a0.gen", "gen_v1_ce50f08.gen"])
def test_continuation_equals_the_cli_byte_for_byte(tmp_path, model):
    seed = str(CLIPS / "swing_01.amc")
    cli_out = tmp_path / "cli.amc"
    cli("generate", MODELS / model, "--seed-clip", seed, "--seed-frames", 60, "--frames", 24, "-o", cli_out)
    g = motiongen.Generator.load(str(MODELS / model))
    assert g.style == "swing"
    out = g.continue_(motiongen.load(seed), 24, seed_frames=60)
    assert len(out) == 84
    py_out = tmp_path / "py.amc"
    motiongen.save(out, str(py_out))
    assert py_out.read_bytes() == cli_out.read_bytes()
    # ... and what the build that wrote the model generated.
    old = motiongen.load(str(MODELS / model.replace(".gen", ".generate.amc")), asf=str(CLIPS / "synthetic.asf"))
    np.testing.assert_allclose(out.values, old.values, atol=1e-3)


def test_bank_generate_and_getitem(tmp_path):
    bank_dir = tmp_path / "bank"
    bank_dir.mkdir()
    shutil.copy(MODELS / "gen_v1_ce50f08.gen", bank_dir / "swing.gen")
    bank = motiongen.Bank(str(bank_dir))
    assert bank.styles == ["swing"]
    seed = motiongen.load(str(CLIPS / "swing_01.amc"))
    out = bank.generate(seed, [("swing", 30), ("swing", 10)], seed_frames=60)
    assert len(out) == 100
    cli_out = tmp_path / "cli.amc"
    cli("generate", "--bank", bank_dir, "--styles", "swing:30,swing:10", "--seed-clip", CLIPS / "swing_01.amc",
        "--seed-frames", 60,
        "-o", cli_out)
    motiongen.save(out, str(tmp_path / "py.amc"))
    assert (tmp_path / "py.amc").read_bytes() == cli_out.read_bytes()
    g = bank["swing"]
    del bank  # the generator keeps the bank alive
    assert len(g.continue_(seed, 5)) == len(seed) + 5
    with pytest.raises(KeyError):
        motiongen.Bank(str(bank_dir))["run"]
    with pytest.raises(motiongen.Error, match="no model of style 'run'"):
        motiongen.Bank(str(bank_dir)).generate(seed, [("run", 10)])


def test_repair_fills_only_the_gap(tmp_path):
    g = motiongen.Generator.load(str(MODELS / "gen_v1_ce50f08.gen"))
    clip = motiongen.load(str(CLIPS / "swing_01.amc")).resample(g.fps)
    bone = clip.channel_names[6].split(".")[0]
    fixed = motiongen.repair(g, clip, [bone], 20, 30)
    cols = [i for i, n in enumerate(clip.channel_names) if n.startswith(bone + ".")]
    others = [i for i in range(len(clip.channel_names)) if i not in cols]
    np.testing.assert_array_equal(fixed.values[:, others], clip.values[:, others])
    np.testing.assert_array_equal(fixed.values[:20], clip.values[:20])
    np.testing.assert_array_equal(fixed.values[30:], clip.values[30:])
    assert not np.array_equal(fixed.values[20:30, cols], clip.values[20:30, cols])


def test_run_equals_the_cli(tmp_path):
    bank_dir = tmp_path / "bank"
    bank_dir.mkdir()
    shutil.copy(MODELS / "gen_v1_ce50f08.gen", bank_dir / "swing.gen")
    disc = str(MODELS / "disc_v2_57e4a95.disc")
    clip = str(CLIPS / "query_swing.amc")
    asf = str(CLIPS / "synthetic.asf")
    r = motiongen.run(clip, disc, str(bank_dir), 24, style="swing", asf=asf)
    (want,) = cli_json("run", clip, "--discriminator", disc, "--bank", bank_dir, "--frames", 24, "--style", "swing",
                       "--asf", asf, "-o", tmp_path / "cli.amc", "--json")
    for key in ("style", "accepted", "nearest_style", "votes", "style_generated", "frames_generated"):
        assert r.fields[key] == want[key], key
    motiongen.save(r.output, str(tmp_path / "py.amc"), asf=False)
    assert (tmp_path / "py.amc").read_bytes() == (tmp_path / "cli.amc").read_bytes()
