#!/usr/bin/python3
"""fenics_peer.py - the paper's scheme (Sec. S8) in FEniCS (Debian's python3-dolfin, 2019).

Every reference scene of data/scenes/ (--scene, default imposed-determinate;
its parameters are read from data/scenes/SCENE.ini, defaults as in
include/growphase/gp_params.h / MODEL.md: E = eta = gamma = 1, L0 = 10,
rho0 = 1, rho_hat = 1.5, rho_s = 1, kappa = 1, D = 0.1, rho_bc = rho0).

Mechanics (paper eq. 1, on the current domain), per part alpha:
    sigma = E u_x + eta v_x - zeta f(rho),  sigma_x = gamma v,
    sigma = sigma_b at both ends (imposed model) or 0 (active model),
    D_t u = v,  xdot = v,  f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2).
Weak form on the current mesh, P1 for u and v (the stress condition is natural):
    int eta v' w' + gamma v w = sigma_b (w(x_r) - w(x_l)) - int E u' w' + int zeta f(rho) w'.
E, eta, gamma are DG0 functions (piecewise constant: two parts for the two-part
scenes, whose interface is a mesh node through every remeshing).  The active
term is integrated by the vertex quadrature rule (dx(scheme="vertex")), so it
is h_e w'_e times the mean of the nodal f(rho_i), as in growphase
(src/stepper/stepper.c).

Density (active scenes): a P1 function rho on the same moving mesh.  The
density equation D_t rho = -rho v_x + kappa rho (1 - rho/rho0) + D rho_xx, on a
mesh moving with the material, is d/dt int rho w = int kappa rho (1 - rho/rho0) w
- int D rho' w' for a test function w carried by the nodes.  With the lumped
mass (--density-mass lumped, the default): int rho w_i -> M_i rho_i, M_i = int w_i
the dual-cell length (the row sums of the P1 mass matrix, assembled as the P1
mass form's action on 1), i.e. growphase's nodal cell content c_i = rho_i M_i,
and the turnover under the same vertex rule, one step is
    b_i = M_i (rho_i + dt kappa rho_i (1 - rho_i/rho0))   on the old mesh,
    (M + dt K) rho_new = b                                on the new mesh,
K the assembled P1 stiffness D int rho' w', with rho = rho_bc (rho0) at the end
nodes by a DirichletBC when D > 0: explicit turnover, backward-Euler
diffusion, the same discrete scheme as `growphase simulate` (the dilution by
the motion is exact: M_i follows the nodes).  (The vertex quadrature rule
would give the same diagonal mass as a form, but FFC 2019's uflacs cannot
compile a vertex-rule integral with an undifferentiated test function.)
--density-mass consistent uses FEniCS's natural forms instead (consistent mass
int rho w dx, turnover and f(rho) at the Gauss points): a different, equally
accurate (O(dx^2)) discretisation whose L(T) differs from growphase's by O(dx^2)
(S1: 1.7e-5 at dx = 0.05, 4.2e-6 at dx = 0.025; S2: 9.4e-3 and 2.5e-3; t = 20).

Scheme of Sec. S8: first-order Lagrange elements on a mesh whose nodes are
material points; in each step the mesh is held fixed, v is solved on the
current configuration, then u, rho and the nodes are advanced (forward Euler,
dt/tau = 1e-2 with tau the smaller eta/E of the parts); dx/ell <= 5e-2 always
(ell the smaller sqrt(eta/gamma)): the initial mesh of each part has elements
of dx/1.5, and each part is remeshed uniformly (again at dx/1.5; ends and
interface kept) once an element exceeds dx, u and rho transferred to the new
mesh by P1 interpolation (the paper says "by projection"; growphase, and this
peer, interpolate: X and rho linearly in the current position).  Without
Dirichlet ends (D = 0 or rho_bc = neumann) the transferred rho is scaled to keep
the total cell number, as growphase does.  This is the same discrete scheme as
`growphase simulate SCENE` (paper scheme), so L(T) must agree with it to rounding.

Prints L(T), the steps, the wall time of the time loop alone, steps/s and the loop's CPU time (its thread's);
writes the trajectory (t, L [, L_l, L_r for two parts], every --every) as CSV
with a header row.

Committed trajectories (data/figures/fenics_<scene>.csv, '-' as '_'; each
final L equals `growphase simulate` at the same t_end to <= 1.5e-12; all pass
`growphase validate SCENE --trajectory FILE` except S3, whose paper-scheme
trajectory, growphase's own included, is 3.3e-3 from the accurate one at t ~ 400,
beyond validate's 2e-3, and S2, whose validate did not finish in 500 s):
  --scene S1 --t-end 400 --every 0.5      (past its t_end 200: the approach-rate
                                           claim needs the exponential tail)
  --scene S2 --t-end 100 --every 0.5,  --scene S3 --t-end 400 --every 0.5,
  --scene imposed-threshold --t-end 200 --every 0.5,
  --scene imposed-indeterminate --t-end 100 --every 0.5,
  --scene two-part-* --t-end 20 --every 0.1  (their t_end 400 would take ~4 min each);
fenics_imposed_determinate{,_t20}.csv are older runs of the same scheme.

usage: fenics_peer.py [--scene NAME] [name=value ...] [--out FILE.csv] [--t-end 20] [--dt DT] [--dx DX]
                      [--every 0.1] [--density-mass lumped|consistent] [--list]
"""
import argparse
import configparser
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "data", "scenes")

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--scene", default="imposed-determinate", help="a scene of data/scenes (NAME.ini)")
p.add_argument("--list", action="store_true", help="list the scenes and exit")
p.add_argument("assign", nargs="*", metavar="name=value",
               help="override a [params] value of the scene (as growphase simulate SCENE name=value), "
                    "e.g. rho_bc=neumann, D=0, kappa=0.5; E, eta, gamma, L0 only for one-part scenes")
