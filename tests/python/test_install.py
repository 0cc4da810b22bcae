"""cmake --install puts the package in Debian's layout, ${prefix}/lib/python3/dist-packages/growphase, and it
imports from there (outside the build tree) with the installed scenes."""
import os
import subprocess
import sys

import pytest

BUILD = os.environ.get("GP_BUILD_DIR")


@pytest.mark.skipif(not BUILD, reason="GP_BUILD_DIR not set (ctest sets it)")
def test_installed_package_imports(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)], check=True, capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    assert (site / "growphase" / "__init__.py").exists()
    code = ("import growphase as gp, sys; print(gp.__file__); "
            "print(gp.eval('steady', sigma_b=0.5).length_ratio); print(gp.scene('S2').params['zeta'])")
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": str(site)}
    p = subprocess.run([sys.executable, "-c", code], cwd=str(tmp_path), env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    f, ratio, zeta = p.stdout.split()
    assert f.startswith(str(site)) and ratio == "2.0" and zeta == "10.0"
