"""The Python module against the command: the same analysis, verification, design and
report, and the same messages for bad input. HARMONID_EXE is the built program (CTest sets
it, with PYTHONPATH to the build tree's python/)."""

import glob
import json
import os
import subprocess

import numpy as np
import pytest

import harmonid

SOURCE = os.environ.get("HARMONID_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("HARMONID_EXE", os.path.join(SOURCE, "build", "cli", "harmonid"))
MODELS = sorted(os.path.basename(p)[:-5] for p in glob.glob(os.path.join(SOURCE, "models", "*.yaml")))
SEED = "dtg-horizontal-stand"
PROGRAMS = os.path.join(SOURCE, "models", "programs")


def run(*args):
    """The command's exit status, standard output and standard error."""
    p = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def run_json(*args):
    status, out, err = run(*args, "--json", "-")
    assert status in (0, 1), err
    return json.loads(out)


def cli_message(*args):
    """The one line the command prints for bad input, without its "harmonid: "."""
    status, _, err = run(*args)
    assert status == 2, err
    assert err.startswith("harmonid: ") and err.count("\n") == 1, err
    return err[len("harmonid: "):-1]


def test_every_shipped_model_is_found():
    assert len(MODELS) >= 7
    assert sorted(harmonid.models()) == MODELS


@pytest.mark.parametrize("name", MODELS)
def test_analyze_is_the_commands(name):
    cli = run_json("analyze", name)
    a = harmonid.load(name).analyze()
    assert a.rank == cli["rank"]
    assert a.json["blocks"] == cli["blocks"]
    assert a.json["null_space"] == cli["null_space"]
    # Every field, not only those: the same functions and the same writer.
    assert a.json == cli


def test_analyze_with_a_fixed_angle_and_a_constant():
    cli = run_json("analyze", SEED, "--fix", "A=90", "--set", "U_N=8.46")
    a = harmonid.load(SEED).analyze(fix={"A": 90}, set={"U_N": 8.46})
    assert a.json == cli
    assert a.rank == 8
    assert a.json["fixed"] == {"A": 90}
    # At A = 90 X3 splits through sin(alpha1) and cos(alpha1) (README).
    assert [b.parameters for b in a.blocks][-2:] == [["wX", "PsiZ"], ["wZ", "wYZ", "PsiX"]]


def test_seed_results_through_attributes():
    a = harmonid.load(SEED).analyze()
    assert a.rank == 8 and len(a.parameters) == 10
    assert [b.parameters for b in a.blocks] == [["w0", "wY", "er1", "er3", "gP"],
                                                ["wX", "wZ", "wYZ", "PsiX", "PsiZ"]]
    assert a.invariance[0].values == [90, 270]
    assert a["rank"] == a.json["rank"]
    with pytest.raises(AttributeError):
        a.no_such_field


def test_a_model_from_its_yaml_text_and_path():
    path = os.path.join(SOURCE, "models", SEED + ".yaml")
    by_name = harmonid.load(SEED).analyze().json
    with open(path, encoding="utf-8") as f:
        text = harmonid.load(f.read()).analyze().json
    by_path = harmonid.load(path).analyze().json
    assert by_path == by_name
    for key in ("rank", "blocks", "null_space", "invariance", "minimal_grids"):
        assert text[key] == by_name[key]


def program_rows(path):
    with open(path, encoding="utf-8") as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    header = lines[0].split(",")
    return [dict(zip(header, map(float, l.split(",")))) for l in lines[1:]]


@pytest.mark.parametrize("csv", ["dtg-3x6.csv", "dtg-3x3.csv", "dtg-3x4-from0.csv"])
def test_verify_from_csv_list_and_array_agree(csv):
    path = os.path.join(PROGRAMS, csv)
    m = harmonid.load(SEED)
    cli = run_json("verify", SEED, "--program", path, "--fix", "A=90")
    from_csv = m.verify(path, fix={"A": 90})
    assert from_csv.json == cli
    rows = program_rows(path)
    from_list = m.verify(rows, fix={"A": 90})
    array = np.array([[r[a] for a in m.program_angles] for r in rows])
    from_array = m.verify(array, fix={"A": 90})
    def without_file(j):
        return {k: v for k, v in j.items() if "file" not in k and k != "program"}
    assert without_file(from_list.json) == without_file(cli)
    assert without_file(from_array.json) == without_file(cli)
    assert from_array.rank == cli["rank"]


def test_verify_repeats_count_as_the_csv_column():
    m = harmonid.load(SEED)
    rows = program_rows(os.path.join(PROGRAMS, "dtg-3x6.csv"))
    array = np.array([[r["alpha1"], r["alpha2"]] for r in rows])
    once = m.verify(array, fix={"A": 90})
    four = m.verify(array, fix={"A": 90}, repeat=np.full(len(rows), 4))
    assert four.measurements == 4 * once.measurements
    w0 = lambda v: next(p for p in v.parameters if p.name == "w0").std
    assert w0(four) == pytest.approx(w0(once) / 2, rel=1e-9)


def test_bad_input_raises_the_commands_message():
    with pytest.raises(harmonid.InputError) as e:
        harmonid.load("no-such-model")
    assert str(e.value) == cli_message("analyze", "no-such-model")
    assert isinstance(e.value, ValueError)

    m = harmonid.load(SEED)
    with pytest.raises(harmonid.InputError) as e:
        m.analyze(set={"nope": 1})
    assert str(e.value) == cli_message("analyze", SEED, "--set", "nope=1")

    with pytest.raises(harmonid.InputError) as e:
        m.verify(os.path.join(PROGRAMS, "dtg-3x6.csv"))
    assert str(e.value) == cli_message("verify", SEED, "--program", os.path.join(PROGRAMS, "dtg-3x6.csv"))

    with pytest.raises(harmonid.InputError) as e:
        m.analyze(fix={"alpha1": 3})
    assert str(e.value) == cli_message("analyze", SEED, "--fix", "alpha1=3")

    with pytest.raises(harmonid.InputError) as e:
        m.design(positions=6, criterion="Q", fix={"A": 90})
    assert str(e.value) == cli_message("design", SEED, "--positions", "6", "--criterion", "Q", "--fix", "A=90")

    with pytest.raises(harmonid.InputError) as e:
        m.report("report.txt")
    assert str(e.value) == cli_message("report", SEED, "-o", "report.txt")


def test_bad_yaml_text_names_its_place():
    with pytest.raises(harmonid.InputError) as e:
        harmonid.load("name: x\nangles: [\n")
    assert str(e.value).startswith("<string>")
    assert "\n" not in str(e.value)


def test_a_program_of_the_wrong_shape_is_bad_input():
    m = harmonid.load(SEED)
    with pytest.raises(harmonid.InputError):
        m.verify(np.zeros((4, 3)), fix={"A": 90})
    with pytest.raises(harmonid.InputError) as e:
        m.verify([{"alpha1": 0, "alpha2": 500}], fix={"A": 90})
    assert "\n" not in str(e.value) and "<program>" in str(e.value)


def test_design_returns_arrays_of_the_commands_program():
    m = harmonid.load(SEED)
    d = m.design(positions=18, criterion="D", fix={"A": 90})
    assert d.positions.shape == (18, 2)
    assert d.repeat.shape == (18,)
    assert d.positions.dtype == np.float64
    cli = run_json("design", SEED, "--positions", "18", "--criterion", "D", "--fix", "A=90")
    assert d.json == cli
    assert np.array_equal(d.positions, np.array([[p["alpha1"], p["alpha2"]] for p in cli["positions"]]))
    # The design verifies as the command's program does.
    v = m.verify(d.positions, fix={"A": 90}, repeat=d.repeat)
    assert v.rank == 8


def test_design_resolution_is_the_commands():
    m = harmonid.load(SEED)
    d = m.design(positions=18, criterion="D", fix={"A": 90}, resolution=0.5, step=5)
    cli = run_json("design", SEED, "--positions", "18", "--criterion", "D", "--fix", "A=90", "--resolution", "0.5",
                   "--step", "5")
    assert d.json == cli
    assert d.json["refinement"]["resolution_deg"] == 0.5
    assert np.all(np.abs(d.positions * 2 - np.round(d.positions * 2)) < 1e-9)
    for bad in (-1, 360, float("nan")):
        with pytest.raises(harmonid.InputError) as e:
            m.design(positions=18, criterion="D", fix={"A": 90}, resolution=bad)
        assert "resolution" in str(e.value)


def test_design_grid_and_the_fixed_angle_by_invariance():
    m = harmonid.load(SEED)
    d = m.design(grid={"alpha1": 3, "alpha2": 4}, criterion="Ds")
    cli = run_json("design", SEED, "--grid", "alpha1=3,alpha2=4")
    assert d.json == cli
    assert d.fixed_by_invariance == ["A"]
    assert d.positions.shape == (12, 2)


def test_report_is_the_commands(tmp_path):
    m = harmonid.load(SEED)
    ours, theirs = tmp_path / "ours.tex", tmp_path / "theirs.tex"
    assert m.report(ours, lang="ru", programs=False) is True
    status, _, err = run("report", SEED, "--lang", "ru", "--no-programs", "-o", str(theirs))
    assert status == 0, err
    assert ours.read_bytes() == theirs.read_bytes()


def test_report_with_the_worked_calibration_and_exercises_is_the_command(tmp_path):
    m = harmonid.load(SEED)
    ours, theirs = tmp_path / "ours.tex", tmp_path / "theirs.tex"
    assert m.report(ours, step=10, starts=1, exercises=True) is True
    status, _, err = run("report", SEED, "--step", "10", "--starts", "1", "--exercises", "-o", str(theirs))
    assert status == 0, err
    assert "\\section{Worked calibration}" in ours.read_text()
    assert "\\section{Exercises}" in ours.read_text()
    assert ours.read_bytes() == theirs.read_bytes()


def test_threads_get_the_results_of_one_thread():
    from concurrent.futures import ThreadPoolExecutor
    m = harmonid.load(SEED)
    want = m.analyze(fix={"A": 90}).json
    def work(i):
        # Models are loaded, analyzed and destroyed in every thread at once.
        other = harmonid.load(MODELS[i % len(MODELS)])
        return m.analyze(fix={"A": 90}).json, other.analyze(checks=False).rank
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(work, range(12)))
    assert all(r[0] == want for r in results)
    ranks = {MODELS[i % len(MODELS)]: r[1] for i, r in enumerate(results)}
    for name, rank in ranks.items():
        assert rank == harmonid.load(name).analyze(checks=False).rank


