#!/usr/bin/python3
"""fenics_peer.py - the paper's scheme (Sec. S8) in FEniCS (Debian's python3-dolfin, 2019).

Scene imposed-determinate: E = eta = gamma = 1, L0 = 10, sigma_b = 0.5, so
tau = ell = 1.  Imposed-stress model on the current domain (paper eq. 1):
    sigma = E u_x + eta v_x,  sigma_x = gamma v,  sigma = sigma_b at both ends,
    D_t u = v,  xdot = v.
Weak form on the current mesh, P1 for u and v (the stress condition is natural):
    int eta v' w' + gamma v w = sigma_b (w(x_r) - w(x_l)) - int E u' w'.
Scheme of Sec. S8: first-order Lagrange elements on a mesh whose nodes are
material points; in each step the mesh is held fixed, v is solved on the
current configuration, then u and the nodes move by forward Euler,
dt/tau = 1e-2; dx/ell <= 5e-2 always: the initial mesh has elements of
dx/1.5, and the domain is remeshed uniformly (again at dx/1.5) once an
element exceeds dx, u transferred to the new mesh by interpolation (for P1 on
nested 1-D meshes, the same as growphase's transfer).  This is the same
discrete scheme as `growphase simulate --scheme paper`, so L(20) must agree
with it to rounding.

Prints L(20), the steps, the wall time of the time loop alone and steps/s;
writes the trajectory (t, L, every --every) as CSV with a header row.

usage: fenics_peer.py [--out FILE.csv] [--t-end 20] [--dt 0.01] [--dx 0.05] [--every 0.1]
"""
import argparse
import math
import sys
import time

import dolfin as df

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--out", default=None, help="trajectory CSV (t, L)")
p.add_argument("--t-end", type=float, default=20.0)
p.add_argument("--dt", type=float, default=1e-2)
p.add_argument("--dx", type=float, default=5e-2, help="largest element length allowed")
p.add_argument("--every", type=float, default=0.1, help="output interval")
a = p.parse_args()

E, eta, gamma, L0, sigma_b = 1.0, 1.0, 1.0, 10.0, 0.5
BUILD = 1.5  # elements are built at dx/BUILD, as in growphase
df.set_log_level(df.LogLevel.WARNING)
df.parameters["form_compiler"]["optimize"] = True
df.parameters["form_compiler"]["cpp_optimize"] = True


def elements_for(length):
    return max(2, int(math.ceil(length * BUILD / a.dx - 1e-9)))


class Problem:
    """Mesh, P1 space, u and the velocity problem on the current configuration."""

    def __init__(self, xl, xr, u_old=None):
        self.mesh = df.IntervalMesh(elements_for(xr - xl), xl, xr)
        V = df.FunctionSpace(self.mesh, "P", 1)
        self.V = V
        self.u = df.Function(V)
        if u_old is not None:
            # transfer u onto the new mesh (P1 interpolation in the current position);
            # the old mesh moved, so its search tree is rebuilt first
            u_old.function_space().mesh().bounding_box_tree().build(u_old.function_space().mesh())
            u_old.set_allow_extrapolation(True)
            self.u.interpolate(u_old)
        v, w = df.TrialFunction(V), df.TestFunction(V)
        self.v = df.Function(V)
        # forms compiled once per mesh (assemble would otherwise re-process the UFL each call)
        self.a = df.Form((eta * v.dx(0) * w.dx(0) + gamma * v * w) * df.dx)
        self.L = df.Form(-E * self.u.dx(0) * w.dx(0) * df.dx)
        # boundary term sigma_b (w(x_r) - w(x_l)), added as a point load
        self.v2d = df.vertex_to_dof_map(V)
        self.d2v = df.dof_to_vertex_map(V)
        coords = self.mesh.coordinates()[:, 0]
        self.dof_l = int(self.v2d[int(coords.argmin())])
        self.dof_r = int(self.v2d[int(coords.argmax())])
        self.A = df.PETScMatrix()
        self.b = df.PETScVector()
        self.solver = df.LUSolver("petsc")  # the fastest of default, umfpack, petsc, mumps, superlu here

    def solve_velocity(self):
        df.assemble(self.a, tensor=self.A)
        df.assemble(self.L, tensor=self.b)
        bb = self.b.get_local()
        bb[self.dof_r] += sigma_b
        bb[self.dof_l] -= sigma_b
        self.b.set_local(bb)
        self.b.apply("insert")
        self.solver.solve(self.A, self.v.vector(), self.b)

    def length(self):
        c = self.mesh.coordinates()[:, 0]
        return float(c.max() - c.min())

    def step(self, dt):
        """Forward Euler: u and the material nodes move with v (velocity already solved)."""
        vv = self.v.vector().get_local()
        uv = self.u.vector().get_local()
        uv += dt * vv
        self.u.vector().set_local(uv)
        self.u.vector().apply("insert")
        c = self.mesh.coordinates()
        c[:, 0] += dt * vv[self.v2d]  # vertex i carries dof v2d[i]

    def max_element(self):
        c = self.mesh.coordinates()[:, 0]
        cells = self.mesh.cells()
        return float((c[cells[:, 1]] - c[cells[:, 0]]).max())


prob = Problem(-0.5 * L0, 0.5 * L0)
nsteps = int(round(a.t_end / a.dt))
out_every = max(1, int(round(a.every / a.dt)))
rows = [(0.0, prob.length())]
remeshes = 0
t0 = time.perf_counter()
prob.solve_velocity()
for k in range(1, nsteps + 1):
    prob.step(a.dt)
    if prob.max_element() > a.dx:
        c = prob.mesh.coordinates()[:, 0]
        prob = Problem(float(c.min()), float(c.max()), prob.u)
        remeshes += 1
    prob.solve_velocity()
    if k % out_every == 0 or k == nsteps:
        rows.append((k * a.dt, prob.length()))
seconds = time.perf_counter() - t0

L_end = rows[-1][1]
print("fenics_peer: dolfin %s, imposed-determinate (sigma_b = %g), dt = %g, dx <= %g, %d nodes at the end"
      % (df.__version__, sigma_b, a.dt, a.dx, prob.mesh.num_vertices()))
print("L(%g) = %.13g" % (a.t_end, L_end))
print("steps = %d, remeshes = %d" % (nsteps, remeshes))
print("time loop = %.4f s, steps/s = %.1f" % (seconds, nsteps / seconds))
if a.out:
    with open(a.out, "w") as f:
        f.write("t,L\n")
        for t, L in rows:
            f.write("%.10g,%.15g\n" % (t, L))
sys.exit(0)
