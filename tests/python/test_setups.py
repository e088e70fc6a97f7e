# Setups, the object tree and parameters, compared with fgcontrol-cli.
import pathlib

import pytest

import fgcontrol
from conftest import EXAMPLES, run_cli


def cli_parameters(setup_path, object_name):
    """The parameters `fgcontrol-cli info --params` prints for one object: {name: text}."""
    _, out, _ = run_cli("info", setup_path, "--params")
    params, inside = {}, False
    for line in out.splitlines():
        stripped = line.strip()
        if not line.startswith(" " * 4) or not stripped or "\t" in line:
            # An object line: TYPE<TAB>NAME<TAB>ID.
            fields = stripped.split("\t")
            inside = len(fields) == 3 and fields[1] == object_name
            continue
        if inside and " = " in stripped:
            name, _, value = stripped.partition(" = ")
            params[name] = value
    return params


def test_load_walks_the_tree_like_the_cli():
    s = fgcontrol.load(str(EXAMPLES / "default.xml"))
    _, out, _ = run_cli("info", EXAMPLES / "default.xml")
    # Every object line after the setup line: TYPE<TAB>NAME<TAB>ID, depth first.
    cli_objects = [tuple(line.strip().split("\t")) for line in out.splitlines()[1:] if line.strip()]
    ours = [(o.type, o.name, str(o.id)) for o in s.objects()]
    assert ours == cli_objects


def test_find_by_name_and_type():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    g = s.find("graph")
    assert isinstance(g, fgcontrol.FactorGraph) and g.name == "graph"
    assert s.find("no such object") is None
    assert [o.name for o in s.find_all(type="FactorGraph")] == ["graph"]
    # A type finds its subclasses: the simulated pendulum is a DataModel.
    models = s.find_all(type="DataModel")
    assert [m.type for m in models] == ["SimulatedPendulum"]
    assert isinstance(models[0], fgcontrol.Pendulum)
    assert [v.name for v in g.find_all(type="VariableNode")] == ["A", "A+1", "S", "M"]
    assert [o.type for o in s.find_all(name="A")] == ["DataVariable", "VariableNode"]
    with pytest.raises(fgcontrol.Error, match="unknown type 'NoSuchType'"):
        s.find_all(type="NoSuchType")


def test_parameters_read_as_the_cli_prints_them():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    for name in ["trainer", "pendulum", "evaluation", "pendulum-d"]:
        obj = s.find(name)
        ours = obj.parameters()
        cli = cli_parameters(EXAMPLES / "pendulum-d.xml", name)
        assert set(cli) <= set(ours), name
        for key, text in cli.items():
            value = ours[key]
            if isinstance(value, fgcontrol.Object):  # a link: the CLI prints "NAME (ID)"
                assert text == f"{value.name} ({value.id})", key
            elif isinstance(value, bool):
                assert text == ("true" if value else "false"), key
            elif isinstance(value, (int, float)):
                assert float(text) == pytest.approx(value, rel=1e-12), key
            else:
                assert text == value, key


def test_set_parameters_and_save_atomically(workdir):
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    trainer = s.find("trainer")
    assert trainer["rounds"] == 10
    trainer["rounds"] = 20
    s.find("pendulum")["gravity"] = 12.5
    s.find("evaluation")["targetCount"] = 7
    trainer["name"] = "renamed trainer"
    assert trainer.name == "renamed trainer"
    s.save("out.xml")
    assert s.path == "out.xml"
    assert sorted(p.name for p in workdir.iterdir()) == ["out.data", "out.xml"]
    params = cli_parameters(workdir / "out.xml", "renamed trainer")
    assert params["rounds"] == "20"
    again = fgcontrol.load("out.xml")
    assert again.find("renamed trainer")["rounds"] == 20
    assert again.find("pendulum")["gravity"] == 12.5
    assert again.find("evaluation")["targetCount"] == 7


