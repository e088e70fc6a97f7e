# Building and editing factor graphs, evidence, tables as numpy arrays, and
# .fg files; results compared with fgcontrol-cli on the same files.
import gc
import math

import numpy as np
import pytest

import fgcontrol
from conftest import cli_infer


def two_variable_graph():
    s = fgcontrol.Setup()
    g = s.add("FactorGraph", "pair")
    a = g.add_variable("a", 2)
    b = g.add_variable("b", 3)
    f = g.add_factor("f", [a, "b"], table=np.arange(1.0, 7.0).reshape(2, 3))
    return s, g, a, b, f


def test_table_axes_follow_the_variables():
    s, g, a, b, f = two_variable_graph()
    assert f.shape == (2, 3)
    assert [v.name for v in f.variables()] == ["a", "b"]
    table = f.table
    assert table[1, 2] == 6.0 and table[0, 1] == 2.0
    # Clamping both variables leaves one entry: log Z is its log.
    a.clamp(1)
    b.clamp(2)
    assert g.infer("exact").log_z == pytest.approx(math.log(6.0), abs=1e-12)
    a.clear_evidence()
    b.clear_evidence()
    r = g.infer("exact")
    assert r.log_z == pytest.approx(math.log(21.0), abs=1e-12)
    np.testing.assert_allclose(r.marginal("a"), [6 / 21, 15 / 21], atol=1e-12)
    np.testing.assert_allclose(r.marginal(b), [5 / 21, 7 / 21, 9 / 21], atol=1e-12)
    np.testing.assert_allclose(r.belief(f), np.arange(1.0, 7.0).reshape(2, 3) / 21, atol=1e-12)


def test_table_is_a_copy_and_results_are_views():
    s, g, a, b, f = two_variable_graph()
    t = f.table
    t[0, 0] = 100.0
    assert f.table[0, 0] == 1.0  # the factor is unchanged
    r = g.infer("exact")
    m = r.marginal("a")
    assert not m.flags.writeable and not m.flags.owndata
    with pytest.raises(ValueError):
        m[0] = 1.0
    before = m.copy()
    # The view keeps the result alive after the graph, the setup and the
    # result object are gone, and later runs do not change it.
    f.table = np.ones((2, 3))
    g.infer("exact")
    del r, f, g, a, b, s
    gc.collect()
    np.testing.assert_array_equal(m, before)


def test_setting_tables_checks_shape_and_values():
    s, g, a, b, f = two_variable_graph()
    with pytest.raises(fgcontrol.Error, match=r"shape \(3, 2\) does not fit; expected shape \(2, 3\)"):
        f.table = np.ones((3, 2))
    with pytest.raises(fgcontrol.Error, match="expected an array of numbers"):
        f.table = "abc"
    with pytest.raises(fgcontrol.Error) as raised:
        f.table = -np.ones((2, 3))
    assert raised.value.problem and "\n" not in str(raised.value)
    np.testing.assert_array_equal(f.table, np.arange(1.0, 7.0).reshape(2, 3))
    # A factor whose table does not fit is not added at all.
    with pytest.raises(fgcontrol.Error, match="does not fit"):
        g.add_factor("g", [a], table=[1.0, 2.0, 3.0])
    assert [x.name for x in g.factors()] == ["f"]
    with pytest.raises(fgcontrol.Error, match="no variable named 'c'"):
        g.add_factor("h", ["c"])
    with pytest.raises(fgcontrol.Error, match="given twice"):
        g.add_factor("h", [a, a])


def test_resize_connect_and_disconnect():
    s, g, a, b, f = two_variable_graph()
    b.states = 4
    assert f.shape == (2, 4)
    with pytest.raises(fgcontrol.Error):
        b.states = 0
    assert b.states == 4
    c = g.add_variable("c", 2)
    f.connect(c)
    assert f.shape == (2, 4, 2)
    # The new axis is a copy along c, so summing it out gives back the table.
    before = f.table[:, :, 0].copy()
    f.disconnect("c")
    np.testing.assert_allclose(f.table, 2 * before)
    assert [x.name for x in c.factors()] == []


