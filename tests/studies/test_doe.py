"""DOE on Dask: determinism, resuming, failed variants, bad input."""

import time

import numpy as np
import pyarrow.parquet as pq
import pytest

from drake_susp.core.errors import UsageError
from drake_susp.studies.doe import EvaluateChunk, MakeDesign, RunDoe
from drake_susp.studies.sensitivity import VariantSweep
from drake_susp.studies.variants import parse_bounds
from drake_susp.suspension.loader import load_suspension

VARY = ["tierod_chassis.z=±5", "lateral_chassis.z=-3:4"]
TRAVEL = np.linspace(-0.04, 0.04, 9)


@pytest.fixture(scope="module")
def spec():
    return load_suspension("five_link")


@pytest.fixture(scope="module")
def scheduler():
    """An in-process Dask cluster, reached by its address like any cluster."""
    from distributed import LocalCluster
    cluster = LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                           dashboard_address=None)
    yield cluster.scheduler_address
    cluster.close()


def test_rows_are_the_variants_sweeps(spec, scheduler, tmp_path):
    """Each row's summaries are those of its variant swept on its own."""
    out = tmp_path / "r.parquet"
    res = RunDoe(spec, VARY, out, samples=24, seed=5, values=TRAVEL, scheduler=scheduler,
                 chunk=7)
    assert (res.rows, res.failed, res.computed, res.reused) == (24, 0, 4, 0)
    t = pq.read_table(out)
    assert list(t["sample"].to_numpy()) == list(range(24))
    variables = [parse_bounds(spec, v)[0] for v in VARY]
    lo = np.array([-5.0, -3.0])
    hi = np.array([5.0, 4.0])
    d = np.column_stack([t[f"d_{v.label}_mm"].to_numpy() for v in variables])
    assert np.all((d >= lo) & (d <= hi))
    # Latin hypercube: one sample per stratum in each variable
    for j in range(2):
        strata = np.floor((d[:, j] - lo[j]) / (hi[j] - lo[j]) * 24).astype(int)
        assert sorted(strata) == list(range(24))
    for k in (0, 13, 23):
        cols, rate = VariantSweep(spec, TRAVEL, "parallel", variables, d[k] * 1e-3,
                                  design_rate=True)
        assert t["toe_deg__max"][k].as_py() == pytest.approx(cols["toe_deg"].max(), abs=1e-12)
        assert t["camber_deg__min"][k].as_py() == pytest.approx(cols["camber_deg"].min(),
                                                               abs=1e-12)
        i0 = 4
        assert t["bump_steer_deg_per_mm__design"][k].as_py() == pytest.approx(
            cols["bump_steer_deg_per_mm"][i0], abs=1e-14)
        # the travel rate of toe at design is the bump steer there (two routes)
        assert t["toe_deg__rate"][k].as_py() == pytest.approx(
            cols["bump_steer_deg_per_mm"][i0], rel=1e-10)


def test_deterministic_and_resumable(spec, scheduler, tmp_path):
    a, b = tmp_path / "a.parquet", tmp_path / "b.parquet"
    RunDoe(spec, VARY, a, samples=20, design="sobol", seed=3, values=TRAVEL,
           scheduler=scheduler, chunk=5)
    # an interrupted run: two chunks written, then resumed
    parts = b.with_name(b.name + ".parts")
    full = pq.read_table(a)
    RunDoe(spec, VARY, b, samples=20, design="sobol", seed=3, values=TRAVEL,
           scheduler=scheduler, chunk=5)
    import shutil
    b.unlink()
    parts.mkdir()
    from drake_susp.studies.doe import _fingerprint
    import json
    fp = _fingerprint(spec, VARY, "sobol", 20, 3, 3, TRAVEL, "parallel", 5)
    (parts / "study.json").write_text(json.dumps({"fingerprint": fp}))
    for s in (0, 10):
        pq.write_table(full.slice(s, 5), parts / f"chunk-{s:09d}.parquet")
    with pytest.raises(UsageError, match="--resume"):
        RunDoe(spec, VARY, b, samples=20, design="sobol", seed=3, values=TRAVEL,
               scheduler=scheduler, chunk=5)
    res = RunDoe(spec, VARY, b, samples=20, design="sobol", seed=3, values=TRAVEL,
                 scheduler=scheduler, chunk=5, resume=True)
    assert (res.computed, res.reused) == (2, 2)
    assert pq.read_table(b).equals(full)
    assert not parts.exists()
    # resuming a finished study computes nothing; another seed is refused
    assert RunDoe(spec, VARY, b, samples=20, design="sobol", seed=3, values=TRAVEL,
                  scheduler=scheduler, chunk=5, resume=True).computed == 0
    with pytest.raises(UsageError, match="different study"):
        RunDoe(spec, VARY, b, samples=20, design="sobol", seed=4, values=TRAVEL,
               scheduler=scheduler, chunk=5, resume=True)
    with pytest.raises(UsageError, match="exists"):
        RunDoe(spec, VARY, b, samples=20, seed=3, values=TRAVEL, scheduler=scheduler)
    shutil.rmtree(tmp_path / "unused", ignore_errors=True)