def test_bad_parameter_names_and_values_raise_one_line():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    trainer = s.find("trainer")
    with pytest.raises(fgcontrol.Error, match=r"no parameter 'round' \(it has: name, graph, dataModel"):
        trainer["round"]
    for value, problem in [(-3, "outside the allowed range"), ("many", "expected an integer"),
                           (2.5, "expected an integer"), (True, "expected an integer"),
                           (2**40, "does not fit a 32-bit integer")]:
        with pytest.raises(fgcontrol.Error, match=problem) as raised:
            trainer["rounds"] = value
        message = str(raised.value)
        assert "\n" not in message
        assert message.startswith(f"object {trainer.id} (GraphTrainer): parameter 'rounds': ")
    assert trainer["rounds"] == 10  # unchanged
    with pytest.raises(fgcontrol.Error, match="unknown value 'sometimes'; expected one of"):
        s.find("A")["encoding"] = "sometimes"
    s.find("A")["encoding"] = "linear"
    assert s.find("A")["encoding"] == "linear"
    s.find("A")["encoding"] = 0  # by index, as the editor's combo box: the first value
    assert s.find("A")["encoding"] == "singleState"
    with pytest.raises(fgcontrol.Error, match="unknown value '3'; expected one of: singleState, populationCode, linear"):
        s.find("A")["encoding"] = 3
    with pytest.raises(fgcontrol.Error, match="read-only"):
        trainer["stepsDone"] = 3
    with pytest.raises(fgcontrol.Error, match="expected True or False"):
        s.find("pendulum-d")["skipTrainingIfTrained"] = 1


def test_missing_and_broken_files_give_the_cli_message(workdir):
    with pytest.raises(fgcontrol.Error) as raised:
        fgcontrol.load("missing.xml")
    status, _, err = run_cli("info", "missing.xml", check=False)
    assert status == 2
    assert err.strip() == f"fgcontrol-cli info: {raised.value}"
    pathlib.Path("broken.xml").write_text("<fgcontrol>\n  <object type='FactorGraph'\n")
    with pytest.raises(fgcontrol.Error) as raised:
        fgcontrol.load("broken.xml")
    _, _, err = run_cli("info", "broken.xml", check=False)
    assert err.strip() == f"fgcontrol-cli info: {raised.value}"
    assert raised.value.file == "broken.xml" and raised.value.line is not None


def test_new_setup_add_and_remove(workdir):
    s = fgcontrol.Setup()
    assert s.path is None
    g = s.add("FactorGraph", "g")
    assert isinstance(g, fgcontrol.FactorGraph) and g.parent == s.root
    with pytest.raises(fgcontrol.Error, match="unknown type 'Nope'"):
        s.add("Nope")
    with pytest.raises(fgcontrol.Error, match="cannot be placed inside"):
        s.add("FactorGraph", "inner", parent=g.add_variable("x"))
    with pytest.raises(fgcontrol.Error, match="has not been loaded or saved yet"):
        s.save()
    x = g.variable("x")
    s.remove(x)
    with pytest.raises(fgcontrol.Error, match="no longer in its setup"):
        x.states
    assert g.variables() == []
    s.save("new.xml")
    _, out, _ = run_cli("info", "new.xml")
    assert "FactorGraph\tg\t" in out


def test_links_are_objects():
    s = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml"))
    trainer = s.find("trainer")
    graph = s.find("graph")
    assert trainer["graph"] == graph and trainer.graph == graph
    assert trainer["dataModel"] == s.find("pendulum")
    with pytest.raises(fgcontrol.Error, match="cannot link to a VariableNode, a FactorGraph is required"):
        trainer["graph"] = graph.variable("A")
    with pytest.raises(fgcontrol.Error, match="expected an object of this setup or None"):
        trainer["graph"] = "graph"
    with pytest.raises(fgcontrol.Error, match="belongs to another setup"):
        trainer["graph"] = fgcontrol.load(str(EXAMPLES / "pendulum-d.xml")).find("graph")
    assert trainer["graph"] == graph
    trainer["graph"] = None
    assert trainer.graph is None
    with pytest.raises(fgcontrol.Error, match="GraphTrainer"):
        trainer.train(rounds=1)
    # A second trainer, linked from Python, trains the same graph.
    other = s.add("GraphTrainer", "second trainer")
    other["graph"] = graph
    other["dataModel"] = s.find("pendulum")
    counting = s.add("CountingTrainer", "counting 2", parent=other)
    counting["factor"] = graph.factor("P(A,A+1,S,M)")
    s.find("pendulum").explore(500)
    assert len(other.train(rounds=1)) == 1 and other.steps_done == 1
