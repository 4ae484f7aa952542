"""The stability table and figure: where each method fails, measured by this run's own jobs.
- Voronoi: cells of a jittered FCC lattice that differ from d^3/sqrt 2 by more than the tolerance (or are
  missing), for granpack voronoi and for Debian's voro++ command line.
- LS near jamming: one trajectory stopped at each --max-pressure: density, pressure reached, the overlap
  the generator removed before storing (round-off near contact), the stored closest pair, or its refusal.
- JT: final density and whether the nominal diameter contracted, at each contraction rate.
- Experiments: the apparent overlap of a measured sample (reported, not fatal).
Writes results/tables/stability.tsv (one row per case: method, condition, measured, outcome, what the
project does) and its figure's table (the numbers drawn; workflow/config/figures.yaml). Run by the aggregate_stability rule."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import identity  # noqa: E402
import wf  # noqa: E402

FCC_CELL = 1 / math.sqrt(2)


def h5dump_values(path):
    """Numbers of an h5dump -y -w 0 -o data file (comma and newline separated)."""
    with open(path, encoding="utf-8") as f:
        return [float(t) for t in f.read().replace(",", " ").split()]


def voropp_volumes(path):
    out = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2:
                out[int(parts[0])] = float(parts[1])
    return out


def wrong(volumes, expected_count, tol):
    """(cells wrong or missing, largest relative error among present cells)."""
    errs = [abs(v - FCC_CELL) / FCC_CELL for v in volumes]
    bad = sum(1 for e in errs if not e <= tol) + (expected_count - len(volumes))
    return bad, max(errs) if errs else wf.NAN


def main(sm):
    wf.check(sm.input.sums)
    fcc = sm.params.fcc
    count = 4 * fcc["cells"] ** 3
    table, fig = [], []
    for stem, eps, gp_path, vp_path in zip(sm.params.fcc_stems, fcc["jitters"], sm.input.fcc_volumes, sm.input.fcc_voropp):
        status = wf.read_json(f"results/stability/{stem}.voronoi_status.json")
        gv = h5dump_values(gp_path)
        vv = voropp_volumes(vp_path)
        t = fcc["tolerance"]
        for method, vols, base in (("granpack voronoi", gv, t["base"]),
                                   ("voro++ 0.4.6 (Debian)", list(vv.values()), t["voropp_printed"])):
            tol = base + t["per_jitter"] * eps
            condition = f"FCC, {count} grains, jitter +-{eps:g} d"
            if method.startswith("granpack") and status["exit_status"] != 0:
                fig.append(dict(panel="voronoi", method=method, x=eps, status="failed"))
                table.append(dict(method=method, condition=condition, outcome="FAILS",
                                  measured=f"exit {status['exit_status']}: {status['message']}",
                                  remedy="to be fixed in the engine (reported); figures are not affected unless "
                                         "a packing's volumes are this close to equal"))
                continue
            bad, worst = wrong(vols, count, tol)
            fig.append(dict(panel="voronoi", method=method, x=eps, y=bad, y2=worst, status="ok"))
            table.append(dict(method=method, condition=condition,
                              measured=f"{bad} of {count} cells wrong or missing (|dV|/V > {tol:.3g}); "
                                       f"largest error {worst:.3g}",
                              outcome="exact" if bad == 0 else "FAILS",
                              remedy=("every figure uses granpack's own exact Voronoi engine"
                                      if method.startswith("voro++") else
                                      "exact predicates decide the topology; this row is its check")))
    for case in sm.params.ls:
        stem = case["stem"]
        status = wf.read_json(f"results/stability/{stem}.status.json")
        info_status = wf.read_json(f"results/stability/{stem}.info_status.json")
        gen = wf.read_json(f"results/stability/{stem}.json") if status["exit_status"] == 0 else {}
        info = wf.read_json(f"results/stability/{stem}.info.json") if info_status["exit_status"] == 0 else {}
        phi = float(gen.get("packing_fraction", wf.NAN))
        dmin = float(info.get("min_distance", wf.NAN))
        removed = float(gen.get("overlap_removed", wf.NAN))
        pressure = float(gen.get("reduced_pressure", wf.NAN))
        ok = status["exit_status"] == 0
        fig.append(dict(panel="ls", method="granpack generate ls", x=case["pressure"], y=removed, y2=phi, y3=pressure,
                        status="ok" if ok else "failed"))
        if ok:
            measured = (f"phi {phi:.6f} at reduced pressure {pressure:.3g}; overlap removed before storing "
                        f"{removed:.3g} d; stored closest pair {dmin:.15g} d; {gen.get('recoveries', 0)} round-off "
                        f"recoveries; {gen.get('mean_contacts', wf.NAN)} contacts per grain")
            outcome = "no overlap" if dmin >= 1 - 1e-12 and removed <= 1e-9 else "OVERLAP beyond 1e-9 d"
        else:
            measured = f"exit {status['exit_status']}: {status['message']}"
            outcome = "refused" if status["exit_status"] in (1, 2) else "FAILS"
        table.append(dict(method="granpack generate ls", condition=f"N {identity.parse(stem)['n']}, G {sm.params.ls_rate:g}, "
                          f"--max-pressure {case['pressure']:g} (one trajectory)", measured=measured, outcome=outcome,
                          remedy="jammed packings stop at reduced pressure 1e12 (the default)"))
    for case in sm.params.jt:
        stem = case["stem"]
        status = wf.read_json(f"results/stability/{stem}.status.json")
        gen = wf.read_json(f"results/stability/{stem}.json") if status["exit_status"] == 0 else {}
        phi = float(gen.get("packing_fraction", wf.NAN))
        ok = status["exit_status"] == 0
        contracted = gen.get("contracted")
        fig.append(dict(panel="jt", method="granpack generate jt", x=case["contraction"], y=phi,
                        y2=float(gen.get("iterations", wf.NAN)), status="ok" if ok else "failed"))
        if ok:
            measured = f"phi {phi:.4f} after {gen.get('iterations')} steps; contracted: {contracted}"
            outcome = "ends" if contracted is not False else "ends without contracting"
        else:
            measured = f"exit {status['exit_status']}: {status['message']}"
            outcome = "FAILS"
        table.append(dict(method="granpack generate jt", condition=f"N {identity.parse(stem)['n']}, C {case['contraction']:g}",
                          measured=measured, outcome=outcome,
                          remedy="figures use contraction rates from the slow end; a fast C ends loose, never loops"))
    for r in wf.read_tsv(sm.input.packings):
        if r["series"] == "experiment":
            d = wf.to_float(r["min_distance"])
            table.append(dict(method="granpack import + analysis", condition=f"experiment {r['point']}",
                              measured=f"closest pair {d:.4f} d (apparent overlap {max(0.0, 1 - d):.2%})",
                              outcome="reported", remedy="measurement error: reported as min_distance, not fatal"))
    cols = [("method", "-", "engine"), ("condition", "-", "input"), ("measured", "-", "what this run measured"),
            ("outcome", "-", "exact / FAILS / refused / reported"), ("remedy", "-", "what the project does about it")]
    title = f"Where methods fail (profile {sm.params.profile})"
    wf.write_text(sm.output.table, wf.tsv(title, cols, table))
    fcols = [("panel", "-", "voronoi, ls or jt"), ("method", "-", "engine"),
             ("x", "-", "voronoi: jitter (d); ls: --max-pressure; jt: contraction C"),
             ("y", "-", "voronoi: cells wrong or missing; ls: overlap removed before storing (d); jt: final packing fraction"),
             ("y2", "-", "voronoi: largest relative cell error; ls: packing fraction; jt: steps"),
             ("y3", "-", "ls: reduced pressure reached"), ("status", "-", "ok or failed")]
    wf.write_text(sm.output.fig, wf.tsv(title + ": the numbers drawn", fcols, fig))
    wf.seal(sm.output.sidecars[0], [sm.output.table])
    wf.seal(sm.output.sidecars[1], [sm.output.fig])


if __name__ == "__main__":
    main(wf.snakemake_args())