TRUTH = os.path.join(SOURCE, "models", "truth", SEED + ".yaml")
PROGRAM = os.path.join(PROGRAMS, "dtg-3x6.csv")
DATA = os.path.join(PROGRAMS, "dtg-3x6-data.csv")
TRIAD = "accelerometer-triad-six-position"
TRIAD_PROGRAM = os.path.join(PROGRAMS, "accelerometer-six-position.csv")


def without(j, *keys):
    return {k: v for k, v in j.items() if k not in keys}


def truth_of(sim):
    """The true values a simulation used, as a dict: those the truth file names."""
    return {p["name"]: p["true"] for p in sim["parameters"] if p["name"] not in sim["truth"]["defaulted"]}


def test_simulate_is_the_commands():
    m = harmonid.load(SEED)
    cli = run_json("simulate", SEED, "--program", PROGRAM, "--truth", TRUTH, "--fix", "A=90", "--trials", "200",
                   "--seed", "7")
    s = m.simulate(PROGRAM, TRUTH, trials=200, seed=7, fix={"A": 90})
    assert s.json == cli
    assert s.trials == 200 and s.seed == 7
    assert s.interest_estimated and s.consistent
    # The program as rows, the truth as a dict: only the names of the inputs differ.
    truth = truth_of(cli)
    assert len(truth) == len(m.parameters)
    from_rows = m.simulate(program_rows(PROGRAM), truth, trials=200, seed=7, fix={"A": 90})
    assert from_rows.program == "<program>" and from_rows.truth.file == "<truth>"
    assert without(from_rows.json, "program", "truth") == without(cli, "program", "truth")
    assert from_rows.truth.defaulted == cli["truth"]["defaulted"]
    # The defaults are the command's: 1000 trials, seed 1.
    assert m.simulate(PROGRAM, TRUTH, fix={"A": 90}).json == run_json("simulate", SEED, "--program", PROGRAM,
                                                                      "--truth", TRUTH, "--fix", "A=90")


