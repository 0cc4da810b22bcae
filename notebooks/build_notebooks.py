#!/usr/bin/python3
"""build_notebooks.py - write notebooks/*.ipynb with nbformat (run it after editing the cells here).

The notebooks call the Python package `growphase` (python/, built into build/python) where it offers
the call: closed forms (gp.eval), time-stepper runs (gp.simulate, fields=True for the movies).  Long
runs, sweeps and timings stay in the CSVs that notebooks/make_figure_data.sh writes under data/figures/
(or $GP_FIGURE_DATA).  Figures go to notebooks/figures/ (or $GP_FIGURE_OUT).  Each figure has a caption
in words and, in a smaller line under it, the call or command that made its data.

The bifurcation figures (the branch of periodic orbits, the stability boundary as a curve) read the JSON
that notebooks/make_bif_data.py writes with gp.orbit and gp.boundary (a minute or more of Newton shooting
and Hopf location, too much for a notebook run), each file naming the call that made it.
"""
import os

import nbformat as nbf

HERE = os.path.dirname(os.path.abspath(__file__))

COMMON = r'''
import csv, glob, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

def _root():
    d = os.path.abspath(os.getcwd())
    while d != "/":
        if os.path.isdir(os.path.join(d, "data", "figures")) and os.path.isdir(os.path.join(d, "notebooks")):
            return d
        d = os.path.dirname(d)
    raise RuntimeError("run the notebook from inside the growphase tree")

ROOT = _root()
try:
    import growphase as gp
except ImportError:  # interactive use from the source tree after `cmake --build build`
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))
    import growphase as gp
DATA = os.environ.get("GP_FIGURE_DATA", os.path.join(ROOT, "data", "figures"))
FIGS = os.environ.get("GP_FIGURE_OUT", os.path.join(ROOT, "notebooks", "figures"))
os.makedirs(FIGS, exist_ok=True)
plt.rcParams.update({"figure.dpi": 100, "savefig.dpi": 110, "font.size": 9, "axes.titlesize": 9})

def read_csv(name):
    """columns of DATA/name as numpy arrays (float where every entry parses, else str); '#' lines skipped"""
    with open(os.path.join(DATA, name)) as f:
        lines = [l for l in f if not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    cols = {}
    for k in (rows[0].keys() if rows else []):
        vals = [r[k] for r in rows]
        try:
            cols[k] = np.array([float(v) if v != "" else np.nan for v in vals])
        except ValueError:
            cols[k] = np.array(vals)
    return cols

def command_of(name):
    """the 'command:' comment line of DATA/name (what produced the data)"""
    with open(os.path.join(DATA, name)) as f:
        for l in f:
            if not l.startswith("#"):
                break
            if l.startswith("# command:"):
                return l[len("# command:"):].strip()
            if l.startswith("# growphase"):
                return l[2:].split(";")[0].strip()
    return ""

def save(fig, name):
    path = os.path.join(FIGS, name)
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    print("wrote", path)

def caption(fig, words, source, width=110):
    """the figure's caption in words under everything drawn so far (legends below the axes included), and
    under it, in a smaller line, the call or command that made the data (call it last, before save)"""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    y = fig.get_tightbbox(r).y0 / fig.get_figheight() - 0.02
    t = fig.text(0.01, y, wrap(words, width), fontsize=8.5, va="top")
    fig.canvas.draw()
    y = t.get_window_extent(r).y0 / fig.bbox.height - 0.01
    fig.text(0.01, y, wrap("Data: " + source, int(width * 1.35)), fontsize=6, family="monospace", va="top",
             color="0.25")

def legend_below(ax, ncol=3, **kw):
    """a legend under the axes, where it cannot cover a curve"""
    return ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=ncol, fontsize=6.5, frameon=False, **kw)

def wrap(s, n=110):
    out, line = [], ""
    for w in s.split():
        if len(line) + len(w) + 1 > n:
            out.append(line)
            line = w
        else:
            line = (line + " " + w).strip()
    out.append(line)
    return "\n".join(out)

print("growphase", gp.__version__, "from", os.path.dirname(gp.__file__), "; data from", DATA, "; figures to", FIGS)
'''


def nb(cells):
    b = nbf.v4.new_notebook()
    b.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    out = []
    for kind, src in cells:
        src = src.strip("\n")
        out.append(nbf.v4.new_markdown_cell(src) if kind == "md" else nbf.v4.new_code_cell(src))
    b.cells = out
    return b


