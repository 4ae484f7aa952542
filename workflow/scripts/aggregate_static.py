"""Static statistics of every packing, per point and per figure (the figures of aggregate_static in the registry).

One row per packing (results/tables/packings.tsv) from its maker's JSON, its Voronoi JSON and its
common-neighbour JSON; one row per point (results/tables/points.tsv): the mean over the point's replicate
packings and its standard error by bootstrap over those replicates. A single sample (an experiment) has no
replicates: its errors come from within the sample, treating cells and pairs as independent (a lower bound,
marked in se_method). Missing experiments appear as rows with status "missing", never as numbers.
The figure tables (the registry's, workflow/config/figures.yaml) are views of points.tsv. Run by the
aggregate_static rule."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402

QS = (2, 3, 4, 5)
STATS = ["rho", "p2", "p3", "p4", "p5", "delta", "mean_neighbours", "sigma_v", "k_moment", "k_mle",
         "chi_moment", "chi_mle", "entropy", "ks_distance", "mean_volume", "crystalline_fraction"]
UNITS = dict(rho="1", p2="1", p3="1", p4="1", p5="1", delta="1", mean_neighbours="1", sigma_v="d^3",
             k_moment="1", k_mle="1", chi_moment="d^3", chi_mle="d^3", entropy="1 (Lambda = d)",
             ks_distance="1", mean_volume="d^3", crystalline_fraction="1")
MEANING = dict(
    rho="packing fraction (periodic: N pi/6 / L^3; bounded: interior cells pi/6 / sum of their volumes)",
    p2="fraction of neighbour pairs with 2 common neighbours", p3="... with 3", p4="... with 4",
    p5="... with 5", delta="p(3) p(5) / (p(2) p(4))", mean_neighbours="neighbours per grain within the cutoff",
    sigma_v="standard deviation of the Voronoi volumes", k_moment="(Vbar - Vmin)^2 / sigma_v^2",
    k_mle="maximum-likelihood k of the k-gamma fit (Vmin fixed)", chi_moment="(Vbar - Vmin) / k_moment",
    chi_mle="(Vbar - Vmin) / k_mle", entropy="k [1 + ln((Vbar - Vmin) / (k Lambda^3))] per grain, Lambda = d",
    ks_distance="Kolmogorov-Smirnov distance to the fitted k-gamma", mean_volume="mean Voronoi volume Vbar",
    crystalline_fraction="grains with 12 neighbours within 1.255 d, each pair sharing 4 (FCC/HCP-like; granpack cna)")
LABEL = dict(ls_jammed="G={}", ls_arrested="phi={}", jt="C={}", poisson="Poisson", experiment="{}")


def cna_at(cna, cutoff):
    """The entry of granpack cna's JSON for one cutoff (one object, or {"cutoffs": [...]})."""
    entries = cna["cutoffs"] if "cutoffs" in cna else [cna]
    for e in entries:
        if abs(float(e["cutoff"]) - cutoff) < 1e-12:
            return e
    wf.fail(f"no common-neighbour result at cutoff {cutoff}")


def pq(entry, q):
    return float(entry["p"].get(str(q), 0.0))


def num(x):
    return wf.NAN if x is None else float(x)


def packing_row(point, rep, stem, vmin, cutoff, have_cna):
    gen = wf.read_json(f"results/packings/{stem}.json")
    vor = wf.read_json(f"results/analysis/{stem}.voronoi.json")
    row = dict(series=point["series"], point=point["point"], replicate=rep, stem=stem, n=gen.get("n"),
               cells=vor.get("cells"), cells_below_vmin=vor.get("cells_below_vmin"))
    row["rho"] = num(vor.get("packing_fraction"))
    row["rho_generator"] = num(gen.get("packing_fraction"))
    for key in ("mean_volume", "sigma_v", "k_moment", "k_mle", "chi_moment", "chi_mle", "ks_distance"):
        row[key] = num(vor.get(key))
    k, vbar = row["k_moment"], row["mean_volume"]
    free = vbar - vmin
    row["entropy"] = k * (1 + math.log(free / k)) if k > 0 and free > 0 and point["series"] != "poisson" else wf.NAN
    for key in ("reduced_pressure", "collisions", "iterations", "contracted"):
        row[key] = gen.get(key)
    row["crystalline_fraction"] = wf.NAN
    if have_cna:
        whole = wf.read_json(f"results/analysis/{stem}.cna.json")
        row["crystalline_fraction"] = num(whole.get("crystalline_fraction"))
        c = cna_at(whole, cutoff)
        for q in QS:
            row[f"p{q}"] = pq(c, q)
        row["delta"] = num(c.get("delta"))
        row["pairs"] = c.get("pairs")
        row["mean_neighbours"] = num(c.get("mean_neighbours"))
        row["min_distance"] = num(c.get("min_distance"))
    else:
        for key in ("p2", "p3", "p4", "p5", "delta", "mean_neighbours", "min_distance"):
            row[key] = wf.NAN
    return row