def test_simulate_omit_at_a_generic_azimuth_is_the_commands():
    m = harmonid.load(SEED)
    cli = run_json("simulate", SEED, "--program", PROGRAM, "--truth", TRUTH, "--fix", "A=60", "--omit", "er3,gP",
                   "--trials", "300")
    for omit in ("er3,gP", ["er3", "gP"]):
        s = m.simulate(PROGRAM, TRUTH, trials=300, fix={"A": 60}, omit=omit)
        assert s.json == cli
    w0 = next(p for p in s.parameters if p.name == "w0")
    assert w0.status == "estimated" and w0.predicted_bias != 0


def test_simulate_writes_the_shipped_data_file(tmp_path, monkeypatch):
    # models/programs/dtg-3x6-data.csv is the first trial of the command in docs/cli.md.
    monkeypatch.chdir(SOURCE)
    out = tmp_path / "data.csv"
    m = harmonid.load(SEED)
    m.simulate("models/programs/dtg-3x6.csv", "models/truth/dtg-horizontal-stand.yaml", trials=1, seed=1,
               fix={"A": 90}, write_data=out)
    with open(DATA, "rb") as f:
        assert out.read_bytes() == f.read()


def test_estimate_is_the_commands():
    m = harmonid.load(SEED)
    cli = run_json("estimate", SEED, "--program-data", DATA)
    e = m.estimate(DATA)
    assert e.json == cli
    assert e.rank == 8 and e.dof == 10
    assert e.residuals.shape == (18, 1)
    assert np.array_equal(e.residuals[:, 0], [r["I_Y"] for r in cli["residuals"]])
    # The same data as dicts (with A and I_Y columns) and as an array (A from fix): the
    # same figures; the lines of the residuals are those of the text written.
    rows = program_rows(DATA)
    array = np.array([[r["alpha1"], r["alpha2"], r["I_Y"]] for r in rows])
    for got in (m.estimate(rows), m.estimate(array, fix={"A": 90})):
        assert got.data == "<data>"
        assert without(got.json, "data", "residuals") == without(cli, "data", "residuals")
        assert [without(r, "line") for r in got.json["residuals"]] == [without(r, "line") for r in cli["residuals"]]
        assert np.array_equal(got.residuals, e.residuals)
    w0 = next(p for p in e.parameters if p.name == "w0")
    truth = truth_of(run_json("simulate", SEED, "--program", PROGRAM, "--truth", TRUTH, "--fix", "A=90",
                              "--trials", "1"))
    assert abs(w0.estimate - truth["w0"]) < 3 * w0.std


