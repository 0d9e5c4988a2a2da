"""evoball.gp: languages, individuals, evaluators and Evolution with a Python fitness."""

import numpy as np
import pytest

import evoball
from evoball import gp

CASES = np.random.default_rng(1234).random((32, 4))
WANT = (CASES[:, 0] >= CASES[:, 1]).astype(np.uint32) | ((CASES[:, 2] >= 0.5) * 2).astype(np.uint32)


def hits(individual):
    got = individual.controller_bits(CASES)
    return float(np.sum((got & 1) == (WANT & 1)) + np.sum((got & 2) == (WANT & 2)))


PARAMS = {"population": 24, "generations": 6}


def language():
    return gp.controller_language(["s0", "s1", "s2", "s3"], trees=2)


def test_language_and_parsing():
    lang = language()
    assert lang.num_trees == 2
    assert {"AND", "GE", "s0", "s3"} <= set(lang.primitives)
    ind = lang.parse("(ROOT (GE s0 s1) (GE s2 0.5))")
    assert ind.num_trees == 2 and ind.size == 6
    assert hits(ind) == 64.0
    assert str(ind) == ind.sexpr
    with pytest.raises(evoball.InputError):
        lang.parse("(ROOT (GE s0 s9) (GE s2 0.5))")
    with pytest.raises(evoball.InputError):
        ind.controller_bits(np.zeros((3, 5)))


def test_evolution_with_a_python_fitness_improves_and_is_deterministic():
    def run():
        e = gp.Evolution(PARAMS, language(), hits, seed=77)
        assert e.best is None and e.generation == -1
        e.run()
        return e

    a, b = run(), run()
    assert a.done and a.generation == 6
    assert a.best.sexpr == b.best.sexpr and a.best.fitness == b.best.fitness
    assert a.best.fitness > a.stats[0]["mean"]
    assert len(a.population) == 24 and all(p.evaluated for p in a.population)
    assert a.evaluations == b.evaluations > 24


def test_batch_fitness_gives_the_same_run():
    calls = []

    def batch(individuals):
        calls.append(len(individuals))
        return np.array([hits(i) for i in individuals])

    a = gp.Evolution(PARAMS, language(), hits, seed=77)
    a.run()
    b = gp.Evolution(PARAMS, language(), batch, batch=True, seed=77)
    b.run()
    assert a.best.sexpr == b.best.sexpr
    assert calls[0] == 24 and len(calls) > 1


def test_fitness_errors_propagate():
    def boom(individual):
        raise ZeroDivisionError("my fitness")

    e = gp.Evolution(PARAMS, language(), boom)
    with pytest.raises(ZeroDivisionError, match="my fitness"):
        e.step()
    with pytest.raises(evoball.InputError, match="cannot continue"):
        e.step()
    wrong = gp.Evolution(PARAMS, language(), lambda inds: [1.0], batch=True)
    with pytest.raises(evoball.InputError, match="returned 1 values"):
        wrong.step()
    with pytest.raises(evoball.InputError):
        gp.Evolution({"population": 0}, language(), hits)
    with pytest.raises(evoball.InputError) as err:
        gp.Evolution({"populaton": 10}, language(), hits)
    assert err.value.key == "populaton"
    with pytest.raises(evoball.InputError):
        gp.Evolution(PARAMS, language(), 3)


def test_save_and_load_state():
    a = gp.Evolution(PARAMS, language(), hits, seed=5)
    a.step()
    a.step()
    b = gp.Evolution(PARAMS, language(), hits, seed=5)
    b.load_state(a.save_state())
    a.step()
    b.step()
    assert a.best.sexpr == b.best.sexpr
    assert [p.sexpr for p in a.population] == [p.sexpr for p in b.population]
    assert [p.fitness for p in a.population] == [p.fitness for p in b.population]


def test_classifier_language_and_batch_classify():
    lang = gp.classifier_language(pixels=8)
    ind = lang.parse("(ROOT (- MAX MIN))")
    images = np.random.default_rng(3).random((5, 8)).astype(np.float32)
    out = ind.classify(images)
    assert out.dtype == np.float32 and out.shape == (5,)
    assert np.allclose(out, images.max(axis=1) - images.min(axis=1))


def test_module_language_matches_controllers():
    lang = gp.module_language("homing")
    assert lang.num_trees == 6 and "ball" in lang.primitives


def test_ctrl_c_interrupts_run():
    import _thread

    calls = []

    def fitness(individual):
        calls.append(1)
        if len(calls) == 30:
            _thread.interrupt_main()  # what Ctrl-C does
        return hits(individual)

    e = gp.Evolution({"population": 24, "generations": 1000}, language(), fitness)
    with pytest.raises(KeyboardInterrupt):
        e.run()
    assert e.generation < 10
