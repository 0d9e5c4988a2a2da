"""Controller and Experiment: parsing, acting, evaluate as `evoball eval`, evolve, Ctrl-C."""

import _thread
import json

import numpy as np
import pytest

import evoball
from conftest import read_csv, run_cli

PUSHING = "configs/ball_pushing.yaml"
PRIMITIVE = "configs/primitives/pushing_s4.txt"


def test_controller_from_file_and_sexpr_agree():
    a = evoball.Controller.from_file(PRIMITIVE)
    assert a.module == "pushing"
    b = evoball.Controller.from_sexpr(a.sexpr, "pushing")
    assert b.sexpr == a.sexpr
    backend = evoball.Backend(evoball.load_config(PUSHING))
    o = backend.reset()
    for _ in range(20):
        cmd = a.act(o)
        assert cmd == b.act(o)
        assert all(0 <= c <= 7 for c in cmd)
        o = backend.step(*cmd)


def test_controller_errors():
    with pytest.raises(evoball.InputError):
        evoball.Controller.from_sexpr("(ROOT (AND", "homing")
    with pytest.raises(evoball.InputError) as e:
        evoball.Controller.from_sexpr("(ROOT ir0)", "kicking")
    assert e.value.key == "module"
    with pytest.raises(evoball.InputError):
        evoball.Controller.from_file("configs/primitives/missing.txt")


def test_evaluate_matches_evoball_eval(evoball_bin, tmp_path):
    run_cli(evoball_bin, "eval", PRIMITIVE, "--config", PUSHING, "--seed", "5",
            "--out", str(tmp_path))
    cli = read_csv(tmp_path / "trials.csv")
    experiment = evoball.Experiment(evoball.load_config(PUSHING))
    r = experiment.evaluate(evoball.Controller.from_file(PRIMITIVE), seed=5, trajectories=True)
    assert r["fitness"].dtype == np.float64 and r["fitness"].shape == (6,)
    assert r["trial"].dtype == np.int32 and r["success"].dtype == np.bool_
    for i, row in enumerate(cli):
        assert r["seed"][i] == int(row["seed"])
        assert r["fitness"][i] == pytest.approx(float(row["fitness"]), abs=1e-6)
        assert r["steps_run"][i] == int(row["steps_run"])
    assert r["combined_fitness"] == pytest.approx(float(np.mean(r["fitness"])))
    t = r["trajectories"][0]
    assert t["robot"].shape == (len(t["step"]), 3) and t["ir"].dtype == np.float32


def test_evaluate_rejects_another_module():
    experiment = evoball.Experiment(evoball.load_config("configs/ball_homing.yaml"))
    with pytest.raises(evoball.InputError) as e:
        experiment.evaluate(evoball.Controller.from_file(PRIMITIVE))
    assert e.value.key == "controller"


def small(extra=None):
    o = {"gp.population": 6, "gp.generations": 3, "trials.steps": 20,
         "trials.select_candidates": 0}
    o.update(extra or {})
    return evoball.load_config(PUSHING, o)


def test_evolve_writes_a_run_folder_and_reports_progress(tmp_path):
    seen = []
    out = tmp_path / "run"
    r = evoball.Experiment(small()).evolve(seed=3, threads=2, out=str(out),
                                           progress=seen.append)
    assert [p["generation"] for p in seen] == [0, 1, 2, 3]
    assert not r["interrupted"] and r["generation"] == 3
    assert isinstance(r["best"], evoball.Controller)
    assert r["stats"]["best"].shape == (4,)
    for name in ("config.yaml", "stats.csv", "best.sexpr", "checkpoint.state",
                 "provenance.json", "best_primitive.txt"):
        assert (out / name).exists(), name
    assert json.loads((out / "provenance.json").read_text())["status"] == "finished"
    # the same seed with one thread: the same run
    again = evoball.Experiment(small()).evolve(seed=3, threads=1, out=str(tmp_path / "again"))
    assert again["best"].sexpr == r["best"].sexpr


