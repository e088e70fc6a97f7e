# Every inference method through the graph's one seam, compared with
# fgcontrol-cli and with libDAI's stored reference results.
import pathlib

import numpy as np
import pytest

import fgcontrol
from conftest import EXAMPLES, LIBDAI, cli_infer, run_cli

# Every registered method with its defaults, and some of their settings.
SETTINGS = sorted(fgcontrol.inference_methods()) + [
    "bp[schedule=parallel]", "bp[schedule=residual,tol=1e-12]", "bp[loopy=1,damping=0.2]", "bp[threads=2]",
    "maxprod[schedule=residual]", "exact[maxentries=1000]"]


def test_inference_methods_describe_the_registry():
    methods = fgcontrol.inference_methods()
    assert {"bp", "maxprod", "exact", "exact-map"} <= set(methods)
    assert methods["exact-map"]["decodes_map"] and not methods["bp"]["decodes_map"]
    bp = methods["bp"]["settings"]
    assert list(bp) == ["schedule", "tol", "maxiter", "damping", "threads", "loopy"]
    # The defaults are what a graph's canonical settings spell out.
    g = fgcontrol.Setup().add("FactorGraph", "g")
    g.inference = "bp"
    assert g.inference == "bp[" + ",".join(f"{k}={v['default']}" for k, v in bp.items()) + "]"


@pytest.mark.parametrize("settings", SETTINGS)
def test_default_setup_matches_the_cli(settings):
    s = fgcontrol.load(str(EXAMPLES / "default.xml"))
    g = s.find("sprinkler")
    r = g.infer(settings)
    cli = cli_infer(EXAMPLES / "default.xml", "--graph", "sprinkler", "--method", settings)
    assert g.inference == r.settings  # the graph keeps the settings, as in the editor
    assert r.log_z == pytest.approx(cli["logZ"], abs=1e-12)
    assert r.converged == cli["converged"] and r.iterations == cli["iterations"]
    assert set(r.marginals()) == set(cli["marginals"])
    for name, p in cli["marginals"].items():
        np.testing.assert_allclose(r.marginal(name), p, atol=1e-12)
    if cli["map"] is not None:
        assert [r.map[v.name] for v in g.variables()] == cli["map"]


def test_messages_where_the_method_keeps_them():
    g = fgcontrol.load(str(EXAMPLES / "default.xml")).find("sprinkler")
    r = g.infer("bp")
    assert r.has_messages
    rain = g.variable("rain")
    product = np.ones(2)
    for f in rain.factors():
        msg = r.factor_to_variable(f, rain)
        assert msg.shape == (2,) and not msg.flags.writeable
        product *= msg
    # BP's belief is the normalised product of the incoming messages.
    np.testing.assert_allclose(product / product.sum(), r.marginal(rain), atol=1e-9)
    assert r.variable_to_factor("rain", "P(rain|cloudy)").shape == (2,)
    with pytest.raises(fgcontrol.Error, match="is not connected to variable"):
        r.factor_to_variable("P(cloudy)", "rain")
    with pytest.raises(fgcontrol.Error, match="computes no factor beliefs"):
        g.infer("exact-map").belief("P(rain|cloudy)")
    exact = g.infer("exact")
    np.testing.assert_allclose(exact.belief("P(rain|cloudy)").sum(axis=1), exact.marginal("rain"), atol=1e-12)
    assert not exact.has_messages
    with pytest.raises(fgcontrol.Error, match="keeps no messages"):
        exact.factor_to_variable("P(rain|cloudy)", "rain")


def read_reference(path):
    ref = {"marginals": {}}
    for line in pathlib.Path(path).read_text().splitlines():
        fields = line.split("\t")
        if fields[0] == "logZ":
            ref["logZ"] = float(fields[1])
        elif fields[0] == "var":
            ref["marginals"][fields[1]] = [float(p) for p in fields[2].split(",")]
    return ref


REFERENCES = sorted(p for p in (LIBDAI / "reference").glob("*.tsv")
                    if p.name.endswith((".exact.tsv", ".jtree.tsv")))


@pytest.mark.parametrize("reference", REFERENCES, ids=lambda p: p.name)
def test_libdai_reference_marginals(reference):
    graph_name = reference.name.split(".")[0]
    g = fgcontrol.read_model(str(LIBDAI / f"{graph_name}.fg"))
    r = g.infer("exact")
    ref = read_reference(reference)
    assert r.log_z == pytest.approx(ref["logZ"], abs=1e-9 * max(1.0, abs(ref["logZ"])))
    for label, p in ref["marginals"].items():
        np.testing.assert_allclose(r.marginal(label), p, atol=1e-9)


UAI = sorted((LIBDAI.parent / "uai").glob("*.uai"))


@pytest.mark.parametrize("model", UAI, ids=lambda p: p.stem)
def test_uai_reference_marginals(model):
    """The UAI 2014 instances with their evidence against the competition's
    exact marginals (.MAR, 6 digits) and log10 Z (.PR, 3 decimals)."""
    g = fgcontrol.read_model(str(model))
    evid = [int(t) for t in pathlib.Path(f"{model}.evid").read_text().split()]
    for variable, state in zip(evid[1::2], evid[2::2]):
        g.variable(str(variable)).clamp(state)  # a .uai variable's label is its index
    r = g.infer("exact")
    tokens = pathlib.Path(f"{model}.MAR").read_text().split()
    assert tokens[0] == "MAR"
    position = 2
    for index in range(int(tokens[1])):
        states = int(tokens[position])
        expected = [float(t) for t in tokens[position + 1:position + 1 + states]]
        position += 1 + states
        np.testing.assert_allclose(r.marginal(str(index)), expected, atol=1e-5)
    log10_z = float(pathlib.Path(f"{model}.PR").read_text().split()[1])
    assert r.log_z / np.log(10.0) == pytest.approx(log10_z, abs=1e-3)


def test_errors_carry_the_cli_message(tmp_path):
    bad = tmp_path / "bad.fg"
    bad.write_text("1\n\n2\n0 1\n2 2\n")  # the factor's table is missing
    with pytest.raises(fgcontrol.Error) as raised:
        fgcontrol.read_model(str(bad))
    _, _, err = run_cli("infer", bad, check=False)
    assert err.strip() == f"fgcontrol-cli infer: {raised.value}"
    assert raised.value.file == str(bad) and raised.value.line is not None
    missing = tmp_path / "missing.fg"
    with pytest.raises(fgcontrol.Error) as raised:
        fgcontrol.read_model(str(missing))
    _, _, err = run_cli("infer", missing, check=False)
    assert err.strip() == f"fgcontrol-cli infer: {raised.value}"
    g = fgcontrol.load(str(EXAMPLES / "default.xml")).find("sprinkler")
    before = g.inference
    for settings in ["bp[tol=-1]", "bp[schedule=sideways]", "nosuchmethod", "bp[tol=1"]:
        with pytest.raises(fgcontrol.Error) as raised:
            g.infer(settings)
        _, _, err = run_cli("infer", EXAMPLES / "default.xml", "--graph", "sprinkler", "--method", settings,
                            check=False)
        # The same problem, named by the CLI as its option and here as the graph's parameter.
        assert raised.value.problem in err, settings
        assert g.inference == before  # nothing half-applied
