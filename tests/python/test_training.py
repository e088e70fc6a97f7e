# Training, the simulated pendulum and the experiments, compared with
# `fgcontrol-cli run` on the same (smaller) setups.
import json
import threading

import numpy as np
import pytest

import fgcontrol
from conftest import EXAMPLES, run_cli


def without_timings(value):
    """Metrics without the wall-clock ones, which differ from run to run."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k and not k.endswith("_ms")}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def cli_metrics(setup_path, name):
    run_cli("run", setup_path, "--results", "results.json", "--quiet")
    with open("results.json") as f:
        reports = json.load(f)["experiments"]
    return next(r["metrics"] for r in reports if r["name"] == name)


def smaller(example, experiment_type, changes):
    s = fgcontrol.load(str(EXAMPLES / example))
    experiment = s.find_all(type=experiment_type)[0]
    for object_name, parameters in changes.items():
        target = experiment if object_name is None else s.find(object_name)
        for key, value in parameters.items():
            target[key] = value
    s.save("small.xml")
    return s, experiment


EXPERIMENTS = {
    "pendulum": ("pendulum-d.xml", "PendulumExperiment",
                 {None: {"trainingPoints": 2000}, "evaluation": {"targetCount": 10}}),
    "pendulum-em": ("pendulum-e.xml", "PendulumExperiment",
                    {None: {"trainingPoints": 1000, "trainingRounds": 3}, "evaluation": {"targetCount": 10}}),
    "hnn": ("hnn-random.xml", "HnnExperiment",
            {None: {"worlds": 2, "trainingSteps": 2000, "evaluationInterval": 1000, "phaseTwoStart": 1000}}),
    "katana": ("katana-ik.xml", "KatanaExperiment",
               {None: {"trainingPoints": 1000, "trainingRounds": 2}, "katana-ik evaluation": {"targetCount": 20}}),
}


@pytest.mark.parametrize("kind", sorted(EXPERIMENTS))
def test_experiment_metrics_match_the_cli(workdir, kind):
    example, experiment_type, changes = EXPERIMENTS[kind]
    s, experiment = smaller(example, experiment_type, changes)
    assert isinstance(experiment, fgcontrol.Experiment)
    assert experiment.metrics == {}
    ours = experiment.run()
    assert ours == experiment.metrics
    theirs = cli_metrics("small.xml", experiment.name)
    assert without_timings(ours) == without_timings(theirs)


def test_experiment_options_only_for_hnn(workdir):
    s, experiment = smaller(*EXPERIMENTS["pendulum"])
    with pytest.raises(fgcontrol.Error, match="apply only to an HnnExperiment"):
        experiment.run(first_worlds=1)


def test_graph_trainer_rounds(workdir):
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    pendulum = s.find("pendulum")
    assert pendulum.recorded_steps == 0
    recorded = pendulum.explore(1500)
    assert recorded == pendulum.recorded_steps > 0
    trainer = s.find("trainer")
    assert trainer.graph == s.find("graph") and trainer.data_model == pendulum
    before = trainer.log_likelihood()
    rounds = trainer.train(rounds=2)
    assert [r["points"] for r in rounds] == [pendulum.data_points] * 2
    assert trainer.steps_done == 2
    assert trainer.history == [r["log_likelihood"] for r in rounds]
    # The first round starts from the untrained table; counting the data
    # makes it more likely.
    assert rounds[0]["log_likelihood"] == pytest.approx(before, rel=1e-12)
    assert trainer.log_likelihood() > before
    # The trained factor is what a saved setup holds for the CLI.
    s.save("trained.xml")
    table = s.find("P(A,A+1,S,M)").table
    assert np.array_equal(fgcontrol.load("trained.xml").find("P(A,A+1,S,M)").table, table)
    with pytest.raises(fgcontrol.Error, match="rounds must be at least 1"):
        trainer.train(rounds=0)


def test_trainer_without_data_fails_with_its_message():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    with pytest.raises(fgcontrol.Error, match=r"GraphTrainer") as raised:
        s.find("trainer").train(rounds=1)
    assert "\n" not in str(raised.value)


def test_simulated_pendulum_steps():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    p = s.find("pendulum")
    assert isinstance(p, fgcontrol.Pendulum)
    assert p.quantities == ["angle", "speed", "motor"]
    start = p.observation
    assert start == {"angle": 0.0, "speed": 0.0, "motor": 0.0}
    p.recording = True
    p.motor_command = 1.0
    # Each step records the state it starts from with the command it applies.
    before = []
    for _ in range(10):
        before.append(p.observation)
        obs = p.step()
    # Full torque from rest at the bottom turns the blade forwards.
    assert obs["speed"] > 0 and 0 < obs["angle"] < 180
    assert p.recorded_steps == 10
    trace = p.trace()
    assert trace.shape == (10, 3)
    np.testing.assert_allclose(trace, [[o["angle"], o["speed"], o["motor"]] for o in before])
    assert p.step(5) != obs and p.recorded_steps == 15
    with pytest.raises(fgcontrol.Error, match=r"in \[-1, 1\]"):
        p.motor_command = 2.0
    with pytest.raises(fgcontrol.Error, match="at least 1"):
        p.step(0)


def test_long_work_releases_the_gil_and_marks_the_setup_busy():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    pendulum = s.find("pendulum")
    pendulum.explore(3000)
    trainer = s.find("trainer")
    failures = []

    def train():
        try:
            trainer.train(rounds=40)
        except Exception as e:  # reported by the main thread
            failures.append(e)

    worker = threading.Thread(target=train)
    worker.start()
    refused = None
    # While the worker trains without the GIL, this thread runs, and every
    # use of the setup is refused instead of racing with the training.
    while worker.is_alive() and refused is None:
        try:
            pendulum.recorded_steps
        except fgcontrol.Error as e:
            refused = e
    worker.join()
    assert not failures
    assert refused is not None and "the setup is busy (training with 'trainer'" in str(refused)
    assert trainer.steps_done == 40
    assert pendulum.recorded_steps > 0  # usable again


def test_different_setups_run_in_parallel(workdir):
    smaller(*EXPERIMENTS["pendulum"])  # writes small.xml
    alone = fgcontrol.load("small.xml").find("pendulum-d").run()
    experiments = [fgcontrol.load("small.xml").find("pendulum-d") for _ in range(2)]
    results = [None, None]

    def run(i):
        results[i] = experiments[i].run()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [without_timings(r) for r in results] == [without_timings(alone)] * 2


def test_em_training_does_not_lower_the_likelihood():
    # pendulum-e: a hidden variable H between two factors, one EM trainer
    # each; they take turns, and on this tree every M-step is exact.
    s = fgcontrol.load(str(EXAMPLES / "pendulum-e.xml"))
    s.find("pendulum").explore(1000)
    trainer = s.find("trainer")
    assert [t.type for t in trainer.children] == ["EMTrainer", "EMTrainer"]
    rounds = trainer.train(rounds=4)
    history = [r["log_likelihood"] for r in rounds] + [trainer.log_likelihood()]
    assert all(r["exact"] for r in rounds)
    for before, after in zip(history, history[1:]):
        assert after >= before - 1e-9 * abs(before)
    assert history[-1] > history[0]


def test_training_and_exploring_match_the_cli(workdir):
    # Exploring: the same trace as `fgcontrol-cli explore`.
    s = fgcontrol.load(str(EXAMPLES / "pendulum-e.xml"))
    pendulum = s.find("pendulum")
    assert pendulum.explore(1000) == 1000
    run_cli("explore", EXAMPLES / "pendulum-e.xml", "--points", 1000, "--save", "cli-explored.xml")
    np.testing.assert_array_equal(pendulum.trace(), fgcontrol.load("cli-explored.xml").find("pendulum").trace())
    # Training: the same rounds, likelihoods and tables as `fgcontrol-cli train`.
    s.save("explored.xml")
    _, out, _ = run_cli("train", "explored.xml", "--rounds", 3, "--save", "cli-trained.xml")
    trainer = s.find("trainer")
    rounds = trainer.train(rounds=3)
    printed = dict(line.split("\t") for line in out.splitlines() if "\t" in line)
    assert float(printed["log_likelihood"]) == pytest.approx(rounds[-1]["log_likelihood"], rel=1e-15)
    theirs = fgcontrol.load("cli-trained.xml")
    assert theirs.find("trainer").history == trainer.history
    for factor in ["F(A,A+1,H)", "G(H,S,M)"]:
        np.testing.assert_array_equal(theirs.find(factor).table, s.find(factor).table)


def test_trace_csv_round_trip_and_the_cli_read_the_same_file(workdir):
    s = fgcontrol.load(str(EXAMPLES / "katana-ik.xml"))
    arm = s.find("arm")
    run_cli("explore", EXAMPLES / "katana-ik.xml", "--points", 300, "--save", "explored.xml")
    explored = fgcontrol.load("explored.xml").find("arm")
    explored.export_csv("arm.csv")
    # The CLI's export of the same setup is the same file.
    run_cli("export-csv", "explored.xml", "--model", "arm", "cli.csv")
    assert (workdir / "arm.csv").read_bytes() == (workdir / "cli.csv").read_bytes()
    assert arm.import_csv("arm.csv") == 0
    np.testing.assert_array_equal(arm.trace(), explored.trace())


def test_bad_trace_csv_is_refused_whole_with_the_place(workdir):
    run_cli("explore", EXAMPLES / "katana-ik.xml", "--points", 10, "--save", "explored.xml")
    run_cli("export-csv", "explored.xml", "--model", "arm", "good.csv")
    header, first, second = (workdir / "good.csv").read_text().splitlines()[:3]
    s = fgcontrol.load(str(EXAMPLES / "katana-ik.xml"))
    arm = s.find("arm")
    before = arm.trace()
    # A non-number in line 3, column 1: nothing is taken.
    (workdir / "bad.csv").write_text(f"{header}\n{first}\nx{second[second.index(','):]}\n")
    with pytest.raises(fgcontrol.Error) as error:
        arm.import_csv("bad.csv")
    assert str(error.value).startswith("bad.csv:3:1: ")
    np.testing.assert_array_equal(arm.trace(), before)
    # Out of a variable's range: refused, or clamped with a warning on request.
    (workdir / "far.csv").write_text(f"{header}\n{first}\n1e6{second[second.index(','):]}\n")
    with pytest.raises(fgcontrol.Error) as error:
        arm.import_csv("far.csv")
    assert str(error.value).startswith("far.csv:3:1: ")
    with pytest.warns(UserWarning, match="clamped"):
        assert arm.import_csv("far.csv", clamp=True) == 1
    assert arm.recorded_steps == 2