PAPER = [
    ("md", """# The paper's figures, numerics beside analytics

The closed forms and the shorter runs are computed here with the Python package (`gp.eval`,
`gp.simulate`); the long runs and sweeps are read from `data/figures/*.csv`, written by
`notebooks/make_figure_data.sh`. Each caption says in words what is shown; the smaller line under
it gives the call or command that made the data. Units: times in
tau = eta/E, lengths in ell = sqrt(eta/gamma), L0 = 10 ell, c = zeta f(rho0)/E.
The notebook only rescales (L/L0, t/tau_l)."""),
    ("code", COMMON),
    ("md", """## Fig. 2(a): phase diagram in the c - kappa tau plane

Below c = 1: contours of L/L0 at t = 100 tau (numerics, green, solid) beside 1/(1-c) (analytic,
dashed). Above: contours of (tau/L0) dL/dt at t = 100 tau beside 2(c-1)E/Z tau/L0. Markers: the
time-stepper's verdict on each run."""),
    ("code", r'''
a = read_csv("fig2a.csv")
f_over_E = np.nanmedian(a["control"] / a["zeta"])      # c / zeta as the CLI reports it (f(rho0)/E = 1/4)
cs, ks = np.unique(a["control"]), np.unique(a["kappa_tau"])
def grid(col):
    g = np.full((len(ks), len(cs)), np.nan)
    for i, (c, k) in enumerate(zip(a["control"], a["kappa_tau"])):
        g[np.searchsorted(ks, k), np.searchsorted(cs, c)] = a[col][i]
    return g
Lr, rate = grid("L_ratio"), grid("rate_scaled")
C, K = np.meshgrid(cs, ks)
fig, ax = plt.subplots(figsize=(7.2, 4.6))
below, above = cs < 1, cs > 1
lv_L = [1.25, 1.5, 2, 3]
cl = ax.contour(C[:, below], K[:, below], Lr[:, below], levels=lv_L, colors="green")
ax.clabel(cl, fmt="%.2g", fontsize=7)
for lv in lv_L:      # analytic: L*/L0 = 1/(1-c), independent of kappa
    ax.axvline(1 - 1 / lv, color="green", ls="--", lw=0.8)
lv_r = [0.05, 0.1, 0.2, 0.3]
cr = ax.contour(C[:, above], K[:, above], rate[:, above], levels=lv_r, colors="tab:blue")
ax.clabel(cr, fmt="%.2g", fontsize=7)
# closed forms from the package: the asymptotic rate 2(c - 1)E/Z on a fine grid of zeta (c = zeta/4)
zeta_r = np.linspace(4.04, 12, 100)
cl_rate = {"zeta": zeta_r, "dLdt_asymptotic": np.array([gp.eval("growth_rate", zeta=z, L=1000).dLdt_asymptotic for z in zeta_r])}
for lv in lv_r:      # analytic: (tau/L0) dL/dt = 2(c-1)E/Z tau/L0, at the c where dLdt_asymptotic/L0 = lv
    cc = np.interp(lv, cl_rate["dLdt_asymptotic"] / 10.0, cl_rate["zeta"] * f_over_E)
    ax.axvline(cc, color="tab:blue", ls="--", lw=0.8)
ax.axvline(1, color="k", lw=1.5)
marks = {"comes to rest": ("o", "green"), "grows without bound": ("^", "tab:blue"),
         "oscillates": ("s", "tab:red"), "undecided by t_end": ("x", "0.4")}
for o, (m, col) in marks.items():
    s = a["outcome"] == o
    ax.scatter(a["control"][s], a["kappa_tau"][s], marker=m, c=col, s=14, label=o, zorder=3)
ax.set_yscale("log")
ax.set_xlabel(r"$c = \zeta f(\rho_0)/E$")
ax.set_ylabel(r"$\kappa\tau$")
ax.legend(fontsize=7, loc="upper right", framealpha=0.9)
ax.text(0.45, 0.012, "L/L0 (t=100)", color="green")
ax.text(1.9, 0.012, r"$(\tau/L_0)\,dL/dt$ (t=100)", color="tab:blue")
caption(fig, "Fig. 2(a). Phase diagram: solid contours from the time-stepper at t = 100 tau, dashed lines the closed forms "
             "L*/L0 = 1/(1-c) and (tau/L0) dL/dt = 2(c-1)E/Z tau/L0; below c = 1 the runs near the threshold are not yet at rest.",
        "growphase sweep S1 --vary zeta=0.4:12:15 --vary kappa=0.01:100:9:log t=100 --quantity simulation (fig2a.csv); "
        "gp.eval('growth_rate', zeta=Z, L=1000)")
save(fig, "fig2a_phase_diagram.png")
'''),
    ("md", "## Fig. 2(b): L(t) for three values of c (kappa tau = 1)"),
    ("code", r'''
runs = read_csv("fig2b_runs.csv")
fig, ax = plt.subplots(figsize=(6, 4))
for z, c, col in [(2, 0.5, "green"), (4, 1.0, "k"), (10, 2.5, "tab:blue")]:
    d = read_csv("fig2b_zeta%d.csv" % z)
    i = list(runs["zeta"]).index(z)
    ax.plot(d["t"], d["L"] / 10.0, color=col, label="c = %g: %s (L/L0 = %.3g at t = %g)" % (c, runs["regime"][i], d["L"][-1] / 10, d["t"][-1]))
i = list(runs["zeta"]).index(2)
ax.axhline(runs["L_star"][i] / 10.0, color="green", ls="--", lw=0.8, label="analytic L*/L0 = 1/(1-c) = %.3g" % (runs["L_star"][i] / 10))
tg = np.linspace(0, 300, 61)
g = {"t": tg, "L": np.array([gp.eval("growing_length", zeta=10, t=t).L for t in tg])}
ax.plot(g["t"], g["L"] / 10.0, color="tab:blue", ls="--", lw=0.8, label="analytic growing solution, c = 2.5 (dL/dt -> 2(c-1)E/Z = 3)")
ax.set_yscale("log")
ax.set_xlabel(r"$t/\tau$")
ax.set_ylabel(r"$L/L_0$")
ax.legend(fontsize=7)
caption(fig, "Fig. 2(b). The length against time at kappa tau = 1: c = 0.5 comes to rest at L*/L0 = 2, c = 2.5 grows "
             "(faster than the closed form's 3 ell/tau at this finite kappa tau), c = 1 still diverges slowly. Dashed: closed forms.",
        "growphase simulate zeta=Z kappa=1 --t-end 300 --every 1 (fig2b_zeta*.csv: 200 s of runs); "
        "gp.eval('growing_length', zeta=10, t=T), L_star of the run's summary")
save(fig, "fig2b_length_vs_time.png")
'''),
    ("md", """## Fig. 2(c): L*/L0 and the growth rate against c, for several kappa tau

L*/L0 symbols come from long runs (t = 1000 tau, `fig2c_steady.csv`); growth-rate symbols from the
Fig. 2(a) sweep (t = 100 tau). Right: the growth rate against kappa tau at fixed c approaches the
analytic value (horizontal lines) as kappa tau grows."""),
    ("code", r'''
st = read_csv("fig2c_steady.csv")
zeta_s = np.linspace(0, 3.96, 100)
cs_ = {"zeta": zeta_s, "length_ratio": np.array([gp.eval("steady", zeta=z).length_ratio for z in zeta_s])}
fig, (ax, ins) = plt.subplots(1, 2, figsize=(10, 4.4), gridspec_kw={"width_ratios": [2.2, 1]})
ax.plot(cs_["zeta"] * f_over_E, cs_["length_ratio"], "g-", lw=1, label="analytic L*/L0 = 1/(1-c)")
kcols = {0.1: "tab:orange", 1.0: "tab:purple", 10.0: "tab:cyan", 100.0: "tab:brown"}
for k, col in kcols.items():
    s = np.isclose(st["kappa_tau"], k)
    if s.any():
        ax.plot(st["control"][s], st["L_ratio"][s], "o", mfc="none", color=col, ms=6, label=r"L(t=1000)/L0, $\kappa\tau$ = %g" % k)
ax.set_ylim(0.8, 8)
ax.set_xlabel(r"$c = \zeta f(\rho_0)/E$")
ax.set_ylabel(r"$L^\star/L_0$", color="green")
ax2 = ax.twinx()
ax2.plot(cl_rate["zeta"] * f_over_E, cl_rate["dLdt_asymptotic"] / 10.0, "b-", lw=1, label=r"analytic $2(c-1)E/Z\cdot\tau/L_0$")
for k, col in kcols.items():
    s = np.isclose(a["kappa_tau"], k) & (a["control"] > 1)
    ax2.plot(a["control"][s], a["rate_scaled"][s], "^", color=col, ms=5, label=r"numerics, $\kappa\tau$ = %g" % k)
ax2.set_ylabel(r"$(\tau/L_0)\,(dL/dt)^*$ at t = 100", color="tab:blue")
ax.axvline(1, color="k", lw=0.8)
h1, l1 = ax.get_legend_handles_labels(); h2, l2 = ax2.get_legend_handles_labels()
legend_below(ax, 2, handles=h1 + h2, labels=l1 + l2)
# beside, not inset: the rate against kappa tau at three values of c
c_up = cs[cs > 1]
for c0, col in zip(c_up[np.linspace(0, len(c_up) - 1, 3).round().astype(int)[::-1]][::-1][-3:] if len(c_up) < 5 else c_up[[2, len(c_up) // 2, -1]], ["tab:red", "tab:green", "k"]):
    s = np.isclose(a["control"], c0)
    ins.semilogx(a["kappa_tau"][s], a["rate_scaled"][s], "o-", color=col, ms=3, lw=0.8)
    ins.axhline(a["rate_scaled_closed"][s][0], color=col, ls="--", lw=0.8)
    ins.text(0.012, a["rate_scaled_closed"][s][0] * 1.02, "c=%.2f" % c0, fontsize=6, color=col)
ins.set_xlabel(r"$\kappa\tau$"); ins.set_ylabel(r"$(\tau/L_0)\,dL/dt$ at t = 100")
ins.set_title("rate against kappa tau (dashed: closed form)", fontsize=8)
fig.subplots_adjust(wspace=0.45)
caption(fig, "Fig. 2(c). Steady size (left axis) and growth rate (right axis) against c for several kappa tau: the size follows "
             "1/(1-c) at every kappa tau while the steady state is stable; the rate approaches the closed form only as kappa tau grows (right panel).",
        "growphase sweep S1 --vary zeta=0.4:2.8:7 --vary kappa=0.1:10:3:log t=1000 --quantity simulation (fig2c_steady.csv), "
        "fig2a.csv; gp.eval('steady', zeta=Z), gp.eval('growth_rate', zeta=Z, L=1000)")
save(fig, "fig2c_size_and_rate.png")
'''),
    ("md", """## Fig. 3: length fractions of a two-part tissue against log t

Untuned (Z_l = 1.5, Z_r = 1, sigma_b = 2): all three initial ratios drift to L_l/L = Z_r/(Z_l+Z_r) = 0.4;
impedance-matched (Z_l/Z_r = 2 = L_r0/L_l0): stays at 1/3, 2/3. Time in tau_l = eta_l/E_l."""),
    ("code", r'''
# closed-form asymptotic fractions (gp.eval fractions), untuned and impedance-matched
fr_u = gp.eval("fractions", sigma_b=2, E_l=1, E_r=1, eta_l=1.5, gamma_l=1.5, eta_r=1, gamma_r=1)
fr_m = gp.eval("fractions", sigma_b=2, E_l=1, E_r=1, eta_l=2, gamma_l=2, eta_r=1, gamma_r=1)
clo = {"case": ["untuned", "matched"], "fraction_l": [fr_u.fraction_l, fr_m.fraction_l],
       "fraction_r": [fr_u.fraction_r, fr_m.fraction_r]}
fig, (ax, ins) = plt.subplots(1, 2, figsize=(10, 4.2), gridspec_kw={"width_ratios": [2.2, 1]})
tau_l = {"1to1": 1.5, "1to2": 1.5, "1to3": 1.5, "matched": 2.0}
for case, col, lab in [("1to1", "tab:blue", "1:1"), ("1to2", "tab:orange", "1:2"), ("1to3", "tab:green", "1:3"), ("matched", "0.3", "matched 1:2")]:
    d = read_csv("fig3_%s.csv" % case)
    s = d["t"] > 0
    t = d["t"][s] / tau_l[case]
    ax.semilogx(t, d["L_l"][s] / d["L"][s], "-", color=col, label=lab + " (left)")
    ax.semilogx(t, d["L_r"][s] / d["L"][s], "--", color=col, label=lab + " (right)")
for case, col in [("untuned", "r"), ("matched", "0.3")]:
    i = list(clo["case"]).index(case)
    for fr in (clo["fraction_l"][i], clo["fraction_r"][i]):
        ax.axhline(fr, color=col, lw=0.6, ls=":")
ax.set_xlabel(r"$t/\tau_l$")
ax.set_ylabel(r"$L_\alpha/L$")
ax.set_ylim(0.15, 0.85)
legend_below(ax, 4)
runs3 = read_csv("fig3_runs.csv")
ax.text(0.02, 0.03, "t = %g: fraction_l = %s (closed form 0.4; matched 1/3)" % (runs3["t_end"][0], ", ".join("%.4f" % v for v in runs3["fraction_l_final"])),
        transform=ax.transAxes, fontsize=6.5)
d = read_csv("fig3_1to1.csv")
ins.plot(d["t"] / 1.5, d["L_l"], "tab:blue", lw=0.8, label="L_l"); ins.plot(d["t"] / 1.5, d["L_r"], "tab:blue", ls="--", lw=0.8, label="L_r")
ins.set_title("1:1: the part lengths", fontsize=8); ins.set_xlabel(r"$t/\tau_l$"); ins.set_ylabel(r"$L_\alpha/\ell$"); legend_below(ins, 2)
fig.subplots_adjust(wspace=0.3)
caption(fig, "Fig. 3. Length fractions of a two-part tissue: every untuned initial ratio drifts towards Z_r/(Z_l+Z_r) = 0.4, "
             "the impedance-matched tissue keeps 1/3 : 2/3 (dotted: closed forms). Right: the part lengths of the 1:1 case.",
        "growphase simulate E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2 L_l0=.. L_r0=.. --t-end 400 --every 0.25 "
        "(fig3_*.csv: four long runs); gp.eval('fractions', ...)")
save(fig, "fig3_two_part_fractions.png")
'''),
    ("md", "## Fig. S1: imposed stress, sigma_b/E = 0.5, 1, 1.5, with the growth rate beside"),
    ("code", r'''
fig, (ax, ins) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [1.6, 1]})
for sb, col in [(0.5, "green"), (1.0, "k"), (1.5, "tab:blue")]:
    r = gp.simulate(sigma_b=sb, t_end=400, every=0.5)          # the package: arrays and summary in-process
    ax.plot(r.t, r.L / 10.0, color=col, label=r"$\sigma_b/E$ = %g: %s" % (sb, r.regime))
    ins.plot(r.t, r.dLdt / 10.0, color=col, lw=0.8, label=r"$\sigma_b/E$ = %g" % sb)
    if "L_star" in r.outputs:
        ax.axhline(r.L_star / 10.0, color=col, ls="--", lw=0.8, label="closed form L*/L0 = %g" % (r.L_star / 10))
    if "growth_rate_asymptotic" in r.outputs:
        ins.axhline(r.growth_rate_asymptotic / 10.0, color=col, ls="--", lw=0.8, label="closed form 2(sigma_b-E)/Z tau/L0")
        print("sigma_b = %g: dL/dt at t = %g: %.4f (closed form 2(sigma_b - E)/Z = %g)" % (sb, r.t_end, r.dLdt_final, r.growth_rate_asymptotic))
ins.set_ylim(0, 0.2); ins.set_xlabel(r"$t/\tau$"); ins.set_ylabel(r"$(\tau/L_0)\,dL/dt$"); legend_below(ins, 2)
ins.set_title("growth rate", fontsize=8)
ax.set_xlabel(r"$t/\tau$"); ax.set_ylabel(r"$L/L_0$"); ax.set_yscale("log")
legend_below(ax, 2)
fig.subplots_adjust(wspace=0.3)
caption(fig, "Fig. S1. Imposed stress: sigma_b/E = 0.5 comes to rest at L*/L0 = 2, sigma_b/E = 1.5 grows with (tau/L0) dL/dt -> "
             "2(sigma_b-E)/Z tau/L0 = 0.1 (right), sigma_b/E = 1 still diverges at t = 400 (undecided). Dashed: closed forms.",
        "gp.simulate(sigma_b=S, t_end=400, every=0.5) (= growphase simulate sigma_b=S --t-end 400 --every 0.5); closed forms from its summary")
save(fig, "figS1_imposed_stress.png")
'''),
    ("md", """## The eps^3 law near the threshold

eps = 1 - sigma_b/E. |mu_1| against eps by every solver of `growphase scaling`, the asymptote
(E pi^2/(gamma L0^2)) eps^3, the local exponent d ln|mu_1|/d ln eps, and each solver's relative error
against the exact rate (its accuracy limit). The crossover eps_c = L0/(pi ell) from eps^3 to eps
lies beyond eps = 1 for L0 = 10 (eps_c = 3.18), so L0 = 1 (eps_c = 0.318) is shown too."""),
    ("code", r'''
sc = read_csv("eps3_scaling.csv")
try:
    stp = read_csv("eps3_stepper.csv")
except FileNotFoundError:
    stp = None
fig, axs = plt.subplots(1, 3, figsize=(13, 4.2))
styles = {"dense": ("o", 6), "dense_direct": ("s", 4), "arpack": ("^", 4), "exact": ("+", 7)}
for L0, col in [(10, "tab:blue"), (1, "tab:red")]:
    s0 = (sc["L0"] == L0) & (sc["family"] == "cosine")
    ex = s0 & (sc["solver"] == "exact")
    axs[0].loglog(sc["eps"][ex], -sc["asymptote"][ex], "-", color=col, lw=0.8, label="asymptote, L0=%g" % L0)
    for solver, (m, ms) in styles.items():
        s = s0 & (sc["solver"] == solver)
        axs[0].loglog(sc["eps"][s], -sc["mu1"][s], m, color=col, ms=ms, mfc="none", label="%s, L0=%g" % (solver, L0))
        axs[2].loglog(sc["eps"][s], np.maximum(sc["rel_err"][s], 1e-17), m + "-", color=col, ms=ms, lw=0.5, mfc="none", label="%s, L0=%g" % (solver, L0))
    axs[1].semilogx(sc["eps"][ex], sc["exponent"][ex], "o", color=col, ms=3, label="local exponent, L0=%g" % L0)
    axs[1].semilogx(sc["eps"][ex], sc["exponent_analytic"][ex], "-", color=col, lw=0.8)
    eps_c = sc["eps_c"][ex][0]
    for axx in axs[:2]:
        if eps_c < 1:
            axx.axvline(eps_c, color=col, ls=":", lw=1)
    axs[1].text(1e-6, 1.3 if L0 == 1 else 1.6, "crossover eps_c = %.3g (L0=%g)" % (eps_c, L0), color=col, fontsize=7,
                transform=axs[1].get_xaxis_transform() if False else axs[1].transData)
sp = (sc["family"] == "poly") & (sc["solver"] == "dense")
axs[2].loglog(sc["eps"][sp], np.maximum(sc["rel_err"][sp], 1e-17), "x-", color="tab:green", lw=0.5, label="poly N=16 dense, L0=10")
if stp is not None:
    eps_s = 1 - stp["sigma_b"]
    axs[0].loglog(eps_s, stp["relaxation_rate"], "k*", ms=8, label="time-stepper fit (L0=10)")
axs[0].set_xlabel(r"$\varepsilon = 1-\sigma_b/E$"); axs[0].set_ylabel(r"$|\mu_1|\ \tau$")
axs[0].legend(fontsize=5.5, ncol=2)
axs[1].set_xlabel(r"$\varepsilon$"); axs[1].set_ylabel(r"$d\ln|\mu_1|/d\ln\varepsilon$"); axs[1].set_ylim(0.8, 3.2)
axs[1].axhline(3, color="k", lw=0.5); axs[1].axhline(1, color="k", lw=0.5)
axs[2].set_xlabel(r"$\varepsilon$"); axs[2].set_ylabel("relative error of mu_1 (floored at 1e-17)")
axs[2].legend(fontsize=5.5)
ran = np.isfinite(sc["mu1"])       # a solver the run did not use has mu1 = null (its limits are then meaningless)
lost = sorted(set("%s %s L0=%g: %.2g" % (f, so, l0, v) for f, so, l0, v in zip(sc["family"], sc["solver"], sc["L0"], sc["limit_lost_1e-8_at"]) if np.isfinite(v)) & set(
    "%s %s L0=%g: %.2g" % (f, so, l0, v) for f, so, l0, v, r in zip(sc["family"], sc["solver"], sc["L0"], sc["limit_lost_1e-8_at"], ran) if r))
axs[2].set_title("accuracy limit (rel. err 1e-8 lost at): " + ("; ".join(lost) if lost else "never, down to eps = %.0e, for every solver run" % np.nanmin(sc["eps"])), fontsize=7)
print("solvers run:", sorted(set(zip(sc["family"][ran], sc["solver"][ran]))))
print("max relative error of mu_1 over all eps, per solver:", {"%s/%s/L0=%g" % k: float(np.nanmax(sc["rel_err"][(sc["family"] == k[0]) & (sc["solver"] == k[1]) & (sc["L0"] == k[2])]))
      for k in sorted(set(zip(sc["family"][ran], sc["solver"][ran], sc["L0"][ran])))})
fig.subplots_adjust(wspace=0.3, top=0.84)
caption(fig, "The eps^3 law near the threshold: the slowest rate |mu_1| against eps = 1 - sigma_b/E by every solver, with the asymptote "
             "(E pi^2/gamma L0^2) eps^3 (left), its local exponent (middle) and each solver's error against the exact rate (right).",
        "growphase scaling [L0=1] --eps 0.9:1e-8:41 --solver all --json (eps3_scaling.csv; gp.scaling gives the same); "
        "stars: growphase simulate sigma_b=S --t-end 1500 relaxation_rate (eps3_stepper.csv: long runs)", 160)
save(fig, "eps3_law.png")
'''),
]

