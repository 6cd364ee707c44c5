"""`make book PARAMS=<set>` is the book of that vehicle: every run, figure and sentence.

The whole book (runs and HTML) is built for ``m113``, the shipped M113-class armoured personnel
carrier (``src/trackmodel/data/params/m113.toml``): a vehicle of another class than the
reference light tank, not a scaling of it (heavier hull, about three times the spring rate, a
light damper at every station instead of stations 1 and 5, stations not symmetric about the
centroid, and a hill on which 3.2 g is never reached). Its pages are checked against properties
computed here, independently of the pages, from the parameter set and the model's matrices:

* every run's ``metrics.json`` records that set and its values' digest;
* every vehicle-dependent figure CSV differs from the reference build's (the few that cannot
  depend on the vehicle are listed below, each with its reason);
* the derivation page states the set's own modal frequencies (from the eigenvalues of ``A``),
  which stations carry dampers (from ``D``) and no overdamped station where ``A`` has no real
  eigenvalue; no page says the article's "stations 1 and 5" about this vehicle's dampers;
* a critical speed that the search does not reach is said to be not reached, on the results
  page and in its data, and no page or data file holds ``nan``, ``inf`` or ``Infinity``;
* the parameters page marks where each value came from;
* no file of the build holds an absolute path of this machine.
"""
import json
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import figdata  # noqa: E402

pytestmark = pytest.mark.slow   # builds the whole book of another vehicle

SET = "m113"
BOOK = ROOT / "build" / f"params-{SET}" / "book"
BUILD = BOOK / "generated"
HTML = BOOK / "_build" / "html" / "generated"
REF_BUILD = figdata.GENERATED

# figure data that cannot depend on the vehicle: (notebook, file name) -> reason
VEHICLE_INDEPENDENT = {
    ("terrain", "fig_profile_samples.csv"): "the terrain profile",
    ("terrain", "fig_profile_spline.csv"): "the terrain profile",
    ("ride_quality", "fig_weightings.csv"): "ISO 2631-1 frequency weightings",
    ("random_terrain", "fig_profiles.csv"): "ISO 8608 road profiles",
    ("random_terrain", "fig_psd.csv"): "PSD of the road profiles",
    ("amcp", "table3_columns.csv"): "the article's printed Table 3",
    ("amcp", "numerics.csv"): "the article's probable numerics, run on the identified set",
    ("results", "table_identified.csv"): "the identified set, in its own labelled section",
}
# pages that compare the article with the shipped sets on purpose, and say so in their text
OTHER_SETS = {"errata", "identification"}


@pytest.fixture(scope="module")
def build():
    if os.environ.get("TRACKRIDE_SKIP_PARAMS_BUILD") == "1":
        pytest.skip("TRACKRIDE_SKIP_PARAMS_BUILD=1")
    if not figdata.data_files(REF_BUILD):
        pytest.skip("no reference build under book/generated (make test builds it first)")
    p = subprocess.run(["make", "--no-print-directory", "book", f"PARAMS={SET}"],
                       cwd=ROOT, capture_output=True, text=True, timeout=2400)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    return BUILD


@pytest.fixture(scope="module")
def params():
    from trackmodel.params import load_params

    return load_params(SET)


class _Text(HTMLParser):
    """The text of a page a reader reads: not scripts, styles or the code of the cells (the
    cells' inputs are code a click away; their outputs and the prose are kept)."""

    def __init__(self):
        super().__init__()
        self.parts, self._skip, self._divs = [], 0, []

    def handle_starttag(self, tag, attrs):
        if tag == "div":
            code = "cell_input" in (dict(attrs).get("class") or "")
            self._divs.append(code)
            self._skip += code
        self._skip += tag in ("script", "style")

    def handle_endtag(self, tag):
        if tag == "div" and self._divs:
            self._skip -= self._divs.pop()
        if tag in ("script", "style") and self._skip > 0:
            self._skip -= 1

    def handle_data(self, data):
        if not self._skip:
            self.parts.append(data)


def page_text(nb: str, tag: str = "once") -> str:
    """The text a reader sees on a page of the built book (HTML without tags)."""
    t = _Text()
    t.feed((HTML / nb / tag / f"{nb}.html").read_text(encoding="utf-8"))
    return re.sub(r"\s+", " ", " ".join(t.parts)).replace("\u2019", "'")


def test_every_run_records_the_set(build, params):
    runs = sorted(build.glob("*/*/metrics.json"))
    assert len(runs) == len(sorted(REF_BUILD.glob("*/*/metrics.json")))
    for f in runs:
        bp = json.loads(f.read_text())["build_params"]
        assert (bp["name"], bp["digest"]) == (SET, params.digest()), f


def test_vehicle_dependent_figures_differ(build):
    same = []
    for rel in figdata.data_files(build):
        if (rel.suffix != ".csv" or (rel.parts[0], rel.name) in VEHICLE_INDEPENDENT
                or rel.parts[0] in OTHER_SETS):
            continue
        ref = REF_BUILD / rel
        assert ref.is_file(), rel
        if ref.read_bytes() == (build / rel).read_bytes():
            same.append(str(rel))
    assert not same, "vehicle-dependent figure data identical to the reference build's: " + \
        ", ".join(same)