p.add_argument("--out", default=None, help="trajectory CSV (t, L [, L_l, L_r])")
p.add_argument("--t-end", type=float, default=20.0)
p.add_argument("--dt", type=float, default=None, help="time step (default 1e-2 tau_min)")
p.add_argument("--dx", type=float, default=None, help="largest element length allowed (default 5e-2 ell_min)")
p.add_argument("--every", type=float, default=0.1, help="output interval")
p.add_argument("--density-mass", choices=("lumped", "consistent"), default="lumped",
               help="lumped (default): growphase's scheme, lumped mass and the vertex rule; "
                    "consistent: FEniCS's natural forms (consistent mass, Gauss points)")
a = p.parse_args()

if a.list:
    for f in sorted(os.listdir(SCENES)):
        if f.endswith(".ini"):
            print(f[:-4])
    sys.exit(0)

# ---- parameters ---------------------------------------------------------------
DEFAULTS = dict(E=1.0, eta=1.0, gamma=1.0, L0=10.0, rho0=1.0, rho_hat=1.5, rho_s=1.0, kappa=1.0, D=0.1,
                rho_bc="rho0")


def load_scene(name, assign=()):
    path = os.path.join(SCENES, name + ".ini")
    if not os.path.exists(path):
        sys.exit("fenics_peer: no scene %s (%s); scenes: %s" % (name, path, ", ".join(
            sorted(f[:-4] for f in os.listdir(SCENES) if f.endswith(".ini")))))
    cp = configparser.ConfigParser(inline_comment_prefixes=(";", "#"))
    cp.optionxform = str  # parameter names are case-sensitive (E, L0)
    cp.read(path)
    prm = dict(DEFAULTS)
    given = list(cp["params"].items())
    for kv in assign:
        if "=" not in kv:
            sys.exit("fenics_peer: %s: not name=value" % kv)
        given.append(tuple(kv.split("=", 1)))
    for k, v in given:
        if k not in DEFAULTS and k not in ("sigma_b", "zeta"):
            sys.exit("fenics_peer: unknown parameter %s (known: %s)" % (k, ", ".join(list(DEFAULTS) + ["sigma_b",
                                                                                                      "zeta"])))
        prm[k] = v if k == "rho_bc" else float(v)
    if ("sigma_b" in prm) == ("zeta" in prm):
        sys.exit("fenics_peer: scene %s must give exactly one of sigma_b and zeta" % name)
    parts = []
    if cp.has_section("left") or cp.has_section("right"):
        if any(kv.split("=")[0] in ("E", "eta", "gamma", "L0") for kv in assign):
            sys.exit("fenics_peer: %s is a two-part scene: its E, eta, gamma, L0 are per part" % name)
        for sec in ("left", "right"):
            q = cp[sec] if cp.has_section(sec) else {}
            parts.append(dict(E=float(q.get("E", prm["E"])), eta=float(q.get("eta", prm["eta"])),
                              gamma=float(q.get("gamma", prm["gamma"])),
                              L0=float(q.get("L0", 0.5 * prm["L0"]))))
    else:
        parts.append(dict(E=prm["E"], eta=prm["eta"], gamma=prm["gamma"], L0=prm["L0"]))
    return prm, parts