def test_hard_and_soft_evidence():
    s, g, a, b, f = two_variable_graph()
    a.clamp(0)
    assert a.clamped == 0
    np.testing.assert_array_equal(a.evidence, [1.0, 0.0])
    np.testing.assert_allclose(g.infer("exact").marginal("b"), [1 / 6, 2 / 6, 3 / 6], atol=1e-12)
    b.set_evidence([0.5, 0.0, 1.0])
    assert a.clamped == 0 and b.clamped is None
    r = g.infer("exact")
    np.testing.assert_allclose(r.marginal("b"), [0.5 / 3.5, 0, 3 / 3.5], atol=1e-12)
    assert r.log_z == pytest.approx(math.log(3.5), abs=1e-12)
    with pytest.raises(fgcontrol.Error, match=r"shape \(2,\) does not fit; expected shape \(3,\)"):
        b.set_evidence([1.0, 1.0])
    with pytest.raises(fgcontrol.Error):
        a.clamp(5)
    a.clear_evidence()
    assert a.evidence is None


def build_sprinkler():
    """The sprinkler network of examples/default.xml, from scratch."""
    s = fgcontrol.Setup()
    g = s.add("FactorGraph", "sprinkler")
    for name in ["cloudy", "sprinkler", "rain", "wet"]:
        g.add_variable(name, 2)
    g.add_factor("P(cloudy)", ["cloudy"], table=[0.5, 0.5])
    g.add_factor("P(sprinkler|cloudy)", ["sprinkler", "cloudy"], table=[[0.5, 0.9], [0.5, 0.1]])
    g.add_factor("P(rain|cloudy)", ["rain", "cloudy"], table=[[0.8, 0.2], [0.2, 0.8]])
    wet = np.empty((2, 2, 2))
    wet[1] = [[0.0, 0.9], [0.9, 0.99]]
    wet[0] = 1 - wet[1]
    g.add_factor("P(wet|sprinkler,rain)", ["wet", "sprinkler", "rain"], table=wet)
    return s, g


@pytest.mark.parametrize("method", ["bp", "exact", "maxprod", "exact-map"])
def test_built_graph_saved_and_inferred_by_the_cli(workdir, method):
    s, g = build_sprinkler()
    g.variable("wet").clamp(1)
    g.variable("cloudy").set_evidence([0.3, 0.7])
    s.save("sprinkler.xml")
    r = g.infer(method)
    cli = cli_infer("sprinkler.xml", "--method", method)
    assert r.log_z == pytest.approx(cli["logZ"], abs=1e-12)
    for name, p in cli["marginals"].items():
        np.testing.assert_allclose(r.marginal(name), p, atol=1e-12)
    if cli["map"] is not None:
        assert [r.map[v.name] for v in g.variables()] == cli["map"]
    else:
        assert r.map is None


def test_write_and_read_fg(workdir):
    s, g = build_sprinkler()
    g.write_model("sprinkler.fg")
    m = fgcontrol.read_model("sprinkler.fg")
    assert m.name == "sprinkler" and isinstance(m, fgcontrol.FactorGraph)
    # .fg labels are the variables' indices.
    assert [v.name for v in m.variables()] == ["0", "1", "2", "3"]
    for f, h in zip(g.factors(), m.factors()):
        np.testing.assert_array_equal(f.table, h.table)
    ours = m.infer("exact")
    cli = cli_infer("sprinkler.fg", "--method", "exact")
    assert ours.log_z == pytest.approx(cli["logZ"], abs=1e-12)
    for label, p in cli["marginals"].items():
        np.testing.assert_allclose(ours.marginal(label), p, atol=1e-12)
    with pytest.raises(fgcontrol.Error, match="writes .fg files only"):
        g.write_model("sprinkler.uai")
