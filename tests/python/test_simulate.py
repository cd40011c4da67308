"""glidekit.simulate() against `glidekit simulate --out`: same summary, same time series."""

import json
import threading
import time

import numpy as np
import pytest

import glidekit
from glidekit import plot

CYCLES = 2


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli_sim")
    p = cli.run("simulate", "--out", out, "--cycles", CYCLES, check=False)
    assert p.returncode in (0, 1), p.stderr  # 1: the run left its envelope (outputs written)
    summary = json.loads((out / "summary.json").read_text())
    return out, p, summary, plot.read_csv(out / "time_series.csv")


@pytest.fixture(scope="module")
def py_run():
    return glidekit.simulate(cycles=CYCLES, as_xarray=False, check=False)


def test_summary_equals_the_cli(cli_run, py_run):
    _, _, cli_summary, _ = cli_run
    _, summary = py_run
    assert summary == cli_summary


def test_last_values_equal_the_summary(cli_run, py_run):
    _, _, cli_summary, cli_series = cli_run
    series, _ = py_run
    assert list(series) == list(cli_series)  # same columns, same order
    assert all(isinstance(v, np.ndarray) and v.shape == series["time_s"].shape
               for v in series.values())
    assert series["time_s"][-1] == pytest.approx(cli_summary["duration_s"], abs=1e-9)
    energy = sum(v[-1] for k, v in series.items() if k.startswith("energy_") and k.endswith("_j"))
    assert energy == pytest.approx(cli_summary["total_energy_j"], rel=1e-9)
    assert series["battery_remaining_j"][-1] == pytest.approx(
        cli_summary["battery_remaining_j"], rel=1e-9)
    assert series["cycles_completed"][-1] == cli_summary["cycles"]
    # The whole series equals the CLI's CSV (written with 10 significant digits).
    for k, v in series.items():
        np.testing.assert_allclose(v, cli_series[k], rtol=1e-9, atol=1e-12, err_msg=k)


def test_a_failed_run_raises_the_cli_message(cli_run):
    _, p, summary, _ = cli_run
    if not summary["failed"]:
        # The run completes: no error, the summary says so.
        _, s = glidekit.simulate(cycles=CYCLES, as_xarray=False)
        assert not s["failed"] and p.returncode == 0
        return
    assert p.returncode == 1
    with pytest.raises(glidekit.RunError) as e:
        glidekit.simulate(cycles=CYCLES, as_xarray=False)
    assert p.stderr.rstrip("\n").endswith("glidekit: run failed: " + str(e.value))


def test_xarray_dataset_and_outputs(cli_run, py_run, tmp_path):
    cli_out, _, cli_summary, _ = cli_run
    series, _ = py_run
    ds, summary = glidekit.simulate(cycles=CYCLES, out=tmp_path / "py", check=False)
    import xarray as xr

    assert isinstance(ds, xr.Dataset)
    np.testing.assert_array_equal(ds["time_s"].values, series["time_s"])
    np.testing.assert_array_equal(ds["depth_m"].values, series["depth_m"])
    assert ds["depth_m"].attrs["units"] == "m"
    assert ds["speed_over_ground_m_s"].attrs["units"] == "m/s"
    assert ds.attrs["end_reason"] == cli_summary["end_reason"]
    written = sorted(p.name for p in (tmp_path / "py").iterdir())
    assert written == sorted(p.name for p in cli_out.iterdir())
    assert json.loads((tmp_path / "py" / "summary.json").read_text()) == cli_summary
    assert (tmp_path / "py" / "time_series.csv").read_text() == \
        (cli_out / "time_series.csv").read_text()


def test_bad_simulation_input_is_the_cli_message(cli):
    sets = ["simulation.step_s=-1"]
    msg = cli.error("simulate", "--set", sets[0], "--cycles", "1")
    with pytest.raises(glidekit.InputError) as e:
        glidekit.simulate(sets=sets, cycles=1)
    assert str(e.value) == msg


def test_releases_the_gil_while_simulating(py_run):
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    th = threading.Thread(target=count)
    th.start()
    time.sleep(0.05)
    before = counter[0]
    t0 = time.perf_counter()
    series, _ = glidekit.simulate(cycles=CYCLES, as_xarray=False, check=False)
    elapsed = time.perf_counter() - t0
    during = counter[0] - before
    stop.set()
    th.join()
    np.testing.assert_array_equal(series["time_s"], py_run[0]["time_s"])
    # With the GIL held by a C++ call the counting thread would be stopped for its length.
    if elapsed > 0.02:
        assert during > 100, (during, elapsed)


def test_simulation_figures_from_a_real_run(cli_run, tmp_path):
    cli_out, _, _, _ = cli_run
    for f in ("time_series.csv", "summary.json"):
        (tmp_path / f).write_text((cli_out / f).read_text())
    figures = ["attitude.png", "energy.png", "position.png", "section.png", "speed.png",
               "track.png"]
    written = plot.plot_run_dir(tmp_path, log=lambda s: None)
    assert sorted(p.name for p in written) == figures
    for p in written:
        assert p.parent == tmp_path and p.stat().st_size > 10_000
    # A flight in a subfolder (the paper's cycle/): its figures go beside it.
    sub = tmp_path / "paper" / "cycle"
    sub.mkdir(parents=True)
    (sub / "time_series.csv").write_text((cli_out / "time_series.csv").read_text())
    written = plot.plot_run_dir(tmp_path / "paper", log=lambda s: None)
    assert sorted(str(p.relative_to(tmp_path / "paper")) for p in written) == [
        f"cycle/{f}" for f in figures]
