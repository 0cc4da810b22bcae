#!/usr/bin/python3
"""Independent reference for the Brusselator's first Lyapunov coefficient.

x' = A - (B+1) x + x^2 y, y' = B x - x^2 y; Hopf at B = 1 + A^2, omega = A.
Route (independent of Kuznetsov's n-dimensional formula used by growphase):
the planar formula of Guckenheimer & Holmes (1983), eq. (3.4.11), in the
coordinates (u, v) where the linear part is the rotation [[0, -w], [w, 0]]:
  16 a = f_uuu + f_uvv + g_uuv + g_vvv
         + (1/w) [f_uv (f_uu + f_vv) - g_uv (g_uu + g_vv) - f_uu g_uu + f_vv g_vv],
with y - y* = T (u, v), T = [Re q, -Im q], J q = i w q.  In (u, v) the eigenvector
(1, -i)/sqrt(2) has unit norm and maps to q/sqrt(2); Kuznetsov's l1 with <q, q> = 1
in the original coordinates is then l1 = 2 a / (w c^2), c^2 = |q|^2/2 (a normal form
z' = i w z + c1 z|z|^2 rescales c1 by 1/c^2 when q is rescaled by 1/c).
Check: for the Hopf normal form T = I and l1 = 2a/w.
Prints l1 as an exact expression in A and its value at A = 1, 2.
"""
import sympy as sp

A = sp.symbols('A', positive=True)
u, v = sp.symbols('u v', real=True)
B = 1 + A**2
w = A
J = sp.Matrix([[B - 1, A**2], [-B, -A**2]])
q = sp.Matrix([A**2, -(A**2 - sp.I * A)])
assert sp.simplify(J * q - sp.I * w * q) == sp.zeros(2, 1)
qr = q.applyfunc(sp.re)
qi = q.applyfunc(sp.im)
T = sp.Matrix.hstack(qr, -qi)
X = T * sp.Matrix([u, v])
x, y = A + X[0], B / A + X[1]
F = sp.Matrix([A - (B + 1) * x + x**2 * y, B * x - x**2 * y])
G = sp.simplify(T.inv() * F)
lin = sp.Matrix([-w * v, w * u])
N = sp.simplify(G - lin)
assert sp.simplify(N.subs({u: 0, v: 0})) == sp.zeros(2, 1)
f, g = N[0], N[1]
d = lambda e, *s: sp.diff(e, *s).subs({u: 0, v: 0})
a16 = d(f, u, u, u) + d(f, u, v, v) + d(g, u, u, v) + d(g, v, v, v) + (
    d(f, u, v) * (d(f, u, u) + d(f, v, v)) - d(g, u, v) * (d(g, u, u) + d(g, v, v))
    - d(f, u, u) * d(g, u, u) + d(f, v, v) * d(g, v, v)) / w
a = sp.simplify(a16 / 16)
c2 = sp.simplify((qr.dot(qr) + qi.dot(qi)) / 2)
l1 = sp.simplify(2 * a / (w * c2))
print('a_GH =', a)
print('l1 =', l1)
for Av in (1, 2):
    print('A = %d: l1 = %s' % (Av, sp.N(l1.subs(A, Av), 20)))