def test_simulate_and_estimate_a_three_channel_model(tmp_path):
    m = harmonid.load(TRIAD)
    assert m.channels == ["a_X", "a_Y", "a_Z"]
    # True values for every parameter; the bias group as a list.
    truth = {"b": [1e-3, -2e-3, 1.5e-3]}
    for i, name in enumerate(p for p in m.parameters if not p.startswith("b")):
        truth[name] = (-1) ** i * 1e-4 * (i + 1)
    path = tmp_path / "truth.yaml"
    path.write_text("".join(f"{k}: {v!r}\n" for k, v in truth.items()))
    data = tmp_path / "data.csv"
    cli = run_json("simulate", TRIAD, "--program", TRIAD_PROGRAM, "--truth", str(path), "--trials", "100",
                   "--seed", "3", "--write-data", str(data))
    ours = tmp_path / "ours.csv"
    s = m.simulate(TRIAD_PROGRAM, path, trials=100, seed=3, write_data=ours)
    assert s.json == cli
    assert ours.read_bytes() == data.read_bytes()
    from_dict = m.simulate(TRIAD_PROGRAM, truth, trials=100, seed=3)
    assert without(from_dict.json, "truth") == without(cli, "truth")
    assert list(s.noise.keys()) == m.channels
    # Six positions give s_i + c_i only: the command's exit status 1, here the verdict.
    assert s.interest_estimated is False
    assert {p.name: p.status for p in s.parameters}["sX"] == "not identifiable"

    cli_e = run_json("estimate", TRIAD, "--program-data", str(data))
    e = m.estimate(data)
    assert e.json == cli_e
    rows = program_rows(str(data))
    assert e.residuals.shape == (len(rows), 3)
    array = np.array([[r[c] for c in m.program_angles + m.channels] for r in rows])
    from_array = m.estimate(array)
    assert without(from_array.json, "data", "residuals") == without(cli_e, "data", "residuals")
    assert np.array_equal(from_array.residuals, e.residuals)