MOVIES = [
    ("md", """# Movies S1-S3: u, v, rho on the moving domain

The fields come straight from the Python package: `gp.simulate(..., fields=True)` returns them as an
xarray Dataset (dims time and material coordinate X, the same variables and attributes as
`growphase simulate --fields FILE.nc`). Animated GIFs (matplotlib's pillow writer) and a PNG strip of
snapshots for each."""),
    ("code", COMMON),
    ("code", r'''
from matplotlib import animation
RUNS = {"S1": dict(zeta=2, kappa=1, t_end=300, every=5, dx=0.2),
        "S2": dict(zeta=10, kappa=1, t_end=30, every=1, dx=0.2),
        "S3": dict(zeta=2, kappa=0.1, t_end=400, every=4, dx=0.2)}
RESULTS = {}  # the runs, kept for the space-time images below
def call_text(kw):
    return "gp.simulate(%s, fields=True)" % ", ".join("%s=%g" % kv for kv in kw.items())
def movie(tag, title, max_frames=40):
    kw = RUNS[tag]
    r = RESULTS[tag] = gp.simulate(**kw, fields=True)
    ds = r.fields
    print(tag, r.regime, "L_final/L0 = %.4g" % (r.L_final / 10), "oscillation period", r.oscillation_period,
          "fields:", dict(ds.sizes))
    ts = ds.time.values
    idx = np.arange(len(ts))
    if len(idx) > max_frames:
        idx = idx[np.linspace(0, len(idx) - 1, max_frames).round().astype(int)]
    xmax = float(np.abs(ds.x).max()) * 1.05
    lims = [(float(ds[k].min()), float(ds[k].max())) for k in ("u", "v", "rho")]
    fig, axs = plt.subplots(3, 1, figsize=(5, 4.8), sharex=True)
    lines = []
    for axx, k, (lo, hi) in zip(axs, ("u", "v", "rho"), lims):
        pad = 0.05 * (hi - lo + 1e-12)
        axx.set_ylim(lo - pad, hi + pad); axx.set_xlim(-xmax, xmax); axx.set_ylabel(k)
        lines.append(axx.plot([], [], lw=1.2)[0])
        axx.axhline(0, color="0.8", lw=0.5)
    axs[-1].set_xlabel(r"$x/\ell$ (current configuration)")
    head = fig.suptitle("", fontsize=8)
    fig.text(0.01, 0.005, wrap("Data: " + call_text(kw), 90), fontsize=5.5, family="monospace", color="0.25")
    def draw(i):
        x = ds.x.values[i]
        for ln, k in zip(lines, ("u", "v", "rho")):
            ln.set_data(x, ds[k].values[i])
        head.set_text("Movie %s (%s)\nt = %.1f tau, L/L0 = %.3f" % (tag, title, ts[i], float(ds.L.values[i]) / 10))
        return lines
    anim = animation.FuncAnimation(fig, draw, frames=list(idx), blit=False)
    gif = os.path.join(FIGS, "movie%s.gif" % tag)
    anim.save(gif, writer=animation.PillowWriter(fps=10), dpi=60)
    plt.close(fig)
    print("wrote", gif, len(idx), "frames")
    # a strip of snapshots as PNG
    fig, axs = plt.subplots(1, 3, figsize=(10, 2.8))
    pick = idx[np.linspace(0, len(idx) - 1, 6).round().astype(int)]
    cmap = plt.get_cmap("viridis")
    for j, i in enumerate(pick):
        for axx, k in zip(axs, ("u", "v", "rho")):
            axx.plot(ds.x.values[i], ds[k].values[i], color=cmap(j / 5), lw=1, label="t = %.0f" % ts[i])
    for axx, k in zip(axs, ("u", "v", "rho")):
        axx.set_xlabel(r"$x/\ell$"); axx.set_title(k)
    fig.tight_layout()
    legend_below(axs[1], 6)
    caption(fig, "Movie %s (%s): displacement u, velocity v and density rho against the current position, six times "
                 "(colour: early dark, late yellow)." % (tag, title), call_text(kw), 150)
    save(fig, "movie%s_snapshots.png" % tag)
'''),
    ("code", 'movie("S1", "c = 0.5, kappa tau = 1: comes to rest")'),
    ("code", 'movie("S2", "c = 2.5, kappa tau = 1: grows at the edges")'),
    ("code", 'movie("S3", "c = 0.5, kappa tau = 0.1: oscillates")'),
    ("md", """## Space-time images of S1 and S3 from the netCDF file

The fields written to netCDF-4 (`Dataset.to_netcdf`, the same layout as `growphase simulate --fields
FILE.nc`: dims time and material coordinate X) and read back with `xarray.open_dataset`: the density
rho(X, t) and the velocity v(X, t) as images over the material coordinate and time. S1 relaxes to the
uniform state; S3 keeps oscillating, its pattern the least-stable complex pair of the spectrum."""),
    ("code", r'''
import tempfile
import xarray as xr
NCDIR = tempfile.mkdtemp(prefix="growphase-movies-")
def spacetime(tag, title):
    kw = RUNS[tag]
    path = os.path.join(NCDIR, "movie%s_fields.nc" % tag)  # a scratch folder: the figures folder keeps figures only
    r = RESULTS.get(tag) or gp.simulate(**kw, fields=True)
    r.fields.to_netcdf(path)
    with xr.open_dataset(path) as ds:
        print(tag, "read back", path, dict(ds.sizes), "scheme", ds.attrs["scheme"], "zeta", ds.attrs["param_zeta"],
              "kappa", ds.attrs["param_kappa"])
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
        X, tt = ds.X.values, ds.time.values
        rho, v = ds.rho.values, ds.v.values
        dr = max(float(np.abs(rho - 1).max()), 1e-12)
        im = axs[0].pcolormesh(X, tt, rho - 1, shading="nearest", cmap="PuOr_r", vmin=-dr, vmax=dr)
        fig.colorbar(im, ax=axs[0], label=r"$\rho/\rho_0 - 1$")
        vm = max(float(np.percentile(np.abs(v), 99)), 1e-12)  # the start-up transient at the edges saturates
        im = axs[1].pcolormesh(X, tt, v, shading="nearest", cmap="RdBu_r", vmin=-vm, vmax=vm)
        fig.colorbar(im, ax=axs[1], label=r"$v\ [\ell/\tau]$")
        for ax, name in zip(axs, ("density", "velocity")):
            ax.set_xlabel(r"material coordinate $X/\ell$")
            ax.set_title("%s %s (%s)" % (tag, name, title), fontsize=8)
        axs[0].set_ylabel(r"$t/\tau$")
    caption(fig, "Movie %s as space-time images: the density deviation rho/rho0 - 1 (left) and the velocity v (right) "
                 "against the material coordinate X (rows: output times), read back from the netCDF file." % tag,
            call_text(kw) + ".fields.to_netcdf(FILE); xarray.open_dataset(FILE)", 150)
    save(fig, "movie%s_spacetime.png" % tag)
'''),
    ("code", 'spacetime("S1", "c = 0.5, kappa tau = 1")'),
    ("code", 'spacetime("S3", "c = 0.5, kappa tau = 0.1")'),
]

