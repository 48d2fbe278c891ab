"""How the engine's LocalCluster starts its workers: fork only a single-threaded client."""

import threading

import pytest

from bioloc.study.engine import StudyError, run_study, worker_start_method


def test_auto_forks_a_single_threaded_process_and_spawns_otherwise(monkeypatch):
    import bioloc.study.engine as engine

    monkeypatch.setattr(engine, "_threads_of_this_process", lambda: 1)
    assert worker_start_method("auto") == "fork"
    monkeypatch.setattr(engine, "_threads_of_this_process", lambda: 3)
    assert worker_start_method("auto") == "spawn"
    monkeypatch.setattr(engine, "_threads_of_this_process", lambda: 0)  # unknown: be safe
    assert worker_start_method("auto") == "spawn"
    for explicit in ("fork", "spawn", "forkserver"):
        assert worker_start_method(explicit) == explicit


def test_this_process_threads_are_counted():
    from bioloc.study.engine import _threads_of_this_process

    before = _threads_of_this_process()
    release = threading.Event()
    t = threading.Thread(target=release.wait)
    t.start()
    try:
        assert _threads_of_this_process() == before + 1
    finally:
        release.set()
        t.join()


def test_a_bad_start_method_is_refused_before_any_work(tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text("cases: [nowhere]\nmethods: [{name: pc, method: posecell}]\n")
    with pytest.raises(StudyError, match="--start-method must be one of"):
        run_study(spec, tmp_path / "out", start_method="vfork")
    assert not (tmp_path / "out").exists()