def within_sample_se(row):
    """Errors of a single sample from its own cells and pairs, as if independent (a lower bound): k-gamma
    moments for the Voronoi statistics, multinomial fractions for p(q) (docs/workflow.md, "Error bars")."""
    n, k, s = row["cells"] or 0, row["k_moment"], row["sigma_v"]
    pairs = row.get("pairs") or 0
    se = {}
    if n > 1 and k > 0:
        se["sigma_v"] = s * 0.5 * math.sqrt((2 + 6 / k) / n)
        se["k_moment"] = k * math.sqrt((2 + 2 / k) / n)
        se["k_mle"] = row["k_mle"] * math.sqrt((2 + 2 / k) / n)
        se["chi_moment"] = row["chi_moment"] * math.sqrt((2 + 3 / k) / n)
        se["chi_mle"] = row["chi_mle"] * math.sqrt((2 + 3 / k) / n)
        se["rho"] = row["rho"] * s / row["mean_volume"] / math.sqrt(n)
        se["mean_volume"] = s / math.sqrt(n)
        # S = k (1 + ln chi): dS = (1 + ln chi) dk + (k / chi) dchi, k and chi taken as independent.
        chi = row["chi_moment"]
        se["entropy"] = math.hypot((1 + math.log(chi)) * se["k_moment"], k / chi * se["chi_moment"])
    if pairs > 0:
        for q in QS:
            p = row[f"p{q}"]
            se[f"p{q}"] = math.sqrt(p * (1 - p) / pairs)
        ps = [row[f"p{q}"] for q in QS]
        if all(p > 0 for p in ps):
            se["delta"] = row["delta"] * math.sqrt(sum(1 / p for p in ps) / pairs)
    return se


def point_row(point, rows, boot, label_of):
    out = dict(series=point["series"], point=point["point"], label=label_of(point), replicates=len(rows),
               status="ok", n=rows[0]["n"] if rows else None)
    for key in STATS:
        values = [r[key] for r in rows]
        out[key] = wf.mean(values)
        rng = wf.rng_for(boot["seed"], f"{point['series']}/{point['point']}/{key}")
        out[f"{key}_se"] = wf.bootstrap(values, wf.mean, boot["resamples"], rng)
    if len(rows) == 1:
        out["se_method"] = "within-sample (independent cells and pairs: a lower bound)"
        for key, v in within_sample_se(rows[0]).items():
            out[f"{key}_se"] = v
    else:
        out["se_method"] = f"bootstrap over {len(rows)} replicate packings"
    return out


def columns(keys, extra=()):
    cols = [("series", "-", "ls_jammed, ls_arrested, jt, poisson or experiment"),
            ("point", "-", "growth rate G, target fraction phi, contraction C, or sample name"),
            ("label", "-", "legend text"), ("n", "1", "grains per packing"), ("replicates", "1", "packings averaged"),
            ("status", "-", "ok, or why the point has no numbers")]
    cols += list(extra)
    for key in keys:
        cols.append((key, UNITS[key], MEANING[key] + " (mean over replicates)"))
        cols.append((f"{key}_se", UNITS[key], f"standard error of {key}"))
    cols.append(("se_method", "-", "how the standard errors were estimated"))
    return cols


