"""glidekit: underwater glider design and mission planning, from Python.

The same C++ core as the `glidekit` command line: every function below calls the library
functions the subcommand of the same name calls, so the numbers are identical to the CLI's
``--json`` output. See docs/python.md.
"""

from __future__ import annotations

import json as _json
import os as _os
from typing import Any, Iterable, Mapping, Sequence

import numpy as _np

# Installed (<prefix>/lib/glidekit/python/glidekit): the built-in data is <prefix>/share/glidekit/data.
# The library looks beside the executable, which for Python is the interpreter; say where.
_installed_data = _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "..", "..", "..", "..",
                                "share", "glidekit", "data")
if "GLIDEKIT_DATA_DIR" not in _os.environ and _os.path.isdir(_installed_data) and \
        _os.path.basename(_os.path.dirname(_os.path.dirname(_os.path.abspath(__file__)))) == "python":
    _os.environ["GLIDEKIT_DATA_DIR"] = _os.path.normpath(_installed_data)

from . import _glidekit  # noqa: E402
from ._glidekit import InputError, RunError, Run  # noqa: F401,E402  (re-exported)

__all__ = [
    "InputError",
    "RunError",
    "Run",
    "load_run",
    "data_dir",
    "seawater",
    "hydro",
    "steady",
    "ocean",
    "simulate",
    "sweep",
    "to_dataset",
    "PHASE_FLAGS",
    "__version__",
]

__version__ = _glidekit.version
for _cls in (InputError, RunError, Run):
    _cls.__module__ = "glidekit"  # shown as glidekit.InputError in tracebacks


def data_dir() -> str:
    """The folder of built-in data (vehicles, oceans, runs) the library uses."""
    return _glidekit.data_dir()


def _set_value(v: Any) -> str:
    """A value of a ``sets`` dict as ``--set`` YAML text (lists and dicts as JSON, which is YAML)."""
    if isinstance(v, (bool, _np.bool_, int, float, _np.integer, _np.floating, str)):
        return _yaml_value(v)
    if isinstance(v, _np.ndarray):
        v = v.tolist()
    return _json.dumps(v)


def _as_sets(sets: Mapping | Iterable[str] | str | None) -> list[str]:
    """``--set`` overrides from a list of "KEY.PATH=VALUE" strings, one such string, or a dict
    {"KEY.PATH": value} (as ``vary`` takes)."""
    if sets is None:
        return []
    if isinstance(sets, str):
        return [sets]
    if isinstance(sets, Mapping):
        return [f"{k}={_set_value(v)}" for k, v in sets.items()]
    return [str(s) for s in sets]


def _count(value: Any, name: str) -> int | None:
    """A whole number of something (cycles), or None; 1.5 cycles is an error, not 1."""
    if value is None:
        return None
    if isinstance(value, (bool, _np.bool_)):
        raise InputError(f"{name}: expected a whole number, got {value!r}")
    try:
        f = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a whole number, got {value!r}") from None
    if not f.is_integer():
        raise InputError(f"{name}: expected a whole number, got {value!r}")
    return int(f)


def load_run(path: str | _os.PathLike | None = None, *, text: str | None = None,
             dict: dict | None = None, sets: Iterable[str] | str = ()) -> Run:  # noqa: A002
    """Load a run like the CLI's ``[RUN.yaml] --set KEY=VALUE...``.

    path  -- a run YAML file (sections vehicle, ocean, mission, simulation, output); None and no
             text/dict: the built-in default run (data/runs/default.yaml).
    text  -- the run as YAML text instead.
    dict  -- the run as a Python dict (e.g. ``{"vehicle": {"builtin": "east-sea-60kg"}}``);
             converted to YAML (JSON is YAML) and loaded like text.
    sets  -- ``--set``-style overrides, ``["vehicle.mass_kg=60.5", ...]`` or a dict
             ``{"vehicle.mass_kg": 60.5}``.

    Raises glidekit.InputError with the CLI's message for bad input.
    """
    given = sum(x is not None for x in (path, text, dict))
    if given > 1:
        raise InputError("glidekit.load_run: give at most one of path, text= and dict=")
    s = _as_sets(sets)
    if text is not None:
        return _glidekit.load_run_text(text, "<text>", s)
    if dict is not None:
        return _glidekit.load_run_text(_json.dumps(dict), "<dict>", s)
    return _glidekit.load_run_file(None if path is None else _os.fspath(path), s)