prm, parts = load_scene(a.scene, a.assign)
ACTIVE = "zeta" in prm
sigma_b = 0.0 if ACTIVE else prm["sigma_b"]
zeta = prm.get("zeta", 0.0)
rho0, rho_hat, rho_s, kappa, Dif = prm["rho0"], prm["rho_hat"], prm["rho_s"], prm["kappa"], prm["D"]
rho_bc_name = prm["rho_bc"]
if rho_bc_name not in ("rho0", "zero", "neumann"):
    sys.exit("fenics_peer: rho_bc = %s: one of rho0, zero, neumann" % rho_bc_name)
DIRICHLET = ACTIVE and Dif > 0 and rho_bc_name != "neumann"
rho_bc = 0.0 if rho_bc_name == "zero" else rho0
L0 = sum(q["L0"] for q in parts)
tau_min = min(q["eta"] / q["E"] for q in parts)
ell_min = min(math.sqrt(q["eta"] / q["gamma"]) for q in parts)
dt = a.dt if a.dt is not None else 1e-2 * tau_min
dxmax = a.dx if a.dx is not None else 5e-2 * ell_min
LUMPED = a.density_mass == "lumped"

import dolfin as df  # noqa: E402  (after argument parsing: --list and --help need no dolfin)

BUILD = 1.5  # elements are built at dx/BUILD, as in growphase
df.set_log_level(df.LogLevel.WARNING)
df.parameters["form_compiler"]["optimize"] = True
df.parameters["form_compiler"]["cpp_optimize"] = True
# vertex quadrature: integrands at the nodes, weights h/2 (the active stress, the cell count)
dxv = df.dx(scheme="vertex", degree=1)


def elements_for(length):
    return max(2, int(math.ceil(length * BUILD / dxmax - 1e-9)))


def uniform(x0, x1, ne):
    """Nodes of a uniform mesh of [x0, x1], as growphase writes them (ends exact)."""
    return [x1 if k == ne else x0 + (x1 - x0) * (k / ne) for k in range(ne + 1)]


def f_reg(r):
    return r * (rho_hat - r) / (r * r + rho_s * rho_s)