EIGEN = [
    ("md", """# Eigenfunctions of the least-stable modes of S1 and S3

`gp.spectrum(..., eigenfunctions=True)` returns, beside each eigenvalue mu (least stable first), its
eigenfunction on 101 points of the material coordinate X/L0: the displacement perturbation delta u
and the density perturbation delta rho (complex; normalised so that max |delta u| = 1, delta u real and
positive there). Real part solid, imaginary part dashed (drawn where it is not zero); of a complex
pair only the member with Im mu > 0 is drawn (the other is its conjugate). The mode index n is the
number of the sine or cosine that carries the eigenfunction."""),
    ("code", COMMON),
    ("code", r'''
def eigenfunctions(tag, K=4):
    sc = gp.scene(tag)
    r = gp.spectrum(sc.params, modes=2 * K, eigenfunctions=True)
    f = r.eigenfunctions
    X = f["X_over_L0"]
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.8), sharex=True)
    cols = plt.get_cmap("tab10")
    shown = [j for j in range(len(r.eigenvalues)) if r.eigenvalues[j].imag >= 0][:K]  # one of each conjugate pair
    for c, j in enumerate(shown):
        mu, n = r.eigenvalues[j], int(r.mode_index[j])
        lab = "n = %s: mu = %.5g%s" % (n if n > 0 else "?", mu.real, " +- %.5gi (a pair)" % mu.imag if mu.imag else "")
        for ax, key in zip(axs, ("du", "drho")):
            ax.plot(X, f[key][j].real, color=cols(c), lw=1.2, label=lab if key == "du" else None)
            if np.abs(f[key][j].imag).max() > 1e-6:
                ax.plot(X, f[key][j].imag, color=cols(c), lw=0.9, ls="--")
        print("%s eigenvalue %d: n = %d, mu = %s, err bound %s, resolved %s" % (tag, j + 1, n, mu, r.err[j],
              None if r.resolved is None else bool(r.resolved[j])))
    axs[0].set_ylabel(r"$\delta u$ (max $|\delta u|$ = 1)")
    axs[1].set_ylabel(r"$\delta\rho$ (same scaling)")
    for ax in axs:
        ax.set_xlabel(r"material coordinate $X/L_0$")
        ax.axhline(0, color="0.8", lw=0.5)
    axs[0].set_title("%s (%s): displacement" % (tag, ", ".join("%s = %s" % kv for kv in sc.params.items())), fontsize=8)
    axs[1].set_title("%s: density" % tag, fontsize=8)
    legend_below(axs[0], 2)
    fig.subplots_adjust(wspace=0.28)
    caption(fig, "Eigenfunctions of the %d least-stable modes (a complex pair counted once) of %s about its uniform steady state (%s): "
                 "delta u and delta rho against the material coordinate, labelled with the mode index n and the "
                 "eigenvalue mu (1/tau); real parts solid, imaginary parts dashed. Method: %s." %
                 (K, tag, "stable" if r.stable else "unstable: Re mu_1 > 0", r.method),
            "gp.spectrum(gp.scene(%r).params, modes=%d, eigenfunctions=True)" % (tag, 2 * K), 140)
    save(fig, "eigenfunctions_%s.png" % tag)
    return r
'''),
    ("code", 'r1 = eigenfunctions("S1")'),
    ("code", 'r3 = eigenfunctions("S3")'),
]

