#!/usr/bin/python3
"""test_table.py - the CLI rule set, command by command, driven by tables.

usage: test_table.py GROWPHASE CASE [README.md]

Cases (each a ctest test cli.<case>):
  help        every command: --help, -h and `help CMD` exit 0 on stdout with the same text, which
              shows every option of the command's usage line, a default and an allowed range for
              each, and an example; the example runs (exit 0) except report's (~20 s, run elsewhere);
              `--help` lists every command; `--version` prints "growphase X.Y.Z", the CMake project version
  repeated    every command: a parameter given twice (or, for report, an option given twice)
              exits 2 naming it, with nothing on stdout
  inapplicable  every command: an option that does not apply to the chosen scheme, solver,
              quantity or command exits 2 with the reason
  dash        "-" writes the data to stdout and the summary to stderr (simulate --out/--fields,
              sweep --out, profile --out); no file named "-" appears
  grids       one grid, the same points: sweep, track, scaling and profile given the same
              FROM:TO:COUNT[:log] evaluate at bit-identical parameter values (read back from
              round-trip decimal output: 15 or 17 significant digits, so float equality is
              bit equality)
  readme      the README's usage block (the code block under "## Using it") is exactly the
              usage lines the option tables generate (`growphase help --usage`)
"""
import json
import os
import re
import subprocess
import sys
import tempfile

GP = os.path.abspath(sys.argv[1])
CASE = sys.argv[2]
fails = 0
passes = 0


def run(args, cwd=None):
    p = subprocess.run([GP] + args, capture_output=True, text=True, cwd=cwd, timeout=600)
    return p.returncode, p.stdout, p.stderr


def check(ok, what):
    global fails, passes
    if ok:
        passes += 1
    else:
        fails += 1
        print("FAIL", what)


COMMANDS = ["report", "run", "validate", "eval", "simulate", "spectrum", "scaling", "track", "orbit", "boundary",
            "sweep", "profile"]


def usage_lines():
    rc, out, err = run(["help", "--usage"])
    assert rc == 0, err
    return out.splitlines()


def case_help():
    lines = usage_lines()
    check(len(lines) == len(COMMANDS), "help --usage gives one line per command (%d)" % len(lines))
    rc, top, _ = run(["--help"])
    check(rc == 0 and all(("  %s " % c) in top for c in COMMANDS), "growphase --help lists every command")
    rc, out, _ = run(["--version"])
    cm = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "CMakeLists.txt")).read()
    want = "growphase %s\n" % re.search(r"project\(growphase VERSION ([0-9.]+)", cm).group(1)
    check(rc == 0 and out == want, "--version prints %r, the CMake project version (got %r)" % (want, out))
    for line in lines:
        cmd = line.split()[1]
        opts = sorted(set(re.findall(r"--[a-z][a-z-]*", line)))
        rc, out, err = run([cmd, "--help"])
        check(rc == 0 and err == "", "%s --help exits 0 with nothing on stderr (rc=%d)" % (cmd, rc))
        check(out.startswith("usage: " + line + "\n"), "%s --help starts with its usage line" % cmd)
        for o in opts:
            check(re.search(r"^  %s\b" % re.escape(o), out, re.M) is not None, "%s --help describes %s" % (cmd, o))
        check(len(re.findall(r"default:\s", out)) == len(opts), "%s --help gives a default for each of its %d options" % (cmd, len(opts)))
        check(len(re.findall(r"allowed:\s", out)) == len(opts), "%s --help gives the allowed values of each option" % cmd)
        rc2, out2, _ = run([cmd, "-h"])
        rc3, out3, _ = run(["help", cmd])
        check(rc2 == 0 and out2 == out, "%s -h is --help" % cmd)
        check(rc3 == 0 and out3 == out, "help %s is %s --help" % (cmd, cmd))
        m = re.search(r"^example:\n  (.*)$", out, re.M)
        check(m is not None and m.group(1).startswith("growphase " + cmd) or
              (m is not None and ("growphase " + cmd) in m.group(1)), "%s --help has an example" % cmd)
        if m and cmd != "report":
            with tempfile.TemporaryDirectory() as d:
                ex = m.group(1).replace("growphase ", GP + " ")
                p = subprocess.run(ex, shell=True, capture_output=True, text=True, cwd=d, timeout=600)
                check(p.returncode == 0, "the example of %s runs: %s (rc=%d, %s)" % (cmd, m.group(1), p.returncode,
                                                                                   p.stderr[-300:]))


