"""The .deb (`cpack -G DEB`): Depends filled by dpkg-shlibdeps, and from the package's
files alone (extracted into a temporary root with dpkg-deb -x) the CLI, the Python
module and examples/emit_log (built against the packaged CMake package) work."""

import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import BINARY_DIR, SOURCE_DIR, VALID

CXX = os.environ.get("BENCHLOG_CXX_COMPILER", "c++")


def run(*args, env=None, cwd=None):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, env=env, cwd=cwd)
    assert r.returncode == 0, f"{' '.join(map(str, args))} exited {r.returncode}:\n{r.stdout}\n{r.stderr}"
    return r.stdout


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    if not shutil.which("cpack") or not shutil.which("dpkg-shlibdeps"):
        pytest.skip("cpack or dpkg-dev missing")
    work = tmp_path_factory.mktemp("deb")
    cpack = os.path.join(os.path.dirname(shutil.which("cmake")), "cpack")
    run(cpack, "-G", "DEB", "--config", BINARY_DIR / "CPackConfig.cmake", "-B", work / "out", cwd=work)
    (deb,) = (work / "out").glob("benchlog_*.deb")
    root = work / "root"
    run("dpkg-deb", "-x", deb, root)
    return deb, root, work


def test_depends_come_from_the_shared_libraries(package):
    deb, _, _ = package
    assert re.fullmatch(r"benchlog_\d+\.\d+\.\d+_[a-z0-9]+\.deb", deb.name)
    info = run("dpkg-deb", "-I", deb)
    (depends,) = [line for line in info.splitlines() if line.strip().startswith("Depends:")]
    for needed in ("libc6", "libstdc++6", "libsqlite3-0", "python3 (>="):
        assert needed in depends, depends


def test_the_packaged_cli_runs(package):
    _, root, _ = package
    benchlog = root / "usr" / "bin" / "benchlog"
    assert "valid" in run(benchlog, "validate", VALID[0])
    if (BINARY_DIR / "bin" / "benchlog-produce").exists():
        run(root / "usr" / "bin" / "benchlog-produce", "--version")


def test_the_packaged_module_imports(package):
    _, root, work = package
    site = root / "usr" / "lib" / "python3" / "dist-packages"
    assert (site / "benchlog" / "__init__.pyi").exists() and (site / "benchlog" / "py.typed").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    out = run(sys.executable, "-c", f"import benchlog; print(benchlog.__file__); print(benchlog.read({str(VALID[-1])!r}).runs().shape)", env=env, cwd=work)
    where, shape = out.splitlines()
    assert where.startswith(str(site)), where
    assert shape.startswith("(")


def test_emit_log_builds_against_the_packaged_cmake_package(package):
    _, root, work = package
    build = work / "emit_log"
    run("cmake", "-S", SOURCE_DIR / "examples" / "emit_log", "-B", build, f"-DCMAKE_PREFIX_PATH={root / 'usr'}", f"-DCMAKE_CXX_COMPILER={CXX}", "-DCMAKE_BUILD_TYPE=Release")
    cache = (build / "CMakeCache.txt").read_text()
    assert f"benchlog_DIR:PATH={root}/usr/" in cache
    run("cmake", "--build", build)
    log = work / "toy.log"
    run(build / "emit_log", log, "3")
    run(root / "usr" / "bin" / "benchlog", "conform", "--strict", log)