BIF = [
    ("md", """# Where S3 goes: the Hopf bifurcation of the uniform state and its branch of periodic orbits

S3's family: zeta = 2 (c = 0.5), rho_bc = rho0, kappa varied. Above kappa_c = 0.15275330216397 (the
closed form: the trace of MODEL.md's 2x2 per mode vanishes) the uniform state is stable; below it loses
stability through a complex pair (mode n = 7 on this mesh's count) and a periodic orbit is born. The
first Lyapunov coefficient l1 < 0 makes the Hopf bifurcation supercritical: the orbit exists below
kappa_c, is stable, and its L amplitude grows like the square-root law L_coef sqrt(kappa_c - kappa)
that l1 predicts. The branch (Newton shooting on the semi-discrete model, natural continuation from
the Hopf point, and four orbits nearer onset each shot from the square-root law's guess) is read from
`data/figures/bif_orbit_branch.json`, written by `notebooks/make_bif_data.py` with `gp.orbit`; one
orbit is computed live. All on the mesh N = 24: the amplitudes and the square-root law are that discrete
system's (N = 48 moves l1 at the Hopf point by 3%, from -0.1313 to -0.1354: N = 24 is not converged in
l1)."""),
    ("code", COMMON),
    ("code", r'''
import json
with open(os.path.join(DATA, "bif_orbit_branch.json")) as fh:
    B = json.load(fh)
h = B["hopf"]
kc, Lc = h["kappa"], h["L_amplitude_coefficient"]
# the continued branch and, closer to onset, orbits shot on their own from the square-root law's guess
rows = [(x["kappa"], x["L_amplitude"], x["period"], x["stable"]) for x in B["branch"]]
rows += [(d["inputs"]["kappa"], 0.5 * (d["L_max"] - d["L_min"]), d["period"], d["stable"]) for d in B.get("near_onset", [])]
rows.sort()
k = np.array([r_[0] for r_ in rows]); amp = np.array([r_[1] for r_ in rows]); per = np.array([r_[2] for r_ in rows])
stab = [r_[3] for r_ in rows]
law = Lc * np.sqrt(np.abs(kc - k))
print("Hopf point kappa_c = %.14g (closed form 0.15275330216397; mesh %d), omega = %.10g, l1 = %.6g +- %.1e (%s)" %
      (kc, B["mesh"], h["omega"], h["lyapunov"], h["lyapunov_err"], h["criticality"]))
print("%d orbits on the branch, %d nearer onset; events: %s" % (len(B["branch"]), len(B.get("near_onset", [])), [e["type"] for e in B["events"]]))
# one orbit live, on the same mesh (a few seconds): it must fall on the curve
live = gp.orbit(zeta=2, kappa=0.1478, start="hopf", mesh=24)
print("live:", live)

fig, (ax, axp) = plt.subplots(1, 2, figsize=(10.5, 4.2), gridspec_kw={"width_ratios": [1.5, 1]})
kk = np.linspace(k.min() * 0.97, kc, 200)
ax.plot(kk, Lc * np.sqrt(kc - kk), ":", color="tab:orange", lw=1.5, label=r"square-root law $L_{coef}\sqrt{\kappa_c - \kappa}$ from $l_1$")
s = np.array([v is True for v in stab]); u = np.array([v is False for v in stab]); q = ~(s | u)
ax.plot(k, amp, "-", color="tab:blue", lw=1)
ax.plot(k[s], amp[s], "o", color="tab:blue", ms=4, label="periodic orbit, stable (Floquet)")
if u.any():
    ax.plot(k[u], amp[u], "o", mfc="none", color="tab:red", ms=5, label="periodic orbit, unstable")
if q.any():
    ax.plot(k[q], amp[q], "x", color="0.3", ms=5, label="periodic orbit, stability cannot tell")
kr = np.linspace(k.min() * 0.97, kc * 1.08, 2)
ax.plot([kc, kr[1]], [0, 0], "-", color="k", lw=2, label="uniform steady state, stable")
ax.plot([kr[0], kc], [0, 0], "--", color="k", lw=1.5, label="uniform steady state, unstable")
ax.plot([0.1478], [0.5 * (live.L_max - live.L_min)], "D", mfc="none",
        color="tab:green", ms=7, label="live gp.orbit at kappa tau = 0.1478")
ax.axvline(0.15275330216397, color="0.6", lw=0.6)
ax.text(0.15275330216397, ax.get_ylim()[1] * 0.96, r" $\kappa_c$", fontsize=7, va="top", color="0.4")
ax.set_xlabel(r"$\kappa\tau$"); ax.set_ylabel(r"L amplitude $(L_{max} - L_{min})/2\ [\ell]$")
legend_below(ax, 2)
axp.plot(k, per, "o-", color="tab:blue", ms=3, lw=1, label="orbit period")
axp.axhline(2 * np.pi / h["omega"], color="tab:orange", ls=":", lw=1.5, label=r"$2\pi/\omega$ at the Hopf point")
axp.set_xlabel(r"$\kappa\tau$"); axp.set_ylabel(r"period $[\tau]$")
legend_below(axp, 1)
fig.subplots_adjust(wspace=0.3)
lost = [i for i in range(1, len(k)) if stab[i] != stab[i - 1] and None not in (stab[i], stab[i - 1])]
lost_text = ("; it loses stability between kappa tau = %.4g and %.4g (a Floquet multiplier leaves the unit circle: "
             "a secondary bifurcation, not located)" % (k[lost[0] - 1], k[lost[0]])) if lost else ""
caption(fig, "Bifurcation diagram of S3's family (zeta = 2, rho_bc = rho0): the L amplitude of the periodic orbit against "
             "kappa tau (left) and its period (right). The uniform state is stable above kappa_c and unstable below (dashed); "
             "the orbit born there is stable and follows the square-root law near onset (dotted), departing from it "
             "further away%s. S3 itself is kappa tau = 0.1." % lost_text,
        B["call"] + " (data/figures/bif_orbit_branch.json, notebooks/make_bif_data.py; the branch = growphase orbit zeta=2 "
        "--vary kappa=0.09:0.155:14 --mesh 24 --json); live: gp.orbit(zeta=2, kappa=0.1478, start='hopf', mesh=24)", 115)
save(fig, "bifurcation_S3.png")
near = range(len(k))
for i in sorted(near):
    print("kappa = %.6g: amplitude %.6g, square-root law %.6g (ratio %.4f)" % (k[i], amp[i], law[i], amp[i] / law[i]))
'''),
]