# command: (arguments with a parameter given twice, the word the message must name)
REPEATED = [
    (["report", "--json", "--json"], "--json"),
    (["run", "S1", "zeta=3", "zeta=4", "--quick"], "zeta"),
    (["validate", "S1", "--trajectory", "/nonexistent.csv", "kappa=1", "kappa=2"], "kappa"),
    (["eval", "steady", "sigma_b=0.5", "sigma_b=0.6"], "sigma_b"),
    (["simulate", "sigma_b=0.5", "sigma_b=0.6", "--t-end", "1"], "sigma_b"),
    (["spectrum", "sigma_b=0.5", "E=1", "E=2"], "E"),
    (["scaling", "eta=1", "eta=2", "--eps", "0.5:1e-3:3"], "eta"),
    (["track", "sigma_b=0.5", "gamma=1", "gamma=2", "--vary", "L0=5:10:3"], "gamma"),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--quantity", "steady", "zeta=3", "zeta=4"], "zeta"),
    (["profile", "steady", "--vary", "sigma_b=0.1:0.9:3", "L0=1", "L0=2"], "L0"),
    (["orbit", "zeta=2", "kappa=0.14", "kappa=0.15"], "kappa"),
    (["boundary", "zeta=2", "zeta=3", "--vary", "zeta=1.8:2:2", "--along", "kappa"], "zeta"),
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--t-end", "2"], "--t-end"),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--vary", "kappa=1:2:3", "--vary", "D=1:2:3", "--quantity", "steady"],
     "--vary"),
]


def case_repeated():
    seen = set()
    for args, name in REPEATED:
        seen.add(args[0])
        rc, out, err = run(args)
        check(rc == 2 and out == "" and name in err and ("twice" in err or "at most" in err),
              "growphase %s -> rc=%d, stderr %r (wanted exit 2 naming %s given twice)" % (" ".join(args), rc,
                                                                                            err[:200], name))
    check(seen == set(COMMANDS), "the repeated-parameter table covers every command")


# (arguments, words the reason must contain)
INAPPLICABLE = [
    (["report", "--t-end", "5"], ["unknown option", "--accurate"]),
    (["run", "S1", "--integrator", "rk8pd"], ["unknown option", "--scheme"]),
    (["validate", "S1", "--trajectory", "x.csv", "--out", "-"], ["unknown option", "--trajectory"]),
    (["eval", "steady", "sigma_b=0.5", "--solver", "exact"], ["unknown option", "--list"]),
    (["simulate", "sigma_b=0.5", "--integrator", "rk8pd"], ["--integrator", "applies only with --scheme accurate"]),
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--tol", "1e-3"], ["--tol", "--scheme accurate", "paper scheme"]),
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--scheme", "accurate", "--dt", "0.1"], ["--dt", "--scheme paper"]),
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--scheme", "accurate", "--force"], ["--force", "forward-Euler"]),
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--scheme", "accurate", "--fields", "-"], ["--fields -", "file"]),
    (["spectrum", "sigma_b=0.5", "--solver", "exact", "--basis", "64"], ["--basis", "--solver exact", "no basis"]),
    (["spectrum", "sigma_b=0.5", "--solver", "exact", "--family", "poly"], ["--family", "no basis"]),
    (["spectrum", "sigma_b=0.5", "--solver", "exact", "--no-check"], ["--no-check", "--solver exact"]),
    (["scaling", "--solver", "exact", "--basis", "8"], ["--basis", "--solver exact"]),
    (["track", "sigma_b=0.5", "--vary", "L0=5:10:3", "--solver", "dense"], ["unknown option", "--modes"]),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--quantity", "steady", "--solver", "dense"],
     ["--solver", "--quantity steady", "only with --quantity spectrum"]),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--quantity", "spectrum", "--scheme", "accurate"],
     ["--scheme", "--quantity simulation"]),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--quantity", "simulation", "--tol", "1e-3"], ["--tol", "--scheme paper"]),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--quantity", "spectrum", "--solver", "exact", "--basis", "8"],
     ["--basis", "--solver exact"]),
    (["sweep", "S1", "--vary", "zeta=1:2:3", "--quantity", "steady", "--resume"], ["--resume", "--out"]),
    (["profile", "steady", "--vary", "sigma_b=0.1:0.9:3", "--points", "5"], ["--points", "--vary", "COUNT"]),
    (["orbit", "zeta=2", "kappa=0.14", "--solver", "dense"], ["unknown option", "--mesh"]),
    (["boundary", "zeta=2", "--vary", "zeta=1.8:2:2", "--along", "kappa", "--tol", "1e-3"], ["unknown option", "--xtol"]),
]


def case_inapplicable():
    seen = set()
    for args, words in INAPPLICABLE:
        seen.add(args[0])
        rc, out, err = run(args)
        check(rc == 2 and out == "" and all(w in err for w in words) and err.count("error:") == 1,
              "growphase %s -> rc=%d, stderr %r (wanted exit 2 with %s)" % (" ".join(args), rc, err[:300], words))
    check(seen == set(COMMANDS), "the inapplicable-option table covers every command")