class Problem:
    """Mesh (nodes at xs, parts split at node nel_l), P1 space, u [, rho] and the forms."""

    def __init__(self, xs, nel_l, u_old=None, rho_old=None):
        ne = len(xs) - 1
        self.mesh = df.IntervalMesh(ne, 0.0, 1.0)  # vertex i, cell k = (k, k+1)
        self.mesh.coordinates()[:, 0] = xs
        self.nel_l = nel_l
        V = df.FunctionSpace(self.mesh, "P", 1)
        self.V = V
        self.v2d = df.vertex_to_dof_map(V)
        self.dof_l = int(self.v2d[0])
        self.dof_r = int(self.v2d[ne])
        # material parameters per cell (DG0)
        V0 = df.FunctionSpace(self.mesh, "DG", 0)
        cell_part = [0 if k < nel_l else 1 for k in range(ne)]
        c2d = [int(V0.dofmap().cell_dofs(k)[0]) for k in range(ne)]
        coef = {}
        for name in ("E", "eta", "gamma"):
            fn = df.Function(V0)
            vals = fn.vector().get_local()
            for k in range(ne):
                vals[c2d[k]] = parts[cell_part[k]][name]
            fn.vector().set_local(vals)
            fn.vector().apply("insert")
            coef[name] = fn
        E, eta, gamma = coef["E"], coef["eta"], coef["gamma"]
        if u_old is not None or rho_old is not None:
            # the old mesh moved, so its search tree is rebuilt before interpolating on it
            m_old = (u_old if u_old is not None else rho_old).function_space().mesh()
            m_old.bounding_box_tree().build(m_old)
        self.u = df.Function(V)
        if u_old is not None:
            # transfer u onto the new mesh (P1 interpolation in the current position)
            u_old.set_allow_extrapolation(True)
            self.u.interpolate(u_old)
        v, w = df.TrialFunction(V), df.TestFunction(V)
        self.v = df.Function(V)
        # forms compiled once per mesh (assemble would otherwise re-process the UFL each call)
        self.a = df.Form((eta * v.dx(0) * w.dx(0) + gamma * v * w) * df.dx)
        Lf = -E * self.u.dx(0) * w.dx(0) * df.dx
        if ACTIVE:
            self.rho = df.Function(V)
            if rho_old is not None:
                rho_old.set_allow_extrapolation(True)
                self.rho.interpolate(rho_old)
            else:
                self.rho.vector()[:] = rho0
            self.bc = df.DirichletBC(V, df.Constant(rho_bc), "on_boundary") if DIRICHLET else None
            if self.bc is not None:
                self.bc.apply(self.rho.vector())  # ends at rho_bc exactly
            r = self.rho
            rt = df.TrialFunction(V)
            if LUMPED:
                # active stress by the vertex rule: h_e w'_e mean(f(rho_i)), as growphase
                Lf = Lf + zeta * f_reg(r) * w.dx(0) * dxv
                # lumped mass: the row sums of the P1 mass matrix, M_i = int w_i dx, the
                # dual-cell lengths (exact).  The vertex rule would give the same diagonal
                # matrix, but FFC 2019's uflacs fails to compile vertex-rule integrals with
                # an undifferentiated test function (a missing table, "FE0_C0_Q2 was not
                # declared"), so the mass is assembled as the action of the P1 mass form on 1
                # and the turnover, a nodal evaluation under the vertex rule, is M_i g(rho_i).
                self.mass_form = df.Form(w * df.dx)
                # (D = 0: no stiffness, rho_new = b/M_new)
                self.a_rho = df.Form(dt * Dif * rt.dx(0) * w.dx(0) * df.dx) if Dif > 0 else None
                self.M = df.PETScVector()
                self.diag = df.Function(V).vector().copy()
            else:
                # FEniCS's natural forms: consistent mass, turnover and f(rho) at the Gauss points
                Lf = Lf + zeta * f_reg(r) * w.dx(0) * df.dx
                a_rho = rt * w * df.dx
                if Dif > 0:
                    a_rho = a_rho + dt * Dif * rt.dx(0) * w.dx(0) * df.dx
                self.a_rho = df.Form(a_rho)
                self.L_rho = df.Form((r + dt * kappa * r * (1.0 - r / rho0)) * w * df.dx)
            self.cells_form = df.Form(r * dxv if LUMPED else r * df.dx)
            self.A_rho = df.PETScMatrix()
            self.b_rho = df.Function(V).vector().copy()
            self.solver_rho = df.LUSolver("petsc")
        self.L = df.Form(Lf)
        self.A = df.PETScMatrix()
        self.b = df.PETScVector()
        self.solver = df.LUSolver("petsc")  # the fastest of default, umfpack, petsc, mumps, superlu here

    def solve_velocity(self):
        df.assemble(self.a, tensor=self.A)
        df.assemble(self.L, tensor=self.b)
        if sigma_b != 0.0:
            # boundary term sigma_b (w(x_r) - w(x_l)), added as a point load
            bb = self.b.get_local()
            bb[self.dof_r] += sigma_b
            bb[self.dof_l] -= sigma_b
            self.b.set_local(bb)
            self.b.apply("insert")
        self.solver.solve(self.A, self.v.vector(), self.b)

    def coords(self):
        return self.mesh.coordinates()[:, 0]

    def length(self):
        c = self.coords()
        return float(c[-1] - c[0])

    def part_lengths(self):
        c = self.coords()
        return float(c[self.nel_l] - c[0]), float(c[-1] - c[self.nel_l])

    def step(self, dt):
        """Forward Euler: u and the material nodes move with v (velocity already solved);
        rho: explicit turnover on the old mesh, backward-Euler diffusion on the new one."""
        if ACTIVE:  # the right side on the old mesh, with the old rho
            if LUMPED:
                df.assemble(self.mass_form, tensor=self.M)
                rv = self.rho.vector().get_local()
                self.b_rho.set_local(self.M.get_local() * (rv + dt * kappa * rv * (1.0 - rv / rho0)))
                self.b_rho.apply("insert")
            else:
                df.assemble(self.L_rho, tensor=self.b_rho)
        vv = self.v.vector().get_local()
        uv = self.u.vector().get_local()
        uv += dt * vv
        self.u.vector().set_local(uv)
        self.u.vector().apply("insert")
        c = self.mesh.coordinates()
        c[:, 0] += dt * vv[self.v2d]  # vertex i carries dof v2d[i]
        if ACTIVE and self.a_rho is None:  # lumped, D = 0: M_new rho = b
            df.assemble(self.mass_form, tensor=self.M)
            self.rho.vector().set_local(self.b_rho.get_local() / self.M.get_local())
            self.rho.vector().apply("insert")
        elif ACTIVE:  # (M + dt K) rho = b on the new mesh
            df.assemble(self.a_rho, tensor=self.A_rho)
            if LUMPED:
                df.assemble(self.mass_form, tensor=self.M)
                self.A_rho.get_diagonal(self.diag)
                self.diag.axpy(1.0, self.M)
                self.A_rho.set_diagonal(self.diag)
            if self.bc is not None:
                self.bc.apply(self.A_rho, self.b_rho)
            self.solver_rho.solve(self.A_rho, self.rho.vector(), self.b_rho)

    def max_element(self):
        c = self.coords()
        return float((c[1:] - c[:-1]).max())

    def cells(self):
        return df.assemble(self.cells_form)

    def remesh(self):
        c = self.coords()
        if len(parts) == 2:
            xs = uniform(c[0], c[self.nel_l], elements_for(c[self.nel_l] - c[0]))
            nel_l = len(xs) - 1
            xs += uniform(c[self.nel_l], c[-1], elements_for(c[-1] - c[self.nel_l]))[1:]
        else:
            xs = uniform(c[0], c[-1], elements_for(c[-1] - c[0]))
            nel_l = len(xs) - 1
        new = Problem(xs, nel_l, self.u, self.rho if ACTIVE else None)
        if ACTIVE and not DIRICHLET:
            # no Dirichlet ends: the cell number is conserved, so keep it exactly (as growphase)
            before, after = self.cells(), new.cells()
            if after > 0:
                new.rho.vector()[:] *= before / after
        return new