def test_evolve_stops_at_the_configs_stop_at_fitness(tmp_path):
    free = evoball.Experiment(small({"gp.generations": 4})).evolve(seed=3, threads=1,
                                                                   out=str(tmp_path / "free"))
    assert free["generation"] == 4
    first_best = free["stats"]["best"][0]
    assert first_best > 0
    # a target the initial population already reaches: the run ends after generation 0
    r = evoball.Experiment(small({"gp.generations": 4, "stop_at_fitness": first_best})).evolve(
        seed=3, threads=1, out=str(tmp_path / "stopped"))
    assert not r["interrupted"] and r["generation"] == 0
    assert r["stats"]["best"].shape == (1,)


def test_python_evolve_writes_the_run_folder_of_the_cli(evoball_bin, tmp_path):
    overrides = {"gp.population": 6, "gp.generations": 3, "trials.steps": 20,
                 "trials.select_candidates": 2, "trials.select_repeats": 1}
    py_out, cli_out = tmp_path / "py", tmp_path / "cli"
    r = evoball.Experiment(evoball.load_config(PUSHING, overrides)).evolve(
        seed=3, threads=1, out=str(py_out))
    args = ["evolve", PUSHING, "--seed", "3", "--threads", "1", "--quiet", "--out", str(cli_out)]
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    printed = run_cli(evoball_bin, *args)
    names = sorted(p.name for p in py_out.iterdir())
    assert names == sorted(p.name for p in cli_out.iterdir())
    for name in ("config.yaml", "stats.csv", "best.sexpr", "checkpoint.state", "best_primitive.txt",
                 "best_trials.csv", "provenance.json", "log.txt"):
        assert name in names, name
    for name in names:
        if name in ("provenance.json", "log.txt", ".lock"):
            continue
        a, b = (py_out / name).read_bytes(), (cli_out / name).read_bytes()
        if name == "stats.csv":  # the last column is wall time
            a, b = ([l.rsplit(b",", 1)[0] for l in x.splitlines()] for x in (a, b))
        if name == "checkpoint.state":  # its history holds wall times: same generation, config
            a, b = (x.split(b"\n", 1)[0].split(b" ")[2:4] for x in (a, b))
        assert a == b, name
    pa = json.loads((py_out / "provenance.json").read_text())
    pb = json.loads((cli_out / "provenance.json").read_text())
    assert pa.keys() == pb.keys()
    assert pa["status"] == pb["status"] == "finished"
    assert pa["seed"] == pb["seed"] == 3
    assert pa["inputs"] == pb["inputs"] and len(pa["inputs"]) >= 7
    # the labelled lines evolve prints, the same but for the folder
    assert r["lines"].replace(str(py_out), str(cli_out)) == printed
    assert r["summary"] and r["summary"] in printed  # the held-out check
    log = (py_out / "log.txt").read_text()
    assert " gen 3/3  best " in log and "held out: " in log


def test_ctrl_c_stops_evolve_after_the_generation_resumable(evoball_bin, tmp_path):
    out = tmp_path / "run"

    def interrupt(p):
        if p["generation"] == 1:
            _thread.interrupt_main()  # what Ctrl-C does: SIGINT's flag for the main thread

    r = evoball.Experiment(small()).evolve(seed=3, out=str(out), progress=interrupt)
    assert r["interrupted"] and r["generation"] == 1
    assert json.loads((out / "provenance.json").read_text())["status"] == "interrupted"
    run_cli(evoball_bin, "evolve", "--resume", str(out), "--quiet")
    assert json.loads((out / "provenance.json").read_text())["status"] == "finished"


def test_a_raising_progress_callback_propagates_and_marks_the_run_failed(tmp_path):
    def fail(p):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        evoball.Experiment(small()).evolve(out=str(tmp_path / "run"), progress=fail)
    status = json.loads((tmp_path / "run" / "provenance.json").read_text())["status"]
    assert status == "failed"


def test_evolve_a_non_robot_task_gives_an_individual(tmp_path):
    config = evoball.load_config("configs/bench/multiplexer6.yaml",
                                 {"gp.generations": 1, "gp.population": 100})
    r = evoball.Experiment(config).evolve(out=str(tmp_path / "mux"))
    assert isinstance(r["best"], evoball.gp.Individual)
    assert r["best_fitness"] == r["best"].fitness
