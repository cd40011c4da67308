"""The glidekit module against the glidekit CLI: same library, same numbers, same errors."""

import numpy as np
import pytest

import glidekit


def test_imports_with_its_api():
    for name in ("load_run", "seawater", "hydro", "steady", "ocean", "simulate", "InputError",
                 "RunError", "Run"):
        assert hasattr(glidekit, name), name
    assert issubclass(glidekit.InputError, ValueError)
    assert issubclass(glidekit.RunError, RuntimeError)
    assert glidekit.__version__.count(".") == 2


@pytest.mark.parametrize("eos", ["teos10", "eos80"])
def test_density_matches_the_cli(cli, eos):
    samples = [(35.0, 10.0, 100.0), (34.2, 1.5, 1000.0), (0.0, 25.0, 0.0), (33.8, 24.0, 50.0)]
    sp, t, p = (np.array(c) for c in zip(*samples))
    rho = glidekit.seawater.density(eos, sp, t, p)
    assert rho.shape == (len(samples),)
    for i, (s, tt, pp) in enumerate(samples):
        doc = cli.json("seawater", "--eos", eos, "--salinity", s, "--temperature", tt,
                       "--pressure", pp)
        assert rho[i] == doc["density_kg_m3"]
    # Scalars give scalars; arrays broadcast.
    assert float(glidekit.seawater.density(eos, 35.0, 10.0, 100.0)) == rho[0]
    grid = glidekit.seawater.density(eos, 35.0, np.array([[5.0], [15.0]]),
                                     np.array([0.0, 500.0, 1000.0]))
    assert grid.shape == (2, 3)
    assert grid[0, 2] > grid[0, 0] and grid[1, 0] < grid[0, 0]


def test_density_out_of_range_is_an_input_error():
    with pytest.raises(glidekit.InputError, match="salinity_psu"):
        glidekit.seawater.density("teos10", [35.0, 50.0], 10.0, 0.0)
    with pytest.raises(glidekit.InputError, match="eos"):
        glidekit.seawater.density("unesco", 35.0, 10.0, 0.0)


def test_load_run_forms_agree(tmp_path):
    default = glidekit.load_run()
    assert "vehicle" in default.sections()
    text = default.to_yaml()
    assert glidekit.load_run(text=text).to_yaml() == text
    f = tmp_path / "run.yaml"
    f.write_text(text)
    assert glidekit.load_run(f).to_yaml() == text
    d = glidekit.load_run(dict={"vehicle": {"builtin": "east-sea-60kg"}})
    assert glidekit.hydro(d)["vehicle"] == glidekit.hydro(vehicle="east-sea-60kg")["vehicle"]
    with pytest.raises(glidekit.InputError):
        glidekit.load_run(f, text=text)


def test_sets_override_like_the_cli(cli):
    sets = ["vehicle.hull.diameter_m=0.26"]
    base = glidekit.hydro(vehicle="east-sea-60kg")
    wider = glidekit.hydro(vehicle="east-sea-60kg", sets=sets)
    assert wider["max_diameter_m"] == pytest.approx(0.26)
    assert wider["volume_m3"] > base["volume_m3"]
    assert wider == cli.json("hydro", "--vehicle", "east-sea-60kg", "--set", sets[0])
    run = glidekit.load_run(sets=sets)
    assert glidekit.hydro(run) == cli.json("hydro", "--set", sets[0])
    assert glidekit.hydro(glidekit.load_run().with_sets(sets)) == glidekit.hydro(run)


def test_bad_config_raises_the_cli_message(cli, tmp_path):
    bad = ["--set", "vehicle.hull.diameter_m=-0.2"]
    msg = cli.error("hydro", "--vehicle", "east-sea-60kg", *bad)
    with pytest.raises(glidekit.InputError) as e:
        glidekit.hydro(vehicle="east-sea-60kg", sets=[bad[1]])
    assert str(e.value) == msg
    # An unknown key in a run file: file:line:column and the nearest key, as the CLI says.
    f = tmp_path / "bad.yaml"
    f.write_text("vehicle:\n  builtin: east-sea-60kg\n  mass_kgg: 60\n")
    msg = cli.error("hydro", f)
    with pytest.raises(glidekit.InputError) as e:
        glidekit.hydro(glidekit.load_run(f))
    assert str(e.value) == msg
    assert "mass_kgg" in msg
    # A YAML syntax error.
    f.write_text("vehicle: {builtin: east-sea-60kg\n")
    msg = cli.error("config", f)
    with pytest.raises(glidekit.InputError) as e:
        glidekit.load_run(f)
    assert str(e.value) == msg


