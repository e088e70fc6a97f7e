# Shared fixtures of the fgcontrol tests: where the sources and fgcontrol-cli
# are (CTest passes them in the environment), and the CLI's results to
# compare with.
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("FGC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE_DIR / "examples"
LIBDAI = SOURCE_DIR / "tests" / "data" / "libdai"
CLI = os.environ.get("FGC_CLI", str(SOURCE_DIR / "build" / "src" / "cli" / "fgcontrol-cli"))


def run_cli(*args, check=True):
    """Runs fgcontrol-cli; returns (status, stdout, stderr)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and done.returncode != 0:
        raise AssertionError(f"fgcontrol-cli {' '.join(map(str, args))} failed: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


def cli_infer(model, *options):
    """`fgcontrol-cli infer`'s output: {'logZ': float, 'marginals': {label: [p...]}, 'map': [...] or None,
    'converged': bool, 'iterations': int}."""
    _, out, _ = run_cli("infer", model, *options)
    result = {"marginals": {}, "map": None}
    for line in out.splitlines():
        key, _, rest = line.partition("\t")
        if key == "logZ":
            result["logZ"] = float(rest)
        elif key == "map":
            result["map"] = [int(s) for s in rest.split()]
        elif key == "converged":
            flag, iterations = rest.split("\t")
            result["converged"] = flag == "yes"
            result["iterations"] = int(iterations)
        else:
            result["marginals"][key] = [float(p) for p in rest.split()]
    return result


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A temporary current directory: nothing a test writes lands in the source tree."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
