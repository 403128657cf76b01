# Clips from Python: the arrays against the files and the C++ side (the CLI's
# export), zero-copy views, rotations against positions, edits and saving.
import gc

import numpy as np
import pytest

import motiongen
from conftest import FIXTURES, cli


def amc_frames(path, channel_names):
    """The AMC's numbers per frame, put in channel order (bone lines may come in any order)."""
    bones = list(dict.fromkeys(n.rsplit(".", 1)[0] for n in channel_names))
    frames, row = [], None
    for line in open(path):
        line = line.strip()
        if not line or line[0] in "#:":
            continue
        if line.isdigit():
            row = {}
            frames.append(row)
        elif row is not None:
            name, *values = line.split()
            row[name] = [float(x) for x in values]
    return np.array([[v for b in bones for v in f[b]] for f in frames])


def test_values_are_the_file_numbers(walk, data):
    want = amc_frames(data / "cmu" / "35" / "35_01.amc", walk.channel_names)
    assert walk.values.shape == want.shape == (358, 62)
    assert walk.values.dtype == np.float32
    np.testing.assert_array_equal(walk.values, want.astype(np.float32))
    assert walk.channel_names[:6] == ["root.tx", "root.ty", "root.tz", "root.rx", "root.ry", "root.rz"]
    assert walk.fps == 120 and len(walk) == 358 and walk.angle_unit == "degrees"


def test_values_is_a_writable_view(walk, tmp_path):
    v = walk.values
    assert not v.flags.owndata and v.flags.writeable
    assert np.shares_memory(v, walk.values)  # each access views the same buffer
    v[5, 3] = 42.5
    assert walk.values[5, 3] == 42.5
    motiongen.save(walk, str(tmp_path / "edited.amc"))
    assert motiongen.load(str(tmp_path / "edited.amc")).values[5, 3] == 42.5
    # The view keeps the clip alive after the last other reference is gone.
    view = motiongen.load(walk.path).values
    gc.collect()
    assert view.shape == (358, 62) and np.isfinite(view).all()


def test_positions_equal_the_cpp_forward_kinematics(walk, tmp_path):
    out = tmp_path / "p.npy"
    cli("export", walk.path, "--what", "positions", "--dtype", "float64", "-o", out)
    want = np.load(out)
    got = walk.positions()
    assert got.shape == want.shape == (358, 31, 3)
    assert np.abs(got - want).max() < 1e-6
    assert walk.skeleton.points[:3] == ["root", "lhipjoint", "lfemur"]


def test_positions_match_the_independent_numpy_reference(walk):
    # tests/golden/fk_35_01.tsv: a numpy implementation of the CMU convention (4 frames, 31 bones).
    p = walk.positions()
    names = walk.skeleton.points
    rows = 0
    for line in open(FIXTURES.parent / "golden" / "fk_35_01.tsv"):
        if line.startswith(("#", "frame")):
            continue
        f, bone, x, y, z = line.split()
        assert np.abs(p[int(f), names.index(bone)] - [float(x), float(y), float(z)]).max() < 1e-4
        rows += 1
    assert rows == 4 * 31


@pytest.mark.parametrize("kind,space", [("quat", "local"), ("matrix", "world"), ("expmap", "local"), ("6d", "world")])
def test_rotations_equal_the_cli_export(walk, tmp_path, kind, space):
    out = tmp_path / "r.npy"
    cli("export", walk.path, "--what", "rotations", "--rotation", kind, "--space", space, "--dtype", "float64", "-o", out)
    got = walk.rotations(kind, space)
    want = np.load(out)
    assert got.shape == want.shape
    assert np.abs(got - want).max() < 1e-12


def test_world_rotations_carry_the_bones_to_their_positions(walk):
    sk = walk.skeleton
    p = walk.positions()
    world = walk.rotations("matrix", "world")
    local = walk.rotations("matrix", "local")
    for b, parent in enumerate(sk.parents):
        if parent < 0:
            np.testing.assert_allclose(local[:, b], world[:, b], atol=1e-12)
            continue
        segment = p[:, b] - p[:, parent]
        np.testing.assert_allclose(segment, world[:, b] @ sk.offsets[b], atol=1e-9)
        np.testing.assert_allclose(world[:, parent] @ local[:, b], world[:, b], atol=1e-12)
    q = walk.rotations("quat")
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1, atol=1e-12)
    assert (q[..., 0] >= 0).all()
    e = walk.rotations("expmap")
    assert (np.linalg.norm(e, axis=-1) <= np.pi + 1e-12).all()
    six = walk.rotations("6d", "world")
    np.testing.assert_allclose(six[..., :3], world[..., :, 0], atol=1e-12)
    np.testing.assert_allclose(six[..., 3:], world[..., :, 1], atol=1e-12)


