"""harmonid for Python: the analysis, verification, design, simulation, estimation and report of a
calibration model.

    import harmonid
    m = harmonid.load("dtg-horizontal-stand")     # a shipped model, a path, or YAML text
    a = m.analyze(fix={"A": 90})                  # the fields of `harmonid analyze --json`
    a.rank, a.blocks, a.null_space                # attribute access; a.json is the dict
    m.verify([{"alpha1": 0, "alpha2": 0}, ...])   # `verify`: a CSV path, dicts or an array
    d = m.design(positions=18, criterion="D")     # `design`: d.positions is an array
    m.compare(grid={"alpha1": 3, "alpha2": 6})    # `design --compare`
    s = m.simulate("p.csv", "truth.yaml", fix={"A": 90})  # `simulate`: truth a path or a dict
    e = m.estimate("data.csv")                    # `estimate`: a data CSV, dicts or an array
    m.report("seed.pdf", lang="ru")               # `report`

The results are what the command writes with --json (docs/cli.md, "JSON output"): the same
functions compute them and the same writer makes them. Bad input raises harmonid.InputError
(a ValueError) with the one-line message the command prints.
"""

import json as _json
import math as _math
import os as _os
import re as _re

import numpy as _np

from . import _config
from ._harmonid import InputError
from . import _harmonid

__all__ = ["Design", "Estimate", "InputError", "Model", "Result", "load", "models", "models_directory"]


def models_directory():
    """Where shipped models are found by name, as the command looks: $HARMONID_MODELS, else
    the installation's share/harmonid/models, else the source tree's models/."""
    env = _os.environ.get("HARMONID_MODELS")
    if env:
        return env
    here = _os.path.dirname(_os.path.abspath(__file__))
    for d in _config.MODELS_DIRS:
        d = d if _os.path.isabs(d) else _os.path.normpath(_os.path.join(here, d))
        if _os.path.isdir(d):
            return d
    return "models"


def models():
    """The names of the shipped models (`harmonid models`)."""
    d = models_directory()
    return sorted(f[:-5] for f in _os.listdir(d) if f.endswith(".yaml"))


class Result:
    """A JSON object of the command with attribute access: r.rank is r.json["rank"]. Nested
    objects are Results too, lists stay lists; r["key"] works for any key."""

    def __init__(self, data):
        self.__dict__["json"] = data

    def __getattr__(self, name):
        try:
            return _wrap(self.json[name])
        except KeyError:
            raise AttributeError(name) from None

    def __getitem__(self, key):
        return _wrap(self.json[key])

    def __contains__(self, key):
        return key in self.json

    def __setattr__(self, name, value):
        raise AttributeError("results are read-only")

    def __dir__(self):
        return list(self.json.keys())

    def keys(self):
        return self.json.keys()

    def __repr__(self):
        return "harmonid.Result(" + ", ".join(self.json.keys()) + ")"


def _wrap(v):
    if isinstance(v, dict):
        return Result(v)
    if isinstance(v, list):
        return [_wrap(x) for x in v]
    return v


def _values(d, what):
    out = {}
    for k, v in (d or {}).items():
        try:
            out[str(k)] = float(v)
        except (TypeError, ValueError):
            raise InputError(f"{what} {k}={v}: the value is not a number") from None
        if not _math.isfinite(out[str(k)]):
            raise InputError(f"{what} {k}={v}: the value is not a finite number")
    return out


def _number(x):
    return repr(float(x))


def _table_csv(table, columns, name, need, repeat):
    """CSV text of a list of dicts or of an array with the given columns, named `name` in
    messages."""
    if isinstance(table, _np.ndarray) or (isinstance(table, (list, tuple)) and table
                                          and not isinstance(table[0], dict)):
        a = _np.asarray(table, dtype=float)
        if a.ndim == 1 and len(columns) == 1:
            a = a.reshape(-1, 1)
        if a.ndim != 2 or a.shape[1] != len(columns):
            raise InputError(f"{name}: {need} ({', '.join(columns)}), not the shape {a.shape}")
        rows = [dict(zip(columns, r)) for r in a.tolist()]
    else:
        rows = [dict(r) for r in table]
    if repeat is not None:
        reps = _np.asarray(repeat).reshape(-1).tolist()
        if len(reps) != len(rows):
            raise InputError(f"{name}: {len(reps)} repeats for {len(rows)} positions")
        for r, n in zip(rows, reps):
            r["repeat"] = n
    names = []
    for r in rows:
        for k in r:
            if k not in names:
                names.append(k)
    lines = [",".join(names)]
    for r in rows:
        cells = []
        for k in names:
            v = r.get(k, "")
            if k == "repeat" and isinstance(v, (int, _np.integer)):
                cells.append(str(int(v)))
            elif isinstance(v, (int, float, _np.number)) and not isinstance(v, bool):
                cells.append(_number(v))
            else:
                cells.append(str(v))
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


