# The discriminator from Python: the same answers as `motiongen recognize`, for a
# model file of an older version and for one trained from Python.
import pytest

import motiongen
from conftest import FIXTURES, cli_json

CLIPS = FIXTURES / "clips"
STYLES = ("swing", "march", "wave")
ASF = str(CLIPS / "synthetic.asf")  # the query clips are not in the clips' manifest


def test_recognition_equals_the_cli(tmp_path):
    model = FIXTURES / "models" / "disc_v2_57e4a95.disc"
    d = motiongen.Discriminator.load(str(model))
    assert d.styles == list(STYLES)
    for name in ("query_march.amc", "query_swing.amc", "wave_02.amc"):
        path = str(CLIPS / name)
        (want,) = cli_json("recognize", model, path, "--json", "--asf", ASF)
        got = d.recognize(motiongen.load(path, asf=ASF))
        assert got.fields == want
        assert got.style == want["style"] and got.votes == want["votes"]
        (paper,) = cli_json("recognize", model, path, "--json", "--rule", "paper", "--asf", ASF)
        assert d.recognize(motiongen.load(path, asf=ASF), rule="paper").fields == paper


def test_train_from_python(tmp_path):
    names = [f"{s}_0{i}" for s in STYLES for i in (1, 2, 3)]
    clips = motiongen.load_many([str(CLIPS / f"{n}.amc") for n in names], threads=2)
    labels = [n.split("_")[0] for n in names]
    d = motiongen.Discriminator.train(clips, labels, trials=names, subjects=[n[-2:] for n in names],
                                      settings={"window": 60, "stride": 30, "templates_per_style": 1})
    assert d.styles == list(STYLES) and d.settings["window"] == 60
    assert d.recognize(motiongen.load(str(CLIPS / "query_march.amc"), asf=ASF)).nearest_style == "march"
    path = tmp_path / "py.disc"
    d.save(str(path))
    query = str(CLIPS / "query_swing.amc")
    (want,) = cli_json("recognize", path, query, "--json", "--asf", ASF)
    assert motiongen.Discriminator.load(str(path)).recognize(motiongen.load(query, asf=ASF)).fields == want
    assert want["nearest_style"] == "swing"
    with pytest.raises(motiongen.Error, match="unknown discriminator setting 'windw'"):
        motiongen.Discriminator.train(clips, labels, settings={"windw": 60})
    with pytest.raises(motiongen.Error, match="labels"):
        motiongen.Discriminator.train(clips, labels[:-1])


def test_a_model_that_is_not_one(tmp_path):
    bad = tmp_path / "x.disc"
    bad.write_bytes(b"not a model")
    with pytest.raises(motiongen.Error) as e:
        motiongen.Discriminator.load(str(bad))
    assert e.value.file == str(bad)


def test_a_recognizer_file_equals_the_cli():
    model = FIXTURES / "models" / "recog_v1_487a0bc.recog"
    r = motiongen.Recognizer.load(str(model))
    assert r.styles == list(STYLES)
    for name in ("query_march.amc", "query_swing.amc"):
        path = str(CLIPS / name)
        (want,) = cli_json("recognize", model, path, "--json", "--asf", ASF)
        got = r.recognize(motiongen.load(path, asf=ASF))
        assert got.fields == want
        assert got.method == want["method"] and got.nearest_style == want["nearest_style"]