def main(sm):
    pts = sm.params.points
    vmin, cutoff, sweep = sm.params.vmin, sm.params.cutoff, sm.params.sweep
    boot = sm.params.bootstrap
    wf.check(sm.input.sums)

    def label_of(p):
        return LABEL[p["series"]].format(p.get("label") or p["point"])

    prows, points, sweep_rows = [], [], []
    for p in pts["present"]:
        have_cna = p["series"] != "poisson"
        rows = [packing_row(p, i + 1, stem, vmin, cutoff, have_cna) for i, stem in enumerate(p["stems"])]
        if p["series"] == "experiment":
            p = dict(p, label=sm.params.labels[p["point"]])
        prows += rows
        points.append(point_row(p, rows, boot, label_of))
        if have_cna:
            for c in sweep:
                per = []
                for stem in p["stems"]:
                    e = cna_at(wf.read_json(f"results/analysis/{stem}.cna.json"), c)
                    per.append(dict(p2=pq(e, 2), p3=pq(e, 3), p4=pq(e, 4), p5=pq(e, 5), delta=num(e.get("delta")),
                                    pairs=e.get("pairs")))
                r = dict(series=p["series"], point=p["point"], label=label_of(p), replicates=len(per),
                         status="ok", cutoff=c, rho=points[-1]["rho"], rho_se=points[-1]["rho_se"])
                for key in ("p2", "p3", "p4", "p5", "delta"):
                    vals = [x[key] for x in per]
                    r[key] = wf.mean(vals)
                    rng = wf.rng_for(boot["seed"], f"sweep/{p['series']}/{p['point']}/{c}/{key}")
                    r[f"{key}_se"] = wf.bootstrap(vals, wf.mean, boot["resamples"], rng)
                if len(per) == 1:
                    r["se_method"] = "within-sample (independent pairs: a lower bound)"
                    fake = dict(per[0], cells=0, k_moment=0, sigma_v=0)
                    for key, v in within_sample_se(fake).items():
                        r[f"{key}_se"] = v
                else:
                    r["se_method"] = f"bootstrap over {len(per)} replicate packings"
                sweep_rows.append(r)
    for m in pts["missing"]:
        miss = dict(series="experiment", point=m["point"], label=m["label"], replicates=0,
                    status=f"missing: {m['path']} not found", se_method="-")
        points.append(miss)
        sweep_rows.append(dict(miss, cutoff=cutoff))

    pcols = [("series", "-", "series"), ("point", "-", "point"), ("replicate", "1", "replicate index"),
             ("stem", "-", "packing: results/packings/<stem>.h5"), ("n", "1", "grains"),
             ("cells", "1", "Voronoi cells counted (bounded: interior grains)"),
             ("cells_below_vmin", "1", "cells smaller than Vmin (no ML fit then)"),
             ("rho", "1", MEANING["rho"]), ("rho_generator", "1", "packing fraction reported by the maker")]
    pcols += [(k, UNITS[k], MEANING[k]) for k in STATS if k != "rho"]
    pcols += [("pairs", "1", f"neighbour pairs at cutoff {cutoff} d"),
              ("min_distance", "d", "closest pair of centres"),
              ("reduced_pressure", "1", "LS: PV/(NkT) at the end"), ("collisions", "1", "LS: collisions"),
              ("iterations", "1", "JT: steps"), ("contracted", "1", "JT: 1 if the outer diameter contracted")]
    title = f"profile {sm.params.profile}; cutoff {cutoff} d; Vmin {vmin} d^3"
    sealed = []

    def put(path, text, sidecar):
        wf.write_text(path, text)
        sealed.append((path, sidecar))

    put(sm.output.packings, wf.tsv(f"Every static packing ({title})", pcols, prows), sm.output.sidecars[0])
    put(sm.output.points, wf.tsv(f"Every static point: mean and standard error over replicates ({title})",
                                 columns(STATS), points), sm.output.sidecars[1])
    # The figure tables, as the registry describes them (workflow/config/figures.yaml): views of the points.
    for fig in sm.params.figures:
        if fig["view"] == "points":
            rows = [dict(r, rho=0.0, rho_se=0.0) if r["series"] == "poisson" else r
                    for r in points if r["series"] not in fig["skip"]]
            text = wf.tsv(f"{fig['title']} ({title})", columns(fig["columns"]), rows)
        elif fig["view"] == "cutoffs":
            scols = columns(fig["columns"], extra=[("cutoff", "d", "neighbour cutoff")])
            text = wf.tsv(f"{fig['title']} ({title})", scols, sweep_rows)
        else:
            wf.fail(f"figure {fig['id']}: aggregate_static makes no {fig['view']} view")
        put(sm.output[fig["id"]], text, fig["sidecar"])
    for path, sidecar in sealed:
        wf.seal(sidecar, [path])
    for m in pts["missing"]:
        print(f"aggregate_static: experimental sample {m['point']} missing ({m['path']}): reported, not replaced",
              file=sys.stderr)


if __name__ == "__main__":
    main(wf.snakemake_args())
