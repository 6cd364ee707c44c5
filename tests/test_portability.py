"""The figure data do not depend on the machine: another BLAS kernel and thread count, same data.

The numerically sensitive pages (eigenvectors, near-degenerate wheel-hop modes, finite-difference
elasticities, a second integrator) are run again here with another OpenBLAS kernel
(``OPENBLAS_CORETYPE``: Haswell, or Sandybridge where the default already is Haswell) and two
BLAS threads instead of the sweep's one, then compared with the committed references through the
same comparator as the figure-data regression (``check_data_file``).  The sweep of ``make test``
compares the default kernel with the same references, so both kernels are proven to give the
same data within the documented tolerances; ``test_figure_regression.py`` proves, with the same
comparator, that a 1 % change of ``k_3`` fails.
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from test_figure_regression import REF, RUNNER, ROOT, check_data_file, figdata

pytestmark = pytest.mark.slow   # reruns four notebooks under another BLAS kernel

SENSITIVE = ("derivation", "frequency", "amcp", "identification")


def _kernel(env: dict) -> list:
    code = ("import json, numpy, threadpoolctl as t; print(json.dumps([(i['internal_api'], "
            "i.get('architecture'), i['num_threads']) for i in t.threadpool_info()]))")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True).stdout
    return json.loads(out)


@pytest.fixture(scope="module")
def other_kernel_runs(tmp_path_factory):
    if not all((REF / nb).is_dir() for nb in SENSITIVE):
        pytest.skip("no references for the sensitive pages")
    base = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    base.pop("OPENBLAS_CORETYPE", None)
    default = _kernel(base)
    other_name = "Sandybridge" if any(k[1] == "Haswell" for k in default) else "Haswell"
    env = dict(base, OPENBLAS_CORETYPE=other_name, OPENBLAS_NUM_THREADS="2")
    other = _kernel(env)
    tmp = tmp_path_factory.mktemp("kernel")
    for nb in SENSITIVE:
        p = subprocess.run([sys.executable, str(RUNNER), nb, "--out", str(tmp / nb / "once")],
                           env=env, capture_output=True, text=True, timeout=900, cwd=ROOT)
        assert p.returncode == 0, p.stdout + p.stderr
    return tmp, default, other


def test_the_two_runs_use_different_kernels(other_kernel_runs):
    _, default, other = other_kernel_runs
    assert default != other, (default, other)


@pytest.mark.parametrize("notebook", SENSITIVE)
def test_another_kernel_gives_the_reference_data(other_kernel_runs, notebook,
                                                 dataframe_regression):
    tmp, _, _ = other_kernel_runs
    files = figdata.data_files(tmp / notebook)
    assert files
    bad = []
    for rel in files:
        rel = Path(notebook) / rel
        try:
            check_data_file(dataframe_regression, rel, tmp)
        except AssertionError as exc:
            bad.append(str(exc))
    assert not bad, "\n\n".join(bad)
