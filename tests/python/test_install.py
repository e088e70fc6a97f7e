# `cmake --install --component python` puts the module where the
# interpreter finds it and the libraries where the module finds them,
# without the build tree.
import os
import pathlib
import subprocess
import sys

from conftest import LIBDAI

BUILD_DIR = pathlib.Path(os.environ.get("FGC_BUILD_DIR", pathlib.Path(__file__).resolve().parents[2] / "build"))
CMAKE = os.environ.get("FGC_CMAKE", "cmake")

CHECK = """
import sys
import fgcontrol
g = fgcontrol.read_model(sys.argv[1])
print(fgcontrol.__file__)
print(g.infer("exact").log_z)
print("Foo" in fgcontrol.types(), "SimulatedPendulum" in fgcontrol.types())
for line in open("/proc/self/maps"):
    if "libfgc_" in line:
        print(line.split()[-1])
"""


def test_installed_module_runs_from_the_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([CMAKE, "--install", str(BUILD_DIR), "--prefix", str(prefix), "--component", "python"],
                   check=True, capture_output=True, text=True)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    assert list(site.glob("fgcontrol*.so"))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(site)
    done = subprocess.run([sys.executable, "-c", CHECK, str(LIBDAI / "alarm.fg")], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert pathlib.Path(lines[0]).parent == site
    assert abs(float(lines[1]) - -0.00019991998265833644) < 1e-9  # libDAI's exact log Z of alarm.fg
    assert lines[2] == "True True"  # every model library registered its classes
    libraries = lines[3:]
    assert libraries and all(pathlib.Path(p).parent == prefix / "lib" for p in libraries)