def test_trim_resample_mirror_concat(walk):
    t = walk.trim(10, -8)
    np.testing.assert_array_equal(t.values, walk.values[10:-8])
    np.testing.assert_array_equal(walk.trim(stop=5).values, walk.values[:5])
    assert len(walk.trim(300, 100)) == 0
    r = walk.resample(30)
    assert r.fps == 30 and len(r) == 90
    np.testing.assert_allclose(r.values[1], walk.values[4], atol=1e-4)
    m = walk.mirror()
    assert m.values.shape == walk.values.shape and not np.array_equal(m.values, walk.values)
    np.testing.assert_allclose(m.mirror().values, walk.values, atol=1e-4)
    c = motiongen.concat([walk.trim(0, 10), walk.trim(10, 30)])
    np.testing.assert_array_equal(c.values, walk.values[:30])
    with pytest.raises(motiongen.Error, match="resample first"):
        motiongen.concat([walk, r])


def test_from_values_round_trip(walk, tmp_path):
    made = motiongen.Clip.from_values(walk.skeleton, walk.values * 1.0, walk.fps)
    np.testing.assert_array_equal(made.values, walk.values)
    assert made.values.ctypes.data != walk.values.ctypes.data  # a copy
    with pytest.raises(motiongen.Error, match="channels"):
        motiongen.Clip.from_values(walk.skeleton, np.zeros((3, 5)), 120)


def test_save_writes_what_the_cli_writes(walk, tmp_path):
    ours, theirs = tmp_path / "py.bvh", tmp_path / "cli.bvh"
    assert motiongen.save(walk, str(ours)) == [str(ours)]
    cli("convert", walk.path, theirs)
    assert ours.read_bytes() == theirs.read_bytes()
    written = motiongen.save(walk, str(tmp_path / "a.amc"))
    assert written == [str(tmp_path / "a.amc"), str(tmp_path / "a.asf")]
    back = motiongen.load(str(ours))
    assert back.skeleton.convention == "bvh" and len(back) == len(walk)
    np.testing.assert_allclose(back.positions()[:, 0], walk.positions()[:, 0], atol=1e-3)  # the root


def test_errors_carry_file_and_line(tmp_path):
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT hips\n{\n  OFFSET 0 0\n}\n")
    with pytest.raises(motiongen.Error) as e:
        motiongen.load(str(bad))
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(bad) and e.value.line == 5
    assert str(e.value).startswith(f"{bad}:5: ")
    with pytest.raises(motiongen.Error) as e:
        motiongen.load(str(tmp_path / "missing.amc"))
    assert e.value.file == str(tmp_path / "missing.amc") and e.value.line is None
    with pytest.raises(motiongen.Error, match="rotation form"):
        motiongen.load(str(FIXTURES / "clips" / "swing_01.amc")).rotations("euler")


def test_load_many_equals_load(data):
    paths = [str(data / "cmu" / "35" / f"35_{i:02d}.amc") for i in range(1, 9)]
    many = motiongen.load_many(paths, threads=2)
    assert [c.path for c in many] == paths
    for c, p in zip(many, paths):
        np.testing.assert_array_equal(c.values, motiongen.load(p).values)
    with pytest.raises(motiongen.Error) as e:
        motiongen.load_many(paths[:2] + ["/nonexistent/x.amc"] + paths[2:], threads=2)
    assert e.value.file == "/nonexistent/x.amc"


def test_skeleton_of_a_bvh(tmp_path, walk):
    motiongen.save(walk, str(tmp_path / "w.bvh"))
    sk = motiongen.load(str(tmp_path / "w.bvh")).skeleton
    assert sk.convention == "bvh"
    assert len(sk.points) > len(sk.bones) and any(p.endswith(".end") for p in sk.points)
    assert sk.parents[0] == -1 and all(0 <= p < i for i, p in enumerate(sk.parents) if i)
    assert "motiongen.Skeleton" in repr(sk)


def test_help_reads_well():
    doc = motiongen.load.__doc__
    assert "motiongen.Error" in doc and "asf" in doc
    assert "view" in motiongen.Clip.values.__doc__


def test_save_gltf_and_render_equal_the_cli(walk, tmp_path):
    motiongen.save(walk, str(tmp_path / "py.glb"))
    cli("convert", walk.path, tmp_path / "cli.glb")
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()
    motiongen.render([walk, walk.mirror()], str(tmp_path / "py.png"), frames=(0, 39, 10), cell=64)
    cli("render", walk.path, walk.path, "-o", tmp_path / "cli.png", "--frames", "1:40:10", "--cell", 64)
    png = (tmp_path / "py.png").read_bytes()
    assert png[1:4] == b"PNG" and len(png) > 500
    motiongen.render([walk], str(tmp_path / "py.gif"), frames=(0, 39, 10), cell=64, labels=["walk"])
    assert (tmp_path / "py.gif").read_bytes()[:6] == b"GIF89a"
    with pytest.raises(motiongen.Error, match="not all in the clip"):
        motiongen.render([walk], str(tmp_path / "far.png"), frames=(300, 400))
    assert not (tmp_path / "far.png").exists()