def test_failed_variant_is_recorded(spec):
    """A tie rod 300 mm longer cannot close at the design ride height: the
    row says so; its neighbour in the chunk is unaffected."""
    variables = [parse_bounds(spec, "tierod.length=-1:300")[0]]
    rows = EvaluateChunk(spec, TRAVEL, "parallel", variables, np.array([[0.0], [0.3]]), 10)
    assert list(rows["status"]) == ["ok", "failed"]
    assert "cannot assemble" in rows["reason"][1] or "close" in rows["reason"][1]
    assert np.isfinite(rows["toe_deg__max"][0]) and np.isnan(rows["toe_deg__max"][1])
    assert list(rows["sample"]) == [10, 11]


def test_bad_input(spec, tmp_path):
    out = tmp_path / "r.parquet"
    with pytest.raises(UsageError, match="unknown hardpoint 'nope'"):
        RunDoe(spec, ["nope.z=±5"], out)
    with pytest.raises(UsageError, match="unknown axis"):
        RunDoe(spec, ["tierod_chassis.w=±5"], out)
    with pytest.raises(UsageError, match="empty design"):
        RunDoe(spec, VARY, out, samples=0)
    with pytest.raises(UsageError, match="empty design"):
        RunDoe(spec, [], out)
    with pytest.raises(UsageError, match="tierod.length: at \\+300 mm the model does not"):
        RunDoe(spec, ["tierod.length=-1:300"], out, values=TRAVEL)
    t0 = time.perf_counter()
    with pytest.raises(UsageError, match="cannot reach a Dask scheduler"):
        RunDoe(spec, VARY, out, samples=4, values=TRAVEL, scheduler="tcp://127.0.0.1:9")
    assert time.perf_counter() - t0 < 10.0
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_designs():
    assert MakeDesign(2, 0, "full", levels=3).shape == (9, 2)
    u = MakeDesign(3, 64, "sobol", seed=1)
    assert u.shape == (64, 3) and np.all((u >= 0) & (u < 1))
    np.testing.assert_array_equal(MakeDesign(3, 10, "lhs", seed=2), MakeDesign(3, 10, "lhs",
                                                                              seed=2))


def test_cli(scheduler, tmp_path, capsys):
    from drake_susp.cli.main import main
    out, fig = tmp_path / "r.parquet", tmp_path / "m.png"
    argv = ["doe", "five_link", "--vary", "tierod_chassis.z=±5", "--vary",
            "lateral_chassis.z=±5", "--samples", "12", "--travel", "-40:40:10", "--out",
            str(out), "--scheduler", scheduler, "--chunk", "4", "--plot", str(fig), "--quiet"]
    assert main(argv) == 0
    assert "12 variants" in capsys.readouterr().out
    assert pq.read_table(out).num_rows == 12 and fig.stat().st_size > 1000
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "exists; give --resume" in err and "Traceback" not in err
    assert main(argv + ["--resume"]) == 0
    assert "0 chunk(s) computed, 3 reused" in capsys.readouterr().out
    assert main(["doe", "five_link", "--vary", "tierod_chassis.z=±5", "--out",
                 str(tmp_path / "x.parquet"), "--scheduler", "tcp://127.0.0.1:9"]) == 2
    assert "cannot reach a Dask scheduler" in capsys.readouterr().err