def _run_arg(run: Run | str | _os.PathLike | dict | None) -> Run | None:
    """A Run from what a function was given: a Run, a path, a dict, or None (no run)."""
    if run is None or isinstance(run, Run):
        return run
    if isinstance(run, (str, _os.PathLike)):
        return load_run(run)
    if isinstance(run, type({})):
        return load_run(dict=run)
    raise TypeError(f"expected a glidekit.Run, a run file path or a dict, got {type(run).__name__}")


class _Seawater:
    """Seawater properties (ocean/seawater.hpp), elementwise over numpy arrays (broadcasting)."""

    #: The accepted range of every input, {name: (lo, hi)}: the library's one definition
    #: (ocean/validity.hpp), the same as ``glidekit seawater``'s. Values outside raise
    #: glidekit.InputError (a ValueError).
    ranges = _glidekit.valid_ranges()

    def density(self, eos: str = "teos10", salinity_psu: Any = 35.0, temperature_c: Any = 10.0,
                pressure_dbar: Any = 0.0) -> Any:
        """In-situ density, kg/m^3, from practical salinity (psu), in-situ temperature (deg C,
        ITS-90) and sea pressure (dbar), by "teos10" (75-term, as `glidekit seawater`) or
        "eos80". Values outside the CLI's ranges raise glidekit.InputError."""
        if eos not in ("teos10", "eos80"):
            raise InputError(f"--eos: {eos} not in {{teos10,eos80}}")
        f = _glidekit.density_teos10 if eos == "teos10" else _glidekit.density_eos80
        return f(salinity_psu, temperature_c, pressure_dbar)

    @staticmethod
    def absolute_salinity(salinity_psu: Any) -> Any:
        """TEOS-10 absolute salinity SA, g/kg (reference composition: SA = SP * 35.16504/35).
        Outside ``ranges`` raises glidekit.InputError."""
        return _glidekit.absolute_salinity(salinity_psu)

    @staticmethod
    def conservative_temperature(absolute_salinity_g_kg: Any, temperature_c: Any,
                                 pressure_dbar: Any) -> Any:
        """TEOS-10 conservative temperature, deg C. Inputs outside ``ranges`` (TEOS-10's
        validity range: SA, t, p) raise glidekit.InputError."""
        return _glidekit.conservative_temperature(absolute_salinity_g_kg, temperature_c,
                                                  pressure_dbar)

    @staticmethod
    def pressure_from_depth(depth_m: Any, latitude_deg: Any) -> Any:
        """Sea pressure, dbar, at a depth (m, positive down, 0 to 12000) and latitude (-90 to
        90). Outside raises glidekit.InputError."""
        return _glidekit.pressure_from_depth(depth_m, latitude_deg)


seawater = _Seawater()


def _floats(x: Any) -> list[float]:
    if x is None:
        return []
    return [float(v) for v in _np.atleast_1d(_np.asarray(x, dtype=float))]


def hydro(run: Run | str | dict | None = None, *, vehicle: str | None = None,
          sets: Iterable[str] = (), density_kg_m3: float = 1025.0) -> dict:
    """A vehicle's geometry, mass properties and hydrodynamic coefficients: the document of
    ``glidekit hydro [RUN] [--vehicle NAME|FILE] [--set ...] --json``."""
    return _glidekit.hydro(_run_arg(run), vehicle or "", _as_sets(sets), float(density_kg_m3))


def steady(run: Run | str | dict | None = None, *, vehicle: str | None = None,
           sets: Iterable[str] = (), net_mass_kg: Any = None, net_buoyancy_pct: Any = None,
           net_volume_cc: Any = None, pitch_deg: Any = None, glide_angle_deg: Any = None,
           speed_m_s: Any = None, optimize: str | bool | None = None, both: bool = False,
           density_kg_m3: float | None = None, rudder_deg: Any = None, roll_deg: Any = None,
           depth_m: float | None = None, full: bool = False) -> list[dict] | dict:
    """Steady glides, as ``glidekit steady ... --json``: one row per combination of the net
    buoyancy values (net_mass_kg, net_buoyancy_pct or net_volume_cc; scalars or lists) and the
    angle rule (pitch_deg, glide_angle_deg, or optimize="horizontal-speed"), or the inverse
    (speed_m_s with glide_angle_deg). rudder_deg (positive to starboard) and roll_deg (the
    moving mass's roll angle) make each row the steady turn from that glide, with
    turn_rate_deg_s, turn_radius_m, roll_deg and sideslip_deg. depth_m: the glide in the run's
    ocean (the default run's with vehicle=) at that depth, its density, viscosity and the hull
    compressed there (default: the surface). Returns the rows (list of
    dicts); full=True returns the whole document (vehicle, density, shallowest glide angles,
    rows)."""
    if optimize is True:
        optimize = "horizontal-speed"
    doc = _glidekit.steady(_run_arg(run), vehicle or "", _as_sets(sets), _floats(net_mass_kg),
                           _floats(net_buoyancy_pct), _floats(net_volume_cc), _floats(pitch_deg),
                           _floats(glide_angle_deg), _floats(speed_m_s), optimize or "",
                           bool(both), None if density_kg_m3 is None else float(density_kg_m3),
                           _floats(rudder_deg), _floats(roll_deg),
                           None if depth_m is None else float(depth_m))
    return doc if full else doc["rows"]


