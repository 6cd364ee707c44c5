#!/usr/bin/env python
"""Generate src/trackmodel/data/params/identified.toml: the parameters FITTED to Table 1.

Usage:  .venv/bin/python scripts/identify_parameters.py [--check]

1. Fits Table 1's eight hull-acceleration extrema for each candidate (hill geometry x3 = 0.375 m
   or beta = 45 deg; acceleration reported up-positive or positive-down; suspension dampers at
   stations 1 and 5, as the equations print, or at all five, as section 4 states), once with the
   identifiable quantities (M_o, K_w, from the reference set and from the centre of the bounds)
   and once with every fitted quantity (M_o, M_w, K_w, D_w, span; from the centre of the bounds),
   all within physical bounds (trackmodel.identify.BOUNDS).
2. Keeps the candidate with the lowest rms residual of the identifiable fit, and writes that fit
   as the "identified" set, with its provenance, bounds and residuals as comments.
3. Predicts the held-out Table 3 TOSAN row and runs the settling-time study (not fitted).

With --check the file is not written; the script exits 1 if the committed file differs from what
it would write (for CI).  Runs in about half a minute on one core.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from trackmodel import identify as idf
from trackmodel import settling_study as sst

OUT = Path(__file__).resolve().parents[1] / "src" / "trackmodel" / "data" / "params" / "identified.toml"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed file")
    a = ap.parse_args(argv)

    fits2, _ = idf.compare_candidates(n_starts=2, free=idf.IDENTIFIABLE)
    fits5, _ = idf.compare_candidates(n_starts=1, start="centre", free=idf.FIT_NAMES)
    best = fits2[0]
    road = idf.candidate_road(best.geometry)

    print("candidates, identifiable quantities (M_o, K_w):")
    for f in fits2:
        print(f"  {f.label:19s} rms {100 * f.rms:5.2f} %  max {100 * f.max_abs:5.2f} %  "
              + ", ".join(f"{n}={f.values[n]:.4g}{'*' if f.at_bound[n] else ''}" for n in f.free))
    print("candidates, all five quantities (* = at a bound):")
    for f in fits5:
        print(f"  {f.label:19s} rms {100 * f.rms:5.2f} %  max {100 * f.max_abs:5.2f} %  "
              + ", ".join(f"{n}={f.values[n]:.4g}{'*' if f.at_bound[n] else ''}" for n in f.free))

    held = idf.held_out_table3(best.params, road, best.sign)
    st = sst.settling_table(best.params, road)
    v = sst.verdict(st.assign(set="identified"))
    b = v["best"]
    note = ("Held-out settling times (article 3.53, 2.0, 1.69, 1.54 s): no usual definition "
            "reproduces them;\n"
            f"closest without a fitted constant: '{b['definition']}' -> "
            + ", ".join(f"{b[f'T@{s:g}']:.2f}" for s in idf.TABLE1.speeds_kmh)
            + f" s (rms error {b['rms_error_s']:.2f} s).")
    f5 = next(f for f in fits5 if f.label == best.label)
    lines = []
    if best.at_bound["M_o"]:
        # diagnostic only (never used as a result): where would M_o go without its bound?
        wide = dict(idf.BOUNDS)
        wide["M_o"] = (2000.0, 8000.0, "diagnostic, not physical")
        diag = idf.fit_peaks(best.target, idf.TABLE1.speeds_kmh, road, best.sign,
                             free=idf.IDENTIFIABLE, base=best.params, bounds=wide,
                             geometry=best.geometry)
        lines.append(f"Diagnostic, not used: with M_o unbounded the same fit goes to M_o = "
                     f"{diag.values['M_o']:.0f} kg (rms {100 * diag.rms:.2f} % vs "
                     f"{100 * best.rms:.2f} %).")
    else:
        lines.append("Every fitted value is inside its bounds.")
    at5 = [n for n in f5.free if f5.at_bound[n]]
    lines.append(f"Fitting all five quantities (same candidate) gives rms {100 * f5.rms:.1f} %"
                 + (f" with {', '.join(at5)} at bounds" if at5 else "") + ";")
    lines.append("M_w, D_w, span are not identifiable from Table 1 (see trackmodel.identify.profile).")
    t3 = {f.label: idf.table3_error(f)[0] for f in fits2}
    best_t3 = min(t3, key=t3.get)
    lines.append("Selection: lowest Table 1 rms with M_o, K_w fitted; its held-out Table 3 rms error "
                 f"is {t3[best.label]:.1f} %,")
    lines.append(("the lowest" if best_t3 == best.label else f"not the lowest ({best_t3}: "
                  f"{t3[best_t3]:.1f} %)") + " of those candidates (Table 3 compares candidates, it "
                 "fits no value).")
    pl = idf.plausibility(best.params)
    bad = pl[~pl["plausible"]]
    lines.append("Plausibility (trackmodel.identify.plausibility): " + (
        "; ".join(f"{r.quantity} = {r.value:.3g} outside {r.low:g}-{r.high:g}"
                  for r in bad.itertuples()) if len(bad) else "every derived quantity in range")
                 + ".")
    extra = "\n".join(lines)
    print(extra)
    text = idf.identified_toml(best, candidates=fits2 + fits5, held_out=held, settling_note=note,
                               extra_note=extra)
    # the set must load and reproduce the fit
    from trackmodel.params import params_from_dict
    import tomllib
    p = params_from_dict(tomllib.loads(text), name="identified")
    m = idf.model_peaks([p], road, idf.TABLE1.speeds_kmh, best.sign)[0]
    assert np.allclose(m, best.model, rtol=1e-5), "written set does not reproduce the fit"

    if a.check:
        same = OUT.exists() and OUT.read_text(encoding="utf-8") == text
        print(f"{OUT}: {'up to date' if same else 'DIFFERS from the generated text'}")
        return 0 if same else 1
    OUT.write_text(text, encoding="utf-8")
    print(f"wrote {OUT}")
    print(held.to_string(index=False))
    print(note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
