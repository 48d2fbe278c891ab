"""bioloc.Map: loading a ROS map and its occupancy in the PGM's values and orientation."""

import numpy as np

import bioloc


def read_pgm(path):
    """A binary (P5) 8-bit PGM as a numpy array, row 0 at the top."""
    data = path.read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b"P5" and int(fields[3]) < 256
    width, height = int(fields[1]), int(fields[2])
    return np.frombuffer(data[pos + 1:pos + 1 + width * height], np.uint8).reshape(height, width)


def test_load_ros_map(case_dir):
    m = bioloc.Map.load(case_dir / "map.yaml")
    assert m.resolution == 0.05
    assert m.origin == (-0.3, -0.35)
    pgm = read_pgm(case_dir / "map.pgm")
    assert m.shape == pgm.shape
    occ = m.occupancy
    assert occ.dtype == np.uint8 and occ.shape == m.shape
    assert set(np.unique(occ)) <= {0, 205, 254}
    assert (occ == 254).any() and (occ == 0).any()
    # A trinary map written by saveRosMap reads back to the same pixels.
    np.testing.assert_array_equal(occ, pgm)


def test_load_accepts_str(case_dir):
    assert bioloc.Map.load(str(case_dir / "map.yaml")).shape == read_pgm(case_dir / "map.pgm").shape


def test_docstrings():
    for name in bioloc.__all__:
        obj = getattr(bioloc, name)
        if name != "TRAJECTORY_DTYPE":
            assert obj.__doc__, name
    for name in ("load", "resolution", "origin", "shape", "occupancy"):
        assert getattr(bioloc.Map, name).__doc__, name
    for name in ("initialize", "initialize_global", "update", "estimate", "gate"):
        assert getattr(bioloc.Localizer, name).__doc__, name