_OCEAN_COLUMNS = ("depth_m", "pressure_dbar", "temperature_c", "salinity_psu", "density_kg_m3",
                  "buoyancy_change_g")


def ocean(run: Run | str | dict | None = None, *, sets: Iterable[str] = (),
          vehicle_mass_kg: float | None = None, vehicle_volume_m3: float | None = None,
          rigid_hull: bool = False, step_m: float | None = None, full: bool = False) -> dict:
    """The run's water column as ``glidekit ocean --json`` computes it, as a table: a dict of
    numpy arrays (depth_m, pressure_dbar, temperature_c, salinity_psu, density_kg_m3,
    buoyancy_change_g). full=True: the CLI's document with "rows" and also "table"."""
    doc = _glidekit.ocean(_run_arg(run), _as_sets(sets), vehicle_mass_kg, vehicle_volume_m3,
                          bool(rigid_hull), step_m)
    table = ocean_table(doc)
    if full:
        doc["table"] = table
        return doc
    return table


def ocean_table(doc: dict) -> dict:
    """The rows of an ocean document (``glidekit ocean --json``) as a dict of numpy arrays."""
    rows = doc["rows"]
    return {c: _np.array([r[c] for r in rows], dtype=float) for c in _OCEAN_COLUMNS}


def simulate(run: Run | str | dict | None = None, *, cycles: int | None = None,
             duration_s: float | None = None, out: str | _os.PathLike | None = None,
             sets: Iterable[str] = (), as_xarray: bool | None = None, check: bool = True):
    """Run the 6-DOF simulation, as ``glidekit simulate [RUN] [--cycles N] [--duration-s T]
    [--out DIR]``. Returns (series, summary): series is an xarray.Dataset over time_s when
    xarray is importable (as_xarray=None or True), else (or with as_xarray=False) a dict of
    numpy arrays, one per time-series column; summary is the dict of summary.json (what
    ``glidekit simulate --json`` prints). A run that leaves its envelope raises glidekit.RunError
    (after writing its outputs) like the CLI; check=False returns it with summary["failed"].
    The GIL is released while the simulation runs (threads may simulate in parallel)."""
    cycles = _count(cycles, "cycles")
    r = _run_arg(run)
    if r is None:
        r = load_run(sets=sets)
    elif sets:
        r = r.with_sets(_as_sets(sets))
    series, summary = _glidekit.simulate(r, _count(cycles, "cycles"),
                                         None if duration_s is None else float(duration_s),
                                         None if out is None else _os.fspath(out), bool(check))
    if as_xarray is False:
        return series, summary
    try:
        import xarray as xr
    except ImportError:
        if as_xarray:
            raise
        return series, summary
    return to_dataset(series, summary), summary


#: The ``phase`` column's values and what they mean (CF flag_values / flag_meanings, as in the
#: NetCDF output): 0 dive, 1 climb, 2 surface.
PHASE_FLAGS = {0: "dive", 1: "climb", 2: "surface"}


def column_attrs(name: str) -> dict:
    """The attributes of a time-series column: its units, and for ``phase`` the CF flags."""
    attrs = {"units": _unit(name)}
    if name == "phase":
        attrs = {"flag_values": _np.array(list(PHASE_FLAGS), dtype=float),
                 "flag_meanings": " ".join(PHASE_FLAGS.values())}
    return attrs


def start_time(summary: dict | None):
    """The run's t = 0 as a numpy datetime64 (UTC), when the run has one (a gridded current's
    time: summary["start_time_utc"]); else None."""
    text = (summary or {}).get("start_time_utc")
    if not text:
        return None
    return _np.datetime64(text.rstrip("Z"), "ns")