def test_hydro_matches_the_cli(cli):
    assert glidekit.hydro(vehicle="east-sea-60kg") == cli.json("hydro", "--vehicle",
                                                               "east-sea-60kg")
    assert glidekit.hydro() == cli.json("hydro")
    assert glidekit.hydro(vehicle="east-sea-60kg", density_kg_m3=1022.5) == cli.json(
        "hydro", "--vehicle", "east-sea-60kg", "--density-kg-m3", "1022.5")


def test_steady_matches_the_cli(cli):
    rows = glidekit.steady(vehicle="east-sea-60kg", net_buoyancy_pct=[1, 2, 3, 4],
                           optimize="horizontal-speed")
    doc = cli.json("steady", "--vehicle", "east-sea-60kg", "--net-buoyancy-pct", "1,2,3,4",
                   "--optimize", "horizontal-speed")
    assert rows == doc["rows"]
    # 1 to 3 % trim; at 4 % the 15 cm of moving-mass travel no longer reaches the trim (with
    # the drag build-up the glide is slower, so the limit moved from 3 % to 4 %).
    assert len(rows) == 4 and all(r["feasible"] for r in rows[:3])
    assert not rows[3]["feasible"] and "moving mass" in rows[3]["reason"]
    full = glidekit.steady(vehicle="east-sea-60kg", net_mass_kg=0.3, glide_angle_deg=[-20, -30],
                           both=True, full=True)
    assert full == cli.json("steady", "--vehicle", "east-sea-60kg", "--net-mass-kg", "0.3",
                            "--glide-angle-deg", "-20,-30", "--both")
    # With the default run (density from its ocean), and the inverse.
    assert glidekit.steady(net_buoyancy_pct=2, pitch_deg=-25, full=True) == cli.json(
        "steady", "--net-buoyancy-pct", "2", "--pitch-deg", "-25")
    assert glidekit.steady(vehicle="east-sea-60kg", speed_m_s=0.4, glide_angle_deg=-30) == \
        cli.json("steady", "--vehicle", "east-sea-60kg", "--speed-m-s", "0.4",
                 "--glide-angle-deg", "-30")["rows"]


def test_steady_turn_matches_the_cli(cli):
    rows = glidekit.steady(vehicle="east-sea-60kg", net_buoyancy_pct=1, pitch_deg=-35,
                           rudder_deg=[10, -10])
    assert rows == cli.json("steady", "--vehicle", "east-sea-60kg", "--net-buoyancy-pct", "1",
                            "--pitch-deg", "-35", "--rudder-deg", "10,-10")["rows"]
    assert rows[0]["turn_rate_deg_s"] > 0 > rows[1]["turn_rate_deg_s"]
    assert rows[0]["turn_radius_m"] > 0 and "sideslip_deg" in rows[0]
    msg = cli.error("steady", "--vehicle", "east-sea-60kg", "--net-buoyancy-pct", "1",
                    "--pitch-deg", "-35", "--roll-deg", "10")
    with pytest.raises(glidekit.InputError) as e:
        glidekit.steady(vehicle="east-sea-60kg", net_buoyancy_pct=1, pitch_deg=-35, roll_deg=10)
    assert str(e.value) == msg


def test_steady_request_errors_match_the_cli(cli):
    msg = cli.error("steady", "--vehicle", "east-sea-60kg", "--net-mass-kg", "0.3")
    with pytest.raises(glidekit.InputError) as e:
        glidekit.steady(vehicle="east-sea-60kg", net_mass_kg=0.3)
    assert str(e.value) == msg


def test_ocean_matches_the_cli(cli):
    doc = cli.json("ocean")
    tab = glidekit.ocean()
    assert set(tab) == {"depth_m", "pressure_dbar", "temperature_c", "salinity_psu",
                        "density_kg_m3", "buoyancy_change_g"}
    for k, v in tab.items():
        assert isinstance(v, np.ndarray)
        np.testing.assert_array_equal(v, [r[k] for r in doc["rows"]])
    full = glidekit.ocean(step_m=25, rigid_hull=True, full=True)
    ref = cli.json("ocean", "--step-m", "25", "--rigid-hull")
    del full["table"]
    assert full == ref
