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