def to_dataset(series: dict, summary: dict | None = None):
    """A time-series dict (column -> array, with "time_s") as an xarray.Dataset over time_s.
    Each variable carries its units (phase: CF flag_values and flag_meanings); when the run has
    a start time (summary["start_time_utc"]), a datetime64 coordinate ``time`` (UTC) runs along
    time_s."""
    import xarray as xr

    t = _np.asarray(series["time_s"])
    data = {}
    for name, values in series.items():
        if name == "time_s":
            continue
        data[name] = ("time_s", _np.asarray(values), column_attrs(name))
    coords = {"time_s": ("time_s", t, {"units": "s"})}
    t0 = start_time(summary)
    if t0 is not None:
        coords["time"] = ("time_s", t0 + _np.round(t * 1e9).astype("timedelta64[ns]"),
                          {"long_name": "time (UTC)"})
    ds = xr.Dataset(data, coords=coords)
    if summary:
        for k, v in summary.items():
            if isinstance(v, (int, float, str, bool)):
                ds.attrs[k] = int(v) if isinstance(v, bool) else v
    return ds


_UNITS = (("_m_s", "m/s"), ("_deg_s", "deg/s"), ("_deg", "deg"), ("_m3", "m^3"), ("_kg", "kg"),
          ("_m", "m"), ("_s", "s"), ("_w", "W"), ("_j", "J"), ("_v", "V"), ("_n", "N"),
          ("_c", "degC"), ("_psu", "psu"), ("_kg_m3", "kg/m^3"))


def _unit(name: str) -> str:
    best = ""
    for suffix, unit in _UNITS:
        if name.endswith(suffix) and len(suffix) > len(best):
            best = suffix
    return dict(_UNITS).get(best, "1")


def sweep(run: str | _os.PathLike | None = None, *, vary: Mapping | Sequence[str] = (),
          sets: Iterable[str] = (), jobs: int = 0, out: str | _os.PathLike | None = None,
          resume: bool = False, steady: bool = False, cycles: int | None = None,
          duration_s: float | None = None, progress: bool = False, full: bool = False):
    """A design sweep, as ``glidekit sweep [RUN] --vary KEY=V1,V2 ... [--steady] [--cycles N]
    [--jobs N] [--out FILE.csv] [--resume]``: one case per combination of the varied values
    (vary={"vehicle.buoyancy_engine.range_m3": [0.0003, 0.0006]} or ["KEY=V1,V2", ...]), run on
    `jobs` threads (0: all cores) with the GIL released. Returns the sweep table (the CSV the
    CLI writes) as a dict of numpy arrays; full=True returns (table, the --json document).
    The journal is written beside `out` (FILE.csv.journal), or to a temporary folder."""
    import tempfile

    from .plot import read_csv

    specs = [f"{k}={','.join(_yaml_value(v) for v in _np.atleast_1d(vals))}"
             for k, vals in vary.items()] if isinstance(vary, Mapping) else [str(v) for v in vary]
    if run is not None and not isinstance(run, (str, _os.PathLike)):
        raise TypeError("glidekit.sweep: run is a run file path (or None for the default run)")
    with tempfile.TemporaryDirectory(prefix="glidekit-sweep-") as tmp:
        journal = _os.fspath(out) + ".journal" if out is not None else _os.path.join(
            tmp, "sweep.journal")
        text, doc = _glidekit.sweep(None if run is None else _os.fspath(run), _as_sets(sets),
                                    specs, int(jobs), "" if out is None else _os.fspath(out),
                                    journal, bool(resume), bool(steady),
                                    _count(cycles, "cycles"),
                                    None if duration_s is None else float(duration_s),
                                    bool(progress))
        path = _os.path.join(tmp, "table.csv")
        with open(path, "w") as f:
            f.write(text)
        table = read_csv(path)
    _booleans(table)
    return (table, doc) if full else table


def _booleans(table: dict) -> None:
    """Columns of the CSV's true/false cells (feasible) as bool arrays, in place."""
    for name, values in table.items():
        if values.dtype == object and len(values) and all(v in ("true", "false") for v in values):
            table[name] = _np.array([v == "true" for v in values], dtype=bool)


def _yaml_value(v: Any) -> str:
    if isinstance(v, (bool, _np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (int, float, _np.integer, _np.floating)):
        return repr(float(v)) if isinstance(v, (float, _np.floating)) else str(int(v))
    return str(v)