WP = [
    ("md", """# Work-precision: error against wall time, one curve per method

Seconds are the CLI's own timings (`seconds` in its JSON). All data from `data/figures/wp_*.csv`,
written by `notebooks/make_figure_data.sh`. The notebook subtracts reference values only."""),
    ("code", COMMON),
    ("md", """## Spectra: the six least-stable rates of two-part-untuned 1:2 at sigma_b = 0.5

Error = max over k <= 6 of |mu_k - mu_k(exact)|/|mu_k(exact)|, the exact dispersion relation as
reference. Cosine Galerkin over N (dense and ARPACK), its remedy the piecewise-polynomial family
over N, and the exact solver."""),
    ("code", r'''
sp = read_csv("wp_spectrum.csv")
ex = np.where(sp["method"] == "exact")[0][0]
ref = np.array([sp["mu%d_re" % k][ex] for k in range(1, 7)])
err = np.zeros(len(sp["method"]))
for k in range(1, 7):
    err = np.maximum(err, np.abs(sp["mu%d_re" % k] - ref[k - 1]) / np.abs(ref[k - 1]))
fig, ax = plt.subplots(figsize=(6.4, 4.4))
for m, st in [("cosine-dense", "o-"), ("cosine-arpack", "s-"), ("poly-dense", "^-"), ("poly-arpack", "v-")]:
    s = sp["method"] == m
    ax.loglog(sp["seconds"][s], np.maximum(err[s], 1e-16), st, ms=4, label=m)
    for t, e, n in zip(sp["seconds"][s], np.maximum(err[s], 1e-16), sp["N"][s]):
        ax.annotate("%d" % n, (t, e), fontsize=6, xytext=(2, 2), textcoords="offset points")
ax.loglog([sp["seconds"][ex]], [1e-16], "k*", ms=10, label="exact (the reference; drawn at 1e-16)")
ax.set_xlabel("wall time [s] (as reported; includes the N vs 2N drift check)")
ax.set_ylabel("max relative error, 6 least-stable rates")
ax.legend(fontsize=7)
caption(fig, "Spectra, work against precision: the cosine basis converges like 1/N (the interface kink), the per-part polynomial "
             "family reaches rounding by N ~ 16, the exact dispersion relation is the reference. Labels: N.",
        "growphase spectrum E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=0.5 L_l0=10 L_r0=20 --modes 6 "
        "[--solver dense|arpack|exact] [--family cosine|poly] --basis N --json (wp_spectrum.csv: timings)", 100)
save(fig, "wp_spectrum.png")
for m in ["cosine-dense", "cosine-arpack", "poly-dense", "poly-arpack"]:
    s = sp["method"] == m
    j = np.argmin(err[s])
    print("%-14s best error %.2e at N = %d in %.3g s" % (m, err[s][j], sp["N"][s][j], sp["seconds"][s][j]))
print("exact solver: %.3g s" % sp["seconds"][ex])
'''),
    ("md", """## Time-stepper: L(t = 20 tau) of imposed-determinate (sigma_b = 0.5)

The paper scheme over dt (dx = 0.05) and over dx (dt = 0.0025); the accurate scheme over tol;
the reference is the accurate scheme at its tightest tol. The FEniCS peer's points are drawn if
`data/figures/fenics_peer*.csv` exists."""),
    ("code", r'''
def wp_curves(ax, d, Lref, methods):
    """one error-vs-seconds curve per (method, style, parameter) of d, points labelled by the
    parameter; returns {method: (seconds, error, parameter)} for the methods present"""
    out = {}
    for m, st, key in methods:
        s = d["method"] == m
        if not s.any():
            continue
        e = np.abs(d["L_final"][s] - Lref)
        ax.loglog(d["seconds"][s], e, st, ms=4, label=m + " (over %s)" % key)
        for t, ee, v in zip(d["seconds"][s], e, d[key][s]):
            ax.annotate("%g" % v, (t, ee), fontsize=6, xytext=(2, 2), textcoords="offset points")
        out[m] = (d["seconds"][s], e, d[key][s])
    return out

ws = read_csv("wp_stepper.csv")
r = np.where(ws["method"] == "reference")[0][0]
Lref = ws["L_final"][r]
fig, ax = plt.subplots(figsize=(6.4, 4.4))
wp_curves(ax, ws, Lref, [("paper-dt", "o-", "dt"), ("paper-dx", "s-", "dx"), ("accurate", "^-", "tol")])
peer = sorted(glob.glob(os.path.join(DATA, "fenics_imposed_determinate*.csv")))
peer_note = "FEniCS peer: no data in data/figures (bench/fenics_peer.py not run yet)"
for pth in peer:
    p = read_csv(os.path.basename(pth))
    if "t" in p and "L" in p and np.isclose(p["t"][-1], 20.0):
        e_peer = abs(p["L"][-1] - Lref)
        if "seconds" in p:
            ax.loglog([p["seconds"][-1]], [e_peer], "kD", ms=7, label="FEniCS peer")
        else:
            ax.axhline(e_peer, color="k", ls=":", lw=1, label="FEniCS peer (bench/fenics_peer.py): error only, no wall time in its CSV")
        peer_note = "FEniCS peer %s: L(20) = %.12g, error %.2e" % (os.path.basename(pth), p["L"][-1], e_peer)
        break
ax.text(0.98, 0.97, peer_note + "\nreference: accurate, tol = %g, L = %.12g (its L_err_max %.1e)" % (ws["tol"][r], Lref, ws["L_err_max"][r]),
        transform=ax.transAxes, fontsize=6.5, ha="right", va="top")
ax.set_xlabel("wall time [s]"); ax.set_ylabel(r"$|L(20) - L_{ref}(20)|\ /\ \ell$")
ax.legend(fontsize=7, loc="lower left")
caption(fig, "Time-stepper, work against precision for L(20) of imposed-determinate: the paper scheme is first order in dt, "
             "the accurate scheme meets its tolerance. Labels: dt, dx or tol.",
        "growphase simulate sigma_b=0.5 --t-end 20 [--scheme paper --dt DT --dx DX | --scheme accurate --tol TOL] --json "
        "(wp_stepper.csv: timings)", 100)
save(fig, "wp_stepper.png")
print(peer_note)
'''),
    ("md", """## Time-stepper with the density: L(t = 20 tau) of S1 (zeta = 2, kappa = 1, D = 0.1)

The paper scheme over dt (dx = 0.05, diffusion backward Euler); the accurate scheme over tol with
each of its integrators: ark4 (IMEX, diffusion implicit, dense output; the default) and
rk8pd (explicit, limited by the diffusion's stability on the fine meshes its tolerance asks for).
Reference: the paper's Eulerian equations by Chebyshev collocation and DOP853 at rtol 1e-12
(`tests/stepper/reference_eulerian.py`), L(20) = 15.0888168247836, independent of growphase."""),
    ("code", r'''
wa = read_csv("wp_stepper_active.csv")
Lref_a = 15.0888168247836
fig, ax = plt.subplots(figsize=(6.4, 4.4))
best = wp_curves(ax, wa, Lref_a, [("paper-dt", "o-", "dt"), ("accurate-ark4", "^-", "tol"), ("accurate-rk8pd", "v--", "tol")])
ax.set_xlabel("wall time [s]"); ax.set_ylabel(r"$|L(20) - L_{ref}(20)|\ /\ \ell$")
ax.legend(fontsize=7, loc="lower left")
caption(fig, "Time-stepper with the density (S1), work against precision for L(20) against an independent Chebyshev reference: "
             "the IMEX ark4 integrator beats both the paper scheme and the explicit rk8pd. Labels: dt or tol.",
        "growphase simulate S1 --t-end 20 [--scheme paper --dt DT | --scheme accurate --tol TOL --integrator ark4|rk8pd] --json "
        "(wp_stepper_active.csv: timings)", 100)
save(fig, "wp_stepper_active.png")
# the cheapest accurate run whose error is at most the paper scheme's at its default dt = 0.01
pt, pe, pdt = best["paper-dt"]
i = int(np.argmin(np.abs(pdt - 0.01)))
for m in ("accurate-ark4", "accurate-rk8pd"):
    if m in best:
        t, e, _ = best[m]
        ok = e <= pe[i]
        if ok.any():
            j = np.where(ok)[0][np.argmin(t[ok])]
            print("%s: error %.2e in %.3g s; paper dt = %g: error %.2e in %.3g s (%.1fx the paper scheme's time)" %
                  (m, e[j], t[j], pdt[i], pe[i], pt[i], t[j] / pt[i]))
'''),
    ("md", """## A closed form against the time-stepper, for the same number

L* (sigma_b = 0.5), the asymptotic dL/dt (sigma_b = 1.5) and the left fraction of two-part 1:1:
the time-stepper's error as it integrates longer (labels: t_end), beside the closed form that
`growphase run` uses (its seconds; its error is its own estimate, or drawn at 1e-16)."""),
    ("code", r'''
cs = read_csv("wp_closed_stepper.csv")
run = read_csv("wp_closed_run.csv")
def run_row(scene, q):
    i = [k for k in range(len(run["scene"])) if run["scene"][k] == scene and run["question"][k] == q][0]
    return run["value"][i], run["seconds"][i], run["error_estimate"][i], run["method"][i]
items = [("Lstar", "L*/L0 (sigma_b = 0.5)", "imposed-determinate", "steady_size", lambda d: np.abs(d["L_final"] / 10 - 2.0)),
         ("dLdt", "dL/dt (sigma_b = 1.5)", "imposed-indeterminate", "growth_rate", lambda d: np.abs(d["dLdt_final"] - 1.0)),
         ("fraction", "L_l/L (two-part 1:1)", "two-part-untuned-1to1", "fractions", lambda d: np.abs(d["fraction_l_final"] - 0.4))]
fig, ax = plt.subplots(figsize=(6.6, 4.4))
lines = []
for (key, lab, scene, q, errf), col in zip(items, ["tab:green", "tab:blue", "tab:red"]):
    s = cs["number"] == key
    d = {k: v[s] for k, v in cs.items()}
    e = errf(d)
    ax.loglog(d["seconds"], e, "o-", color=col, ms=4, label="time-stepper: " + lab)
    for t, ee, te in zip(d["seconds"], e, d["t_end"]):
        ax.annotate("%g" % te, (t, ee), fontsize=6, xytext=(2, 2), textcoords="offset points")
    val, sec, est, meth = run_row(scene, q)
    ee = est if np.isfinite(est) and est > 0 else 1e-16
    ax.loglog([sec], [ee], "*", color=col, ms=12, label="%s: %s = %.6g" % (meth, q, val))
    lines.append("%s: closed form %.2g s vs time-stepper %.2g s for error %.1e (t_end = %g): %.0fx" %
                 (lab, sec, d["seconds"][-1], e[-1], d["t_end"][-1], d["seconds"][-1] / sec))
ax.set_xlabel("wall time [s]"); ax.set_ylabel("error (closed forms: own estimate, or 1e-16)")
ax.legend(fontsize=6.5, loc="center right")
caption(fig, "Model no more than a scene needs: a closed form answers in microseconds what the time-stepper approaches only as it "
             "integrates longer (labels: t_end).",
        "growphase simulate ... --t-end T --json (wp_closed_stepper.csv) and growphase run imposed-determinate "
        "imposed-indeterminate two-part-untuned-1to1 --json (wp_closed_run.csv: timings)", 100)
save(fig, "wp_closed_vs_stepper.png")
print("\n".join(lines))
'''),
]

