"""bioloc.InputError and bioloc.ConfigError: the right classes, naming the file."""

import pytest

import bioloc


def test_error_classes():
    assert issubclass(bioloc.InputError, ValueError)
    assert issubclass(bioloc.ConfigError, ValueError)


def test_missing_map(tmp_path):
    path = tmp_path / "missing.yaml"
    with pytest.raises(bioloc.InputError, match="missing.yaml"):
        bioloc.Map.load(path)


def test_bad_map_yaml(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("image: nowhere.pgm\nresolution: -1\n")
    with pytest.raises(bioloc.InputError, match="bad.yaml"):
        bioloc.Map.load(path)


def test_band_for_ros_map(case_dir):
    with pytest.raises(bioloc.InputError, match="map.yaml"):
        bioloc.Map.load(case_dir / "map.yaml", z_min=0.1, z_max=1.0)


def test_bad_log_line(tmp_path):
    path = tmp_path / "bad.log"
    path.write_text("FLASER 3 1.0 oops\n")
    with pytest.raises(bioloc.InputError, match=r"bad\.log:1:"):
        bioloc.read_log(path)


def test_missing_log(case_dir, tmp_path):
    m = bioloc.Map.load(case_dir / "map.yaml")
    with pytest.raises(bioloc.InputError, match="nothere.log"):
        bioloc.localize_log(m, tmp_path / "nothere.log", initial_pose=(14.25, 4.95, 2.36))


def test_unknown_method_and_preset(case_dir):
    m = bioloc.Map.load(case_dir / "map.yaml")
    with pytest.raises(bioloc.ConfigError, match="nope"):
        bioloc.Localizer(m, method="nope")
    with pytest.raises(bioloc.ConfigError, match="nope"):
        bioloc.Localizer(m, preset="nope")


def test_config_dict_errors(case_dir):
    m = bioloc.Map.load(case_dir / "map.yaml")
    with pytest.raises(bioloc.InputError, match=r"^config:\d+: .*bogus"):
        bioloc.Localizer(m, config={"posecell": {"bogus": 1}})


def test_config_yaml_file_errors(case_dir, tmp_path):
    m = bioloc.Map.load(case_dir / "map.yaml")
    path = tmp_path / "params.yaml"
    path.write_text("mcl:\n  bogus: 3\n")
    with pytest.raises(bioloc.InputError, match=r"params\.yaml:2"):
        bioloc.Localizer(m, method="mcl", config=path)


def test_bad_initial_pose(case_dir):
    m = bioloc.Map.load(case_dir / "map.yaml")
    with pytest.raises(bioloc.ConfigError):
        bioloc.localize_log(m, case_dir / "run.log", initial_pose=(float("nan"), 0.0, 0.0))