def test_independent_list_is_current(build):
    for (nb, name), _ in VEHICLE_INDEPENDENT.items():
        assert any((build / nb).glob(f"*/{name}")), (nb, name)


def test_pages_on_other_sets_say_so(build):
    for nb in OTHER_SETS:
        text = page_text(nb)
        assert "identified" in text and "reference" in text and SET in text, nb


def test_derivation_states_this_vehicles_modes_and_dampers(build, params):
    """Frequencies from the eigenvalues of A (numpy, not the page's code); dampers from D."""
    from trackmodel.model import state_space

    lam = np.linalg.eigvals(state_space(params).A)
    pairs = lam[lam.imag > 1e-9]
    f_n = np.sort(np.abs(pairs)) / (2 * np.pi)
    text = page_text("derivation")
    for f in f_n[:2]:                           # the two hull modes (pitch, bounce) [Hz]
        assert re.search(rf"\b{f:.2f} Hz", text), f"{f:.2f} Hz not on the derivation page"
    assert np.count_nonzero(np.abs(lam.imag) <= 1e-9) == 0       # this vehicle: no real mode
    assert not re.search(r"\bstations? [\d, and-]+ (is|are) overdamped", text)
    assert np.all(np.asarray(params.D) > 0)                        # a damper at every station
    said = {"derivation": "dampers of this set are at every station",
            "frequency": "dampers of this set are at every station",
            "standard_inputs": "suspension dampers at every station"}
    for nb, words in said.items():
        t = page_text(nb)
        assert words in t, nb
        assert "the two dampers at stations 1 and 5" not in t and "undamped stations" not in t, nb


def test_censored_speeds_are_said_so(build, params):
    """On the printed hill, 3.2 g is not reached below 150 km/h for this vehicle (the library's
    search, run here); the results page, its data and its scorecard say "not reached"."""
    from trackmodel import hill
    from trackmodel.metrics import critical_speed

    cs = critical_speed(params, hill(), 3.2 * 9.80665, v_min=5 / 3.6, v_max=150 / 3.6, n_sweep=30)
    assert cs.outcome.flag == "above"
    crit = json.loads((build / "results" / "once" / "critical_speeds.json").read_text())
    assert crit["hill_3.2g"]["critical_speed_kmh"]["censored"] == "above"
    assert "not reached up to" in page_text("results")
    assert "not reached up to" in (build / "results" / "once" / "scorecard.md").read_text()


def test_no_nan_inf_on_a_page_or_in_the_data(build):
    bad = re.compile(r"(?<![\w-])(nan|NaN|inf|Infinity)(?![\w-])")
    found = []
    for f in sorted(HTML.rglob("*.html")):
        t = _Text()
        t.feed(f.read_text(encoding="utf-8"))
        m = bad.search(" ".join(t.parts))
        if m:
            found.append(f"{f.relative_to(HTML)}: {m.group(0)}")
    for f in sorted(build.rglob("*")):
        if f.suffix in (".csv", ".json") and not f.name.startswith(("_", ".")):
            m = bad.search(f.read_text())
            if m:
                found.append(f"{f.relative_to(build)}: {m.group(0)}")
    assert not found, found


def test_results_and_scorecard_follow_the_numbers(build):
    import pandas as pd

    score = (build / "results" / "once" / "scorecard.md").read_text()
    # another vehicle: no verdicts on the article, but this vehicle beside the reference one
    assert SET in score and "the sourced set" not in score
    assert "reproduced?" not in score and "beside the reference vehicle" in score
    t1 = pd.read_csv(build / "results" / "once" / "table1.csv")
    mx = t1[t1["quantity"].str.startswith("max")]
    for v, ours in zip(mx["speed [km/h]"], mx["ours"]):
        row = next(line for line in score.splitlines()
                   if f"max hull acceleration at {v:g} km/h" in line)
        assert f"| {ours:.2f} |" in row
    text = page_text("results")
    assert f"this build's set {SET}" in text or f"this build's set `{SET}`" in text
    assert "use the sourced reference set" not in text


def test_parameters_page_marks_the_values_origin(build):
    import pandas as pd

    t = pd.read_csv(build / "parameters" / "once" / "parameters.csv").set_index("field")
    assert t.loc["k", "origin"] == t.loc["M_o", "origin"] == t.loc["driver_x", "origin"] == "file"
    assert "Chrono" in t.loc["k", "source"]                   # the file's own note, not the article's
    assert "Source: the article" not in t.loc["k", "source"]


def test_no_absolute_path_in_the_build(build):
    for f in BOOK.rglob("*"):
        if f.is_file() and f.suffix in (".ipynb", ".csv", ".json", ".md", ".inc", ".html"):
            assert str(ROOT) not in f.read_text(errors="replace"), f