def test_simulate_and_estimate_a_model_with_mountings(tmp_path):
    name = "gyro-triad-single-axis-mountings"
    m = harmonid.load(name)
    # The copies per mounting are the model's channels; a position measures the written ones.
    assert m.channels[:3] == ["W_X@M=0", "W_Y@M=0", "W_Z@M=0"] and len(m.channels) == 9
    assert m.data_channels == ["W_X", "W_Y", "W_Z"]
    program = [{"t": t, "M": mount} for mount in (0, 120, 240) for t in (0, 180)]
    truth = {"b": [0.5, -0.3, 0.2], "l1": 1e-3}
    path, truth_path, data = tmp_path / "program.csv", tmp_path / "truth.yaml", tmp_path / "data.csv"
    path.write_text(m.program_csv(program))
    truth_path.write_text("b: [0.5, -0.3, 0.2]\nl1: 1.0e-3\n")
    cli = run_json("simulate", name, "--program", str(path), "--truth", str(truth_path), "--trials", "100",
                   "--seed", "5", "--write-data", str(data))
    s = m.simulate(program, truth, trials=100, seed=5)
    assert without(s.json, "program", "truth") == without(cli, "program", "truth")
    assert s.consistent and s.rank == 14
    assert list(s.noise.keys()) == m.data_channels

    cli_e = run_json("estimate", name, "--program-data", str(data))
    e = m.estimate(data)
    assert e.json == cli_e
    assert e.residuals.shape == (6, 3) and e.dof == 18 - 14
    rows = program_rows(str(data))
    array = np.array([[r[c] for c in m.program_angles + m.data_channels] for r in rows])
    from_array = m.estimate(array)
    assert without(from_array.json, "data", "residuals") == without(cli_e, "data", "residuals")
    assert np.array_equal(from_array.residuals, e.residuals)
    # A value of M that is not one of the mountings: the command's message, named <program>.
    bad = [{"t": 0, "M": 60}]
    path.write_text(m.program_csv(bad))
    want = cli_message("simulate", name, "--program", str(path), "--truth", str(truth_path))
    assert "M = 60" in want and "is not one of its values (0, 120, 240)" in want
    with pytest.raises(harmonid.InputError) as err:
        m.simulate(bad, truth, trials=10)
    assert str(err.value) == want.replace(str(path), "<program>")


def test_compare_is_the_commands():
    m = harmonid.load(SEED)
    cli = run_json("design", SEED, "--compare", "--grid", "alpha2=5", "--step", "10", "--starts", "2")
    c = m.compare(grid={"alpha2": 5}, step=10, starts=2)
    assert c.json == cli
    # alpha1 at its minimum, 3; alpha2 from its minimum, 3, up to the 5 given.
    assert [r.counts.json for r in c.rows] == [{"alpha1": 3, "alpha2": n} for n in (3, 4, 5)]
    assert all(r.grid_vs_free <= 1 + 1e-12 for r in c.rows)
    assert c.json["resolution_deg"] == 0.01
    # On the candidates, as the command's --resolution 0.
    cli0 = run_json("design", SEED, "--compare", "--grid", "alpha2=4", "--step", "10", "--starts", "1",
                    "--resolution", "0")
    c0 = m.compare(grid={"alpha2": 4}, step=10, starts=1, resolution=0)
    assert c0.json == cli0
    assert c0.json["resolution_deg"] == 0
    assert not any(r.json["grid_refined"] or r.json["free_refined"] for r in c0.rows)


def test_compare_a_three_channel_model():
    m = harmonid.load(TRIAD)
    cli = run_json("design", TRIAD, "--compare", "--criterion", "D", "--step", "30", "--starts", "1")
    c = m.compare(criterion="D", step=30, starts=1)
    assert c.json == cli
    assert len(c.rows) >= 4