STAB = [
    ("md", """# Stability map of the active model in the c - kappa tau plane

Below c = 1 the steady state exists; the Galerkin spectrum (`sweep S1 --quantity spectrum`) says
whether its least-stable eigenvalue is complex (oscillation) and whether it has positive real part
(instability). The stability boundary itself is a curve, from `gp.boundary` (for each c the kappa tau
at which the uniform state first loses stability, located to 1e-12, with the critical mode n, the
frequency and the first Lyapunov coefficient, and the codimension-2 points where the critical mode
changes), read from `data/figures/bif_boundary.json` (written by `notebooks/make_bif_data.py`); the
markers are the time-stepper's observed regimes from the Fig. 2(a) sweep (t = 100 tau)."""),
    ("code", COMMON),
    ("code", r'''
sp = read_csv("stability_spectrum.csv")
am = read_csv("stability_active_modes.csv")
a = read_csv("fig2a.csv")
f_over_E = np.nanmedian(a["control"] / a["zeta"])
zs, ks = np.unique(sp["zeta"]), np.unique(sp["kappa"])
cls = np.full((len(ks), len(zs)), np.nan)
amu = np.full((len(ks), len(zs)), np.nan)
for i in range(len(sp["zeta"])):
    if sp["status"][i] != "ok":
        continue
    unstable = sp["mu1_re"][i] > 0
    osc = sp["mu1_im"][i] != 0
    cls[np.searchsorted(ks, sp["kappa"][i]), np.searchsorted(zs, sp["zeta"][i])] = 2 * unstable + osc
for i in range(len(am["zeta"])):
    if am["status"][i] == "ok":
        amu[np.searchsorted(ks, am["kappa"][i]), np.searchsorted(zs, am["zeta"][i])] = 1.0 if am["stable"][i] == "false" else 0.0
c = zs * f_over_E
def edges(v, log=False):
    v = np.log10(v) if log else v
    e = np.concatenate([[v[0] - (v[1] - v[0]) / 2], (v[1:] + v[:-1]) / 2, [v[-1] + (v[-1] - v[-2]) / 2]])
    return 10 ** e if log else e
from matplotlib.colors import ListedColormap
cmap = ListedColormap(["#d9f0d3", "#a6dba0", "#fdae61", "#d7191c"])
fig, ax = plt.subplots(figsize=(7.6, 4.8))
ax.pcolormesh(edges(c), edges(ks, True), cls, cmap=cmap, vmin=-0.5, vmax=3.5, shading="flat")
import json
with open(os.path.join(DATA, "bif_boundary.json")) as fh:
    BD = json.load(fh)
bz = np.array([q[BD["vary"]] for q in BD["points"]]); bk = np.array([q[BD["along"]] for q in BD["points"]])
bn = np.array([q["mode_index"] for q in BD["points"]])
bl = np.array([np.nan if q["lyapunov"] is None else q["lyapunov"] for q in BD["points"]])
ax.plot(bz * f_over_E, bk, "k-", lw=1.6, zorder=4)
ax.plot(bz * f_over_E, bk, "k.", ms=3, zorder=4)
for i, (z0, k0, n0) in enumerate(zip(bz, bk, bn)):  # the critical mode at the ends and every fourth point
    if i % 4 == 0 or i == len(bz) - 1:
        ax.annotate("n=%d" % n0, (z0 * f_over_E, k0), xytext=(-24, 2), textcoords="offset points", fontsize=6.5)
evmark = {"double_hopf": ("*", "tab:purple", "double Hopf (critical mode changes)"),
          "hopf_meets_real": ("D", "tab:brown", "Hopf meets a real crossing"),
          "generalized_hopf": ("s", "tab:pink", "generalized Hopf (l1 changes sign)")}
seen = set()
for e in BD["events"]:
    m, col, lab = evmark.get(e["type"], ("P", "k", e["type"]))
    ax.plot(e[BD["vary"]] * f_over_E, e[BD["along"]], m, color=col, ms=9, mec="k", mew=0.6, zorder=5,
            label=None if e["type"] in seen else "gp.boundary: " + lab)
    seen.add(e["type"])
print("gp.boundary: %d points, %d codimension-2 points (mesh %d):" % (len(bz), len(BD["events"]), BD["mesh"]))
try:  # the same curve on a coarser mesh: the mesh convergence of kappa_c, omega and the critical mode (not of l1,
    # which both files compute on the same meshes growing with the mode: its evidence is lyapunov_err, below)
    with open(os.path.join(DATA, "bif_boundary_check.json")) as fh:
        BC = json.load(fh)
    kC = np.array([q[BD["along"]] for q in BC["points"]]); nC = np.array([q["mode_index"] for q in BC["points"]])
    wC = np.array([q["omega"] for q in BC["points"]]); bw = np.array([q["omega"] for q in BD["points"]])
    dk = np.abs(kC - bk) / bk
    dw = np.abs(wC - bw) / bw
    print("mesh %d against %d: kappa tau differs by at most %.1e relative (at c = %.3g), omega by %.1e (at c = %.3g); "
          "critical modes %s" % (BC["mesh"], BD["mesh"], dk.max(), bz[np.argmax(dk)] * f_over_E, dw.max(),
                                 bz[np.argmax(dw)] * f_over_E,
                                 "the same" if (nC == bn).all() else "differ at c = %s" % (bz[nC != bn] * f_over_E)))
except FileNotFoundError:
    pass
for e in BD["events"]:
    print("  %-16s c = %.10g (zeta = %.10g), kappa tau = %.10g, modes %d -> %d" % (e["type"], e[BD["vary"]] * f_over_E,
          e[BD["vary"]], e[BD["along"]], e["mode_before"], e["mode_after"]))
ax.axvspan(1, 3.1, color="#deebf7")
ax.axvline(1, color="k", lw=1.5)
marks = {"comes to rest": ("o", "green"), "grows without bound": ("^", "tab:blue"),
         "oscillates": ("s", "tab:red"), "undecided by t_end": ("x", "0.3")}
for o, (m, col) in marks.items():
    s = a["outcome"] == o
    ax.scatter(a["control"][s], a["kappa_tau"][s], marker=m, **({"c": col} if m == "x" else {"facecolors": "none", "edgecolors": col}), s=26, lw=1.1, label="time-stepper: " + o, zorder=3)
import matplotlib.patches as mpatches
hs = [mpatches.Patch(color=cmap(i), label=l) for i, l in enumerate(["stable, real mu_1", "stable, complex mu_1 (damped oscillation)", "unstable, real mu_1", "unstable, complex mu_1 (oscillatory instability)"])]
hs.append(plt.Line2D([], [], color="k", marker=".", label="gp.boundary: stability boundary (labels: critical mode n)"))
h2, l2 = ax.get_legend_handles_labels()
ax.legend(handles=hs + h2, fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
ax.text(1.02, 0.02, "c > 1: no steady\nstate (perennial\ngrowth)", fontsize=7)
ax.set_yscale("log"); ax.set_xlim(0, 1.25); ax.set_ylim(ks.min() / 1.3, ks.max() * 1.3)
ax.set_xlabel(r"$c = \zeta f(\rho_0)/E$"); ax.set_ylabel(r"$\kappa\tau$")
caption(fig, "Stability map of the active steady state: colour, the least-stable Galerkin eigenvalue on a grid (stable or not, "
             "real or complex); black curve, the stability boundary from gp.boundary with the critical mode n and the "
             "codimension-2 points (stars: double Hopf points, where the critical mode changes); open markers, the "
             "time-stepper's verdicts at t = 100 tau.",
        BD["call"] + " (bif_boundary.json, notebooks/make_bif_data.py; = growphase boundary --vary zeta=1.5:3:16 "
        "--along kappa --mesh 64 --json); colours: growphase sweep S1 --vary zeta=0.1:3.9:25 --vary kappa=0.01:100:21:log "
        "--quantity spectrum n=2 (stability_spectrum.csv); markers: fig2a.csv (sweep ... --quantity simulation t=100)", 120)
save(fig, "stability_map.png")
# where the boundaries sit, per kappa
for j, k in enumerate(ks):
    row = cls[j]
    un = c[np.where(row >= 2)[0]]
    osc = c[np.where(row % 2 == 1)[0]]
    print("kappa tau = %-8.3g unstable for c in %s; least-stable complex for c in %s" %
          (k, "[%.3f, %.3f]" % (un.min(), un.max()) if len(un) else "-", "[%.3f, %.3f]" % (osc.min(), osc.max()) if len(osc) else "-"))
'''),
    ("md", """## Along the boundary: the critical mode, the frequency and the first Lyapunov coefficient

The same `gp.boundary` points against c: the mode index n that goes unstable, the frequency omega of
the critical pair and l1 (negative: supercritical, a stable orbit is born). The vertical lines are the
codimension-2 points between grid points, located by bisection. l1 is not computed on the boundary's
mesh but, at each point, on two meshes growing with the critical mode (N1 = max(48, 4n + 8) and
N1 + 16); its error `lyapunov_err` includes their difference, and that is the evidence of its mesh
convergence shown here (the mesh-48 file `bif_boundary_check.json` uses the same l1 meshes, so it
checks kappa_c, omega and n only)."""),
    ("code", r'''
bw = np.array([q["omega"] for q in BD["points"]])
# l1's own convergence evidence: gp.boundary computes l1 on two meshes growing with the critical mode n
# (lyapunov_meshes: N1 = max(48, 4n + 8) and N1 + 16) and states lyapunov_err = max(finite-difference
# estimate, the two meshes' difference). Mesh-converged: lyapunov_err <= 1e-3 |l1|; open circle otherwise,
# and where l1 is missing or its meshes failed (lyapunov_meshes null: then the error is >= |l1|).
bE = np.array([np.nan if q["lyapunov"] is None else q["lyapunov_err"] for q in BD["points"]])
bM = [q.get("lyapunov_meshes") for q in BD["points"]]
conv = np.array([m is not None and np.isfinite(l) and e <= 1e-3 * abs(l) for l, e, m in zip(bl, bE, bM)])
for q, l, e, m, ok in zip(BD["points"], bl, bE, bM, conv):
    if q["lyapunov"] is None:
        print("c = %.4f n = %2d: l1 not computed (%s)" % (q[BD["vary"]] * f_over_E, q["mode_index"], q["criticality"]))
        continue
    lN = q.get("lyapunov_on_mesh")  # absent in files written before the growing meshes
    print("c = %.4f n = %2d: l1 = %.6f +- %.1e (%.1e relative; meshes %s; on mesh %d: %s)%s" %
          (q[BD["vary"]] * f_over_E, q["mode_index"], l, e, e / abs(l), m, BD["mesh"], "-" if lN is None else "%.6f" % lN,
           "" if ok else "  not converged to 1e-3"))
print("%d of %d points mesh-converged in l1 (lyapunov_err <= 1e-3 |l1|); largest lyapunov_err/|l1| = %.1e" %
      (conv.sum(), len(conv), np.nanmax(bE / np.abs(bl))))
mpairs = sorted(set(tuple(m) for m in bM if m is not None))
mtxt = "%d/%d to %d/%d" % (mpairs[0] + mpairs[-1]) if len(mpairs) > 1 else "%d/%d" % mpairs[0] if mpairs else "none"
fig, axs = plt.subplots(1, 3, figsize=(11, 3.2), sharex=True)
axs[0].plot(bz * f_over_E, bn, "ko", ms=3)
axs[0].set_ylabel("critical mode n")
axs[1].plot(bz * f_over_E, bw, "o-", color="tab:blue", ms=3, lw=1); axs[1].set_ylabel(r"$\omega\ [1/\tau]$")
axs[2].plot(bz * f_over_E, bl, "-", color="tab:red", lw=1)
axs[2].plot(bz[conv] * f_over_E, bl[conv], "o", color="tab:red", ms=3, label="mesh-converged: lyapunov_err <= 1e-3 |l1|")
axs[2].plot(bz[~conv] * f_over_E, bl[~conv], "o", mfc="none", color="tab:red", ms=4, label="not mesh-converged: lyapunov_err > 1e-3 |l1|")
axs[2].set_ylabel(r"$l_1$"); legend_below(axs[2], 1)
axs[2].axhline(0, color="0.7", lw=0.6)
for ax in axs:
    ax.set_xlabel(r"$c = \zeta f(\rho_0)/E$")
    for e in BD["events"]:
        ax.axvline(e[BD["vary"]] * f_over_E, color=evmark.get(e["type"], ("", "k"))[1], lw=0.6, ls="--")
fig.subplots_adjust(wspace=0.35)
crit = sorted(set(q["criticality"] for q in BD["points"]))
caption(fig, "Along the stability boundary: the critical mode n (left), the frequency omega of the critical pair (middle) and "
             "the first Lyapunov coefficient l1 (right) against c; dashed lines: the codimension-2 points. Criticality on the "
             "curve: %s. l1 is computed on two meshes growing with the critical mode, N1 = max(48, 4n + 8) and N1 + 16 "
             "(here %s); open circles: its stated error (the larger of the finite-difference estimate and the two "
             "meshes' difference) exceeds 1e-3 |l1| (the sign holds, the value is not converged to 1e-3)." %
             (", ".join(crit), mtxt), BD["call"] + " (bif_boundary.json; lyapunov, lyapunov_err, lyapunov_meshes)", 130)
save(fig, "stability_boundary_along.png")
'''),
]


def main():
    for name, cells in [("paper_figures.ipynb", PAPER), ("movies.ipynb", MOVIES), ("work_precision.ipynb", WP),
                        ("stability_map.ipynb", STAB), ("eigenfunctions.ipynb", EIGEN), ("bifurcation.ipynb", BIF)]:
        nbf.write(nb(cells), os.path.join(HERE, name))
        print("wrote", name)


if __name__ == "__main__":
    main()
