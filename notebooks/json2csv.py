#!/usr/bin/python3
"""json2csv.py - reshape growphase JSON output into CSV rows (no numerics here).

Used by make_figure_data.sh only.  Modes:

  json2csv.py rows OUT.csv LABEL=FILE.json ...
      one row per JSON file: the label columns (LABEL is k1:v1,k2:v2,...) and
      every scalar of the file's "outputs" object (simulate/eval) or of the
      top level (spectrum: seconds, solver, basis; eigenvalues flattened to
      mu<k>_re, mu<k>_im, mu<k>_resolved).
  json2csv.py scaling OUT.csv LABEL=FILE.json ...
      one row per (file, eps point, solver) of `growphase scaling --json`.
  json2csv.py run OUT.csv FILE.json
      one row per (scene, question) of `growphase run ... --json`.

A first comment line '# ...' may be given with --comment TEXT before OUT.csv.
"""
import csv
import json
import sys


def scalar(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def labels(spec):
    out = {}
    if spec:
        for kv in spec.split(","):
            k, _, v = kv.partition(":")
            out[k] = v
    return out


def split_arg(a):
    lab, _, path = a.rpartition("=")
    return labels(lab), path


def flat_doc(d):
    row = {}
    src = d.get("outputs", d)
    for k, v in src.items():
        if isinstance(v, (list, dict)):
            continue
        row[k] = scalar(v)
    if "seconds" in d and "seconds" not in row:
        row["seconds"] = scalar(d["seconds"])
    for k in ("solver", "basis", "basis_family", "dim", "neutral_modes", "stable", "oscillatory", "unresolved"):
        if k in d and k not in row:
            row[k] = scalar(d[k])
    for i, e in enumerate(d.get("eigenvalues", []), 1):
        row["mu%d_re" % i] = scalar(e.get("re"))
        row["mu%d_im" % i] = scalar(e.get("im"))
        row["mu%d_resolved" % i] = scalar(e.get("resolved"))
    return row


def write(out, comment, rows):
    keys = []
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(out, "w", newline="") as f:
        if comment:
            for line in comment.split("\n"):
                f.write("# " + line + "\n")
        w = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})


def main(argv):
    mode = argv[1]
    args = argv[2:]
    comment = ""
    if args and args[0] == "--comment":
        comment = args[1]
        args = args[2:]
    out = args[0]
    rows = []
    if mode == "rows":
        for a in args[1:]:
            lab, path = split_arg(a)
            with open(path) as f:
                d = json.load(f)
            r = dict(lab)
            r.update(flat_doc(d))
            rows.append(r)
    elif mode == "scaling":
        for a in args[1:]:
            lab, path = split_arg(a)
            with open(path) as f:
                d = json.load(f)
            for p in d["points"]:
                for solver, s in p.items():
                    if not isinstance(s, dict):
                        continue
                    r = dict(lab)
                    r.update({"coefficient": scalar(d.get("coefficient")), "eps_c": scalar(d.get("eps_c")),
                              "basis": scalar(d.get("basis")), "eps": scalar(p["eps"]),
                              "asymptote": scalar(p.get("asymptote")),
                              "exponent_analytic": scalar(p.get("exponent_analytic")),
                              "naive_rel_err": scalar(p.get("naive_rel_err")), "solver": solver})
                    for k, v in s.items():
                        r[k] = scalar(v)
                    lim = d.get("limits", {}).get(solver, {})
                    for k, v in lim.items():
                        r["limit_" + k] = scalar(v)
                    rows.append(r)
    elif mode == "run":
        with open(args[1]) as f:
            d = json.load(f)
        for sc in d["scenes"]:
            for a in sc["answers"]:
                r = {"scene": sc["scene"]}
                for k, v in a.items():
                    if not isinstance(v, (list, dict)):
                        r[k] = scalar(v)
                rows.append(r)
    else:
        sys.exit("json2csv.py: unknown mode " + mode)
    write(out, comment, rows)


if __name__ == "__main__":
    main(sys.argv)
