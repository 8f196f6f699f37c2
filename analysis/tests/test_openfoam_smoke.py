"""The OpenFOAM reference chain end to end (openfoam_ref/smoke_test.sh): heated cylinder,
coarse mesh, 3 time units. Skipped where OpenFOAM is not installed."""
import os
import shutil
import subprocess

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SMOKE = os.path.join(REPO, "openfoam_ref", "smoke_test.sh")


@pytest.mark.skipif(shutil.which("pimpleFoam") is None or shutil.which("blockMesh") is None,
                    reason="OpenFOAM not installed (apt-get install -y openfoam): "
                           "OpenFOAM smoke test skipped")
@pytest.mark.skipif(os.environ.get("THERMOSPH_SKIP_OPENFOAM") == "1",
                    reason="THERMOSPH_SKIP_OPENFOAM=1")
def test_openfoam_heated_cylinder_smoke():
    r = subprocess.run(["bash", SMOKE], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "smoke_test: PASS" in r.stdout