def _truth_yaml(truth):
    """The truth file text of a dict {parameter: value}: a value is a number, an expression
    without names (a string) or, for a group, a list of them."""
    def value(v):
        if isinstance(v, (list, tuple, _np.ndarray)):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, (int, float, _np.number)) and not isinstance(v, bool):
            return _number(v)
        return _json.dumps(str(v))
    lines = []
    for k, v in truth.items():
        k = str(k)
        lines.append(f"{k if _re.fullmatch(r'[A-Za-z_][A-Za-z0-9_]*', k) else _json.dumps(k)}: {value(v)}")
    return "\n".join(lines) + "\n"


def _names(omit):
    """--omit: names (or groups) as a list or one comma-separated string."""
    if omit is None:
        return []
    if isinstance(omit, str):
        return omit.split(",") if omit else []
    return [str(x) for x in omit]


def _seed(seed):
    if isinstance(seed, bool) or int(seed) != seed or seed < 0:
        raise InputError(f"seed={seed}: expected a non-negative integer")
    return int(seed)


class Model:
    """A loaded model. name, title, file, angles, program_angles, fixed_angles, parameters,
    constants, channels and data_channels describe it; analyze, verify, design, compare, simulate, estimate
    and report run the commands."""

    def __init__(self, native):
        self._m = native

    name = property(lambda self: self._m.name)
    title = property(lambda self: self._m.title)
    file = property(lambda self: self._m.file)
    angles = property(lambda self: self._m.angles)
    program_angles = property(lambda self: self._m.program_angles)
    fixed_angles = property(lambda self: self._m.fixed_angles)
    parameters = property(lambda self: self._m.parameters)
    constants = property(lambda self: self._m.constants)
    channels = property(lambda self: self._m.channels)
    # The channels one position measures, a data table's columns: the channels, or for a
    # model with a discrete angle (mountings) the written ones (W_X, not its copy W_X@M=90).
    data_channels = property(lambda self: self._m.data_channels)

    def __repr__(self):
        return f"harmonid.Model({self.name!r})"

    def analyze(self, fix=None, set=None, seed=1, checks=True):
        """`harmonid analyze --json`: fix gives fixed angles values in degrees, set overrides
        constants; checks=False skips the numeric confirmation (--no-checks)."""
        text = _harmonid.analyze_json(self._m, _values(fix, "--fix"), _values(set, "--set"), int(seed),
                                      bool(checks))
        return Result(_json.loads(text))

    def program_csv(self, program, repeat=None):
        """The program CSV text of a list of dicts (columns by name: program angles, fixed
        angles, repeat) or of an array whose columns are the program angles in order
        (degrees), with `repeat` per row if given."""
        return _table_csv(program, self.program_angles, "<program>", "an array of programs needs one column per "
                          "program angle", repeat)

    def data_csv(self, data, repeat=None):
        """The data CSV text (a program with one column per channel) of a list of dicts
        (columns by name: program angles, fixed angles, channels, repeat) or of an array whose
        columns are the program angles in order (degrees), then the channels in the order of
        `data_channels`, with `repeat` per row if given (a row of r repeats holds their mean)."""
        return _table_csv(data, self.program_angles + self.data_channels, "<data>", "an array of data needs one column "
                          "per program angle and channel", repeat)

    def verify(self, program, fix=None, set=None, repeat=None):
        """`harmonid verify --json`: program is a CSV path, a list of dicts or an array (see
        program_csv)."""
        if isinstance(program, (str, _os.PathLike)):
            text, is_path = _os.fspath(program), True
        else:
            text, is_path = self.program_csv(program, repeat), False
        out = _harmonid.verify_json(self._m, text, is_path, _values(fix, "--fix"), _values(set, "--set"))
        return Result(_json.loads(out))

    def design(self, positions=None, grid=None, criterion="Ds", step=None, fix=None, set=None, seed=1,
               starts=8, resolution=None):
        """`harmonid design --json` of `positions` free positions or of a grid
        ({angle: count}); the result's positions is an array (one row per position, columns
        program_angles, degrees) and repeat its repeats; the JSON's list is in .json.
        `resolution` is --resolution (the degrees the refined angles, or a grid's values,
        are rounded to, 0.01 when None; 0 keeps the candidate program)."""
        if positions is not None and (isinstance(positions, bool) or int(positions) != positions
                                      or positions < 0):
            raise InputError(f"positions={positions}: expected a number of positions")
        text = _harmonid.design_json(self._m, _values(fix, "--fix"), _values(set, "--set"), str(criterion),
                                     -1 if positions is None else int(positions), _values(grid, "--grid"),
                                     _math.nan if step is None else float(step), int(seed), int(starts),
                                     resolution is not None, _math.nan if resolution is None else float(resolution))
        return Design(_json.loads(text), self.program_angles)

    def compare(self, grid=None, criterion="Ds", step=None, fix=None, set=None, seed=1, starts=8,
                resolution=None):
        """`harmonid design --compare --json`: the study of the best grid, the best free
        program of as many positions and the equally spaced grid over a range of sizes.
        `grid` ({angle: count}, any of the program angles) sets the counts as --grid does:
        every angle but the last at its given or minimal count, the last from its minimum up
        to its count (its minimum + 3 when not given). `resolution` as design's."""
        text = _harmonid.compare_json(self._m, _values(fix, "--fix"), _values(set, "--set"), str(criterion),
                                      _values(grid, "--grid"), _math.nan if step is None else float(step),
                                      _seed(seed), int(starts), resolution is not None,
                                      _math.nan if resolution is None else float(resolution))
        return Result(_json.loads(text))

    def simulate(self, program, truth, trials=1000, seed=1, fix=None, set=None, omit=None, repeat=None,
                 write_data=None):
        """`harmonid simulate --json`: `trials` Monte Carlo calibrations of the program (a CSV
        path, a list of dicts or an array, as for verify) with the true values `truth` (a
        truth YAML path, or a dict {parameter: value}, a group's value a list); `omit` leaves
        parameters (or groups) out of the estimator; `write_data` writes the first trial's
        measurements as a data CSV (--write-data)."""
        if isinstance(program, (str, _os.PathLike)):
            program_text, program_is_path = _os.fspath(program), True
        else:
            program_text, program_is_path = self.program_csv(program, repeat), False
        if isinstance(truth, (str, _os.PathLike)):
            truth_text, truth_is_path = _os.fspath(truth), True
        elif isinstance(truth, dict):
            truth_text, truth_is_path = _truth_yaml(truth), False
        else:
            raise TypeError("the truth is a path to a truth file or a dict {parameter: value}")
        if isinstance(trials, bool) or int(trials) != trials:
            raise InputError(f"trials={trials}: expected a number of trials")
        out = _harmonid.simulate_json(self._m, program_text, program_is_path, truth_text, truth_is_path,
                                      _values(fix, "--fix"), _values(set, "--set"), _names(omit), int(trials),
                                      _seed(seed), "" if write_data is None else _os.fspath(write_data))
        return Result(_json.loads(out))

    def estimate(self, data, fix=None, set=None, omit=None, repeat=None):
        """`harmonid estimate --json`: least-squares estimates from measured data, a data CSV
        path, a list of dicts or an array (see data_csv); `omit` leaves parameters (or groups)
        out of the estimator. The result's residuals is an array (one row per data row, one
        column per channel); the JSON's list is in .json."""
        if isinstance(data, (str, _os.PathLike)):
            text, is_path = _os.fspath(data), True
        else:
            text, is_path = self.data_csv(data, repeat), False
        out = _harmonid.estimate_json(self._m, text, is_path, _values(fix, "--fix"), _values(set, "--set"),
                                      _names(omit))
        return Estimate(_json.loads(out), self.data_channels)

    def report(self, path, fix=None, set=None, lang="en", explain=False, criteria=("D", "Ds"), compare="Ds",
               step=0, starts=8, programs=True, seed=1, exercises=False, resolution=0.01):
        """`harmonid report -o PATH`: a .pdf (through TeX) or a .tex file. Returns whether
        every numeric check passed. `resolution` is --resolution (0: the programs on the
        candidates)."""
        return _harmonid.report(self._m, _os.fspath(path), _values(fix, "--fix"), _values(set, "--set"),
                                int(seed), str(lang), bool(explain), [str(c) for c in criteria], str(compare),
                                float(step), int(starts), float(resolution), bool(programs), bool(exercises))