def initial_problem():
    xl = -0.5 * L0
    xs = uniform(xl, xl + parts[0]["L0"], elements_for(parts[0]["L0"]))
    nel_l = len(xs) - 1
    if len(parts) == 2:
        xs += uniform(xl + parts[0]["L0"], 0.5 * L0, elements_for(parts[1]["L0"]))[1:]
    return Problem(xs, nel_l)


def row(t, prob):
    if len(parts) == 2:
        return (t, prob.length()) + prob.part_lengths()
    return (t, prob.length())


prob = initial_problem()
nsteps = max(1, int(math.ceil(a.t_end / dt - 1e-9)))  # as growphase: the first step count reaching t_end
out_every = max(1, int(round(a.every / dt)))
rows = [row(0.0, prob)]
remeshes = 0
t0 = time.perf_counter()
c0 = time.thread_time()  # this thread's CPU: not the idle BLAS/MPI threads a dolfin process may hold
prob.solve_velocity()
for k in range(1, nsteps + 1):
    prob.step(dt)
    if prob.max_element() > dxmax:
        prob = prob.remesh()
        remeshes += 1
    prob.solve_velocity()
    if k % out_every == 0 or k == nsteps:
        rows.append(row(k * dt, prob))
seconds = time.perf_counter() - t0
cpu_seconds = time.thread_time() - c0

L_end = rows[-1][1]
if a.scene == "imposed-determinate":
    what = "imposed-determinate (sigma_b = %g)" % sigma_b
elif ACTIVE:
    what = "%s (active: zeta = %g, kappa = %g, D = %g, rho_bc = %s, %s density mass)" % (
        a.scene, zeta, kappa, Dif, rho_bc_name, a.density_mass)
else:
    what = "%s (imposed: sigma_b = %g%s)" % (a.scene, sigma_b, ", two parts" if len(parts) == 2 else "")
print("fenics_peer: dolfin %s, %s, dt = %g, dx <= %g, %d nodes at the end"
      % (df.__version__, what, dt, dxmax, prob.mesh.num_vertices()))
print("L(%g) = %.17g" % (a.t_end, L_end))
if len(parts) == 2:
    print("L_l(%g) = %.17g, L_r(%g) = %.17g" % (a.t_end, rows[-1][2], a.t_end, rows[-1][3]))
if ACTIVE:
    rv = prob.rho.vector().get_local()
    print("rho in [%.10g, %.10g], cells = %.13g" % (rv.min(), rv.max(), prob.cells()))
print("steps = %d, remeshes = %d" % (nsteps, remeshes))
print("time loop = %.4f s, steps/s = %.1f, its CPU = %.4f s" % (seconds, nsteps / seconds, cpu_seconds))
if a.out:
    with open(a.out, "w") as f:
        f.write("t,L,L_l,L_r\n" if len(parts) == 2 else "t,L\n")
        for r in rows:
            f.write("%.10g" % r[0] + "".join(",%.15g" % y for y in r[1:]) + "\n")
sys.exit(0)