def test_bad_input_to_simulate_estimate_and_compare_is_the_commands(tmp_path):
    m = harmonid.load(SEED)
    # A truth file with a name that is not a parameter; the same as a dict, named <truth>.
    bad = tmp_path / "truth.yaml"
    bad.write_text("w0: 0.5\nnope: 1.0\n")
    want = cli_message("simulate", SEED, "--program", PROGRAM, "--truth", str(bad), "--fix", "A=90")
    assert "nope" in want
    with pytest.raises(harmonid.InputError) as e:
        m.simulate(PROGRAM, bad, fix={"A": 90})
    assert str(e.value) == want
    with pytest.raises(harmonid.InputError) as e:
        m.simulate(PROGRAM, {"w0": 0.5, "nope": 1.0}, fix={"A": 90})
    assert str(e.value) == want.replace(str(bad), "<truth>")

    for args, kwargs in ((("--trials", "0"), {"trials": 0}), (("--omit", "nope"), {"omit": "nope"}),
                         (("--set", "nope=1"), {"set": {"nope": 1}})):
        with pytest.raises(harmonid.InputError) as e:
            m.simulate(PROGRAM, TRUTH, fix={"A": 90}, **kwargs)
        assert str(e.value) == cli_message("simulate", SEED, "--program", PROGRAM, "--truth", TRUTH, "--fix",
                                           "A=90", *args)

    # Data with a column that is not a channel, and data without the channel.
    rows = program_rows(DATA)
    for bad_rows in ([dict(r, I_X=0.0) for r in rows], [without(r, "I_Y") for r in rows]):
        path = tmp_path / "data.csv"
        path.write_text(m.data_csv(bad_rows))
        want = cli_message("estimate", SEED, "--program-data", str(path))
        with pytest.raises(harmonid.InputError) as e:
            m.estimate(bad_rows)
        assert str(e.value) == want.replace(str(path), "<data>")
        with pytest.raises(harmonid.InputError) as e:
            m.estimate(path)
        assert str(e.value) == want
    with pytest.raises(harmonid.InputError) as e:
        m.estimate(np.zeros((4, 2)), fix={"A": 90})
    assert str(e.value).startswith("<data>: ") and "alpha1, alpha2, I_Y" in str(e.value)

    for grid, cli_grid in (({"beta": 3}, "beta=3"), ({"A": 3}, "A=3"), ({"alpha2": 0}, "alpha2=0")):
        with pytest.raises(harmonid.InputError) as e:
            m.compare(grid=grid)
        assert str(e.value) == cli_message("design", SEED, "--compare", "--grid", cli_grid)
    with pytest.raises(harmonid.InputError) as e:
        m.compare(criterion="Q")
    assert str(e.value) == cli_message("design", SEED, "--compare", "--criterion", "Q")


def test_every_command_checks_its_input_as_the_command_does(tmp_path):
    """The checks below the command: a constant of --set in every method, a model's shipped
    name, the bounds on starts and resolution (their places name each side's option)."""
    m = harmonid.load(SEED)
    program = os.path.join(PROGRAMS, "dtg-3x6.csv")
    truth = os.path.join(SOURCE, "models", "truth", "dtg-horizontal-stand.yaml")
    data = os.path.join(PROGRAMS, "dtg-3x6-data.csv")
    calls = [
        (lambda: m.verify(program, set={"w0": 1}), ("verify", SEED, "--program", program)),
        (lambda: m.design(positions=6, set={"w0": 1}), ("design", SEED, "--positions", "6")),
        (lambda: m.compare(set={"w0": 1}), ("design", SEED, "--compare")),
        (lambda: m.simulate(program, truth, fix={"A": 90}, set={"w0": 1}),
         ("simulate", SEED, "--program", program, "--truth", truth, "--fix", "A=90")),
        (lambda: m.estimate(data, set={"w0": 1}), ("estimate", SEED, "--program-data", data)),
        (lambda: m.report(str(tmp_path / "r.tex"), set={"w0": 1}), ("report", SEED, "-o", str(tmp_path / "r.tex"))),
    ]
    for call, args in calls:
        with pytest.raises(harmonid.InputError) as e:
            call()
        assert str(e.value) == cli_message(*args, "--set", "w0=1")
        assert str(e.value).endswith("--set w0: 'w0' is not a constant of the model dtg-horizontal-stand")
    with pytest.raises(harmonid.InputError) as e:
        harmonid.load("no/such/model.yaml")
    assert str(e.value) == cli_message("verify", "no/such/model.yaml", "--program", program)

    def what(message):
        return message.split(": ", 1)[1]
    for starts in (-1, 100001):
        for call, args in ((lambda: m.design(positions=6, fix={"A": 90}, starts=starts),
                            ("design", SEED, "--positions", "6", "--fix", "A=90")),
                           (lambda: m.compare(starts=starts), ("design", SEED, "--compare"))):
            with pytest.raises(harmonid.InputError) as e:
                call()
            assert str(e.value) == f"starts={starts}: expected 0 to 100000 random starts"
            assert what(str(e.value)) == what(cli_message(*args, f"--starts={starts}"))
    with pytest.raises(harmonid.InputError) as e:
        m.design(positions=6, fix={"A": 90}, resolution=360)
    assert what(str(e.value)) == what(cli_message("design", SEED, "--positions", "6", "--fix", "A=90",
                                                   "--resolution", "360"))
    with pytest.raises(harmonid.InputError) as e:
        m.compare(resolution=-1)
    assert what(str(e.value)) == what(cli_message("design", SEED, "--compare", "--resolution", "-1"))