# (arguments, the data's first line on stdout, a word of the summary on stderr or None)
DASH = [
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--every", "0.5", "--out", "-"], "t,L,dLdt", "quantity"),
    (["simulate", "sigma_b=0.5", "--t-end", "1", "--every", "0.5", "--out", "-", "--json"], "t,L,dLdt", '"outputs"'),
    (["simulate", "sigma_b=0.5", "--t-end", "0.05", "--every", "0.05", "--fields", "-"], "t,node,x,u,v,rho",
     "quantity"),
    (["sweep", "imposed-determinate", "--vary", "sigma_b=0.1:0.5:3", "--quantity", "steady", "--out", "-"],
     "sigma_b,status,length_ratio", None),
    (["profile", "steady", "--vary", "sigma_b=0.1:0.5:3", "--out", "-"], "sigma_b,length_ratio", None),
]


def case_dash():
    for args, head, summary in DASH:
        with tempfile.TemporaryDirectory() as d:
            rc, out, err = run(args, cwd=d)
            lines = out.splitlines()
            ok = rc == 0 and lines and lines[0].startswith(head) and all("," in l for l in lines)
            if summary:
                ok = ok and summary in err
                if summary.startswith('"'):
                    ok = ok and json.loads(err)["quantity"] == "simulate"
            check(ok and not os.path.exists(os.path.join(d, "-")),
                  "growphase %s: rc=%d, stdout %r..., stderr %r..." % (" ".join(args), rc, out[:80], err[:80]))
    # a file other than "-" is still written whole (and stdout then holds the summary alone)
    with tempfile.TemporaryDirectory() as d:
        rc, out, err = run(["simulate", "sigma_b=0.5", "--t-end", "1", "--every", "0.5", "--out", "r.csv"], cwd=d)
        check(rc == 0 and out.startswith("quantity") and open(os.path.join(d, "r.csv")).readline() == "t,L,dLdt\n",
              "simulate --out FILE: the rows in the file, the summary on stdout")


def floats(col):
    return [float(x) for x in col]


def case_grids():
    # The commands are compared with each other (bit identity: every value is printed with
    # round-trip digits), and the endpoints with the exact FROM and TO.
    for spec, log in [("0.1:0.9:7", False), ("0.5:0.001:9:log", True)]:
        frm, to = float(spec.split(":")[0]), float(spec.split(":")[1])
        rc, out, err = run(["sweep", "imposed-determinate", "--vary", "sigma_b=" + spec, "--quantity", "steady"])
        sweep = floats(l.split(",")[0] for l in out.splitlines()[1:])
        rc2, out2, _ = run(["profile", "steady", "--vary", "sigma_b=" + spec])
        prof = floats(l.split(",")[0] for l in out2.splitlines()[1:])
        rc3, out3, err3 = run(["track", "--vary", "sigma_b=" + spec, "--modes", "2", "--basis", "8", "--json"])
        track = [s["sigma_b"] for s in json.loads(out3)["steps"]] if rc3 == 0 else []
        check(rc == 0 and rc2 == 0 and rc3 == 0, "grid %s: sweep, profile, track run (%d %d %d %s)" % (spec, rc, rc2,
                                                                                                     rc3, err3[:200]))
        check(len(sweep) == int(spec.split(":")[2]) and sweep[0] == frm and sweep[-1] == to,
              "grid %s: sweep has COUNT points, the endpoints exact" % spec)
        check(sweep == prof, "grid %s: sweep and profile evaluate at the same values\n  %r\n  %r" % (spec, sweep, prof))
        check(sweep == track, "grid %s: sweep and track evaluate at the same values\n  %r\n  %r" % (spec, sweep, track))
        if log:
            rc4, out4, err4 = run(["scaling", "--eps", spec, "--solver", "exact", "--json"])
            eps = [p["eps"] for p in json.loads(out4)["points"]] if rc4 == 0 else []
            check(rc4 == 0 and eps == sweep, "grid %s: scaling's eps are sweep's values\n  %r\n  %r" % (spec, eps, sweep))


def case_readme():
    readme = sys.argv[3]
    text = open(readme).read().splitlines()
    i = text.index("## Using it")
    j = i + 1
    while j < len(text) and not text[j].startswith("    "):
        j += 1
    block = []
    while j < len(text) and text[j].startswith("    "):
        block.append(text[j][4:])
        j += 1
    lines = usage_lines()
    check(block == lines, "README's usage block matches `growphase help --usage`:\n--- README\n%s\n--- tables\n%s" %
          ("\n".join(block), "\n".join(lines)))


{"help": case_help, "repeated": case_repeated, "inapplicable": case_inapplicable, "dash": case_dash,
 "grids": case_grids, "readme": case_readme}[CASE]()
print("%s: %d passed, %d failed" % (CASE, passes, fails))
sys.exit(1 if fails else 0)