class Design(Result):
    """A design: the JSON fields, with positions as an (N, k) array of degrees in the order of
    program_angles and repeat as an array of N counts."""

    def __init__(self, data, angles):
        super().__init__(data)
        rows = data.get("positions", [])
        self.__dict__["positions"] = _np.array([[p[a] for a in angles] for p in rows], dtype=float).reshape(
            len(rows), len(angles))
        self.__dict__["repeat"] = _np.array([p.get("repeat", 1) for p in rows], dtype=int)
        self.__dict__["angles"] = list(angles)


class Estimate(Result):
    """Estimates from data: the JSON fields, with residuals as an (N, c) array, one row per row
    of the data in order and one column per channel in the order of the model's
    data_channels, in the channels' units."""

    def __init__(self, data, channels):
        super().__init__(data)
        rows = data.get("residuals", [])
        self.__dict__["residuals"] = _np.array([[r[c] for c in channels] for r in rows], dtype=float).reshape(
            len(rows), len(channels))


def load(source):
    """A model: the name of a shipped model (see models()), a path to a model file, or the
    YAML text of one (any string with a line break)."""
    if isinstance(source, _os.PathLike):
        source = _os.fspath(source)
    if not isinstance(source, str):
        raise TypeError("harmonid.load takes a model name, a path or YAML text")
    if "\n" in source:
        return Model(_harmonid.load_text(source, "<string>"))
    return Model(_harmonid.load_file(source, models_directory()))
