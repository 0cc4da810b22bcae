#!/usr/bin/python3
"""High-precision reference tables for growphase (mpmath, mp.dps = 60).

Run with Debian's interpreter (it has mpmath):  /usr/bin/python3 make_reference.py
It writes one CSV per quantity into the directory that holds this script,
each atomically (NAME.csv.tmp, then os.replace).  It is deterministic: every
table draws its random rows from its own random.Random(12345).

CSV format
----------
* Leading lines starting with '#' are comments (provenance, the quantity, the
  formulas used).
* Then one header row of comma-separated column names: first the inputs, named
  exactly as the model parameters (E, eta, gamma, L0, sigma_b, zeta, rho0,
  rho_hat, rho_s, d, E_l, E_r, ...) or as the quantity's own arguments
  (x, y, L, t, n, rho, lambda, m, ...), then the outputs, named 'out.<name>'.
* Input cells are Python floats written with repr(), so strtod reads back the
  very same double; the integer columns n and d are written without a decimal
  point.  An EMPTY input cell means "parameter not given": the consumer uses
  its default (E=1, eta=1, gamma=1, L0=10, rho0=1, rho_hat=1.5, rho_s=1, d=1;
  E_l, E_r, eta_l, ... default to E, eta, gamma).  All arithmetic uses the
  exact binary value of each double input.
* Numeric output cells hold 30 significant digits as [-]d.ddd...de[+-]N
  (29 digits after the point, strtod-readable).  The true value is written
  even where it is far outside the double range (e.g. 3.2e-217000): the
  consumer must cope with that.  Exact zeros are written 0.000...e+0.
  Other outputs: bare words (regime names), true/false, and null where the
  quantity is undefined.
* The drive stress is s = sigma_b, or s = zeta*f(rho0) with
  f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2); a row gives one of the two.
  Rows close to a threshold (|1 - s/(d E)| < 0.1) that use zeta have the
  default rho0, rho_hat, rho_s, so that s = zeta/4 exactly in binary.
"""

import math
import os
import random
import re
import sys
import time

import mpmath
from mpmath import mp, mpf
from mpmath.libmp import to_str

mp.dps = 60

OUT_DIR = os.path.dirname(os.path.abspath(__file__))
SEED = 12345
LN10 = math.log(10.0)

DEFAULTS = {'E': 1.0, 'eta': 1.0, 'gamma': 1.0, 'L0': 10.0, 'rho0': 1.0,
            'rho_hat': 1.5, 'rho_s': 1.0, 'd': 1}
TWO_PART = ('E_l', 'E_r', 'eta_l', 'eta_r', 'gamma_l', 'gamma_r')
DRIVE_COLS = ['sigma_b', 'zeta', 'rho0', 'rho_hat', 'rho_s']

# ----------------------------------------------------------------------------
# helpers
# ----------------------------------------------------------------------------


def par(row, name):
    """mpf value of an input, or of its default when the cell is empty."""
    v = row.get(name)
    if v is None:
        if name in TWO_PART:
            return par(row, name[:-2])
        v = DEFAULTS[name]
    return mpf(v)


def freg(rho, rho_hat, rho_s):
    return rho * (rho_hat - rho) / (rho * rho + rho_s * rho_s)


def freg_float(rho, rho_hat, rho_s):
    return rho * (rho_hat - rho) / (rho * rho + rho_s * rho_s)


def drive(row):
    """s = sigma_b, or zeta*f(rho0), at the current precision."""
    if row.get('sigma_b') is not None:
        assert row.get('zeta') is None, row
        return mpf(row['sigma_b'])
    return mpf(row['zeta']) * freg(par(row, 'rho0'), par(row, 'rho_hat'),
                                   par(row, 'rho_s'))


def nondefault_rho(row):
    return any(row.get(k) is not None for k in ('rho0', 'rho_hat', 'rho_s'))


def check_drive(row, thresholds):
    """Enforce the rules on drive columns: exactly one of sigma_b, zeta, and
    |1 - s/T| >= 0.1 for every threshold T when the rho parameters are not
    the defaults."""
    assert (row.get('sigma_b') is None) != (row.get('zeta') is None), row
    if row.get('sigma_b') is not None:
        assert not nondefault_rho(row), row
    if row.get('zeta') is not None and nondefault_rho(row):
        s = drive(row)
        for T in thresholds:
            assert abs(1 - s / T) >= mpf('0.1'), (row, s, T)


def ell_of(row, sfx=''):
    return mp.sqrt(par(row, 'eta' + sfx) / par(row, 'gamma' + sfx))


def Z_of(row, sfx=''):
    return mp.sqrt(par(row, 'eta' + sfx) * par(row, 'gamma' + sfx))


def fmt_in(v):
    if v is None:
        return ''
    if isinstance(v, bool):
        raise TypeError(v)
    if isinstance(v, int):
        return str(v)
    assert isinstance(v, float) and math.isfinite(v), v
    if v == 0.0:
        v = 0.0                      # never write -0.0
    return repr(v)


ZERO_OUT = '0.' + '0' * 29 + 'e+0'
NUM_RE = re.compile(r'-?[0-9]\.[0-9]{29}e[+-][0-9]+')


def fmt_out(v):
    if v is None:
        return 'null'
    if v is True:
        return 'true'
    if v is False:
        return 'false'
    if isinstance(v, str):
        assert re.fullmatch(r'[a-z_]+', v), v
        return v
    v = mpf(v)
    assert mp.isfinite(v), v
    if v == 0:
        return ZERO_OUT
    s = to_str(v._mpf_, 30, strip_zeros=False, min_fixed=mpmath.inf,
               max_fixed=-mpmath.inf, show_zero_exponent=True)
    assert NUM_RE.fullmatch(s), s
    return s


HEADER = ('# generated by make_reference.py (growphase, data/reference) with '
          'mpmath at 60 significant digits (mp.dps = 60)')
FORMAT_NOTE = ('# inputs: repr() of doubles, exact binary values used; empty '
               'cell = parameter not given (default). outputs: 30 significant '
               'digits; null = undefined')


def write_csv(name, comments, in_cols, out_cols, rows):
    path = os.path.join(OUT_DIR, name + '.csv')
    tmp = path + '.tmp'
    lines = [HEADER, '# quantity: ' + name, FORMAT_NOTE]
    lines += ['# ' + c for c in comments]
    lines.append(','.join(in_cols + ['out.' + c for c in out_cols]))
    for inp, out in rows:
        extra = set(inp) - set(in_cols)
        assert not extra, (name, extra)
        assert set(out) == set(out_cols), (name, set(out) ^ set(out_cols))
        cells = [fmt_in(inp.get(c)) for c in in_cols]
        cells += [fmt_out(out[c]) for c in out_cols]
        lines.append(','.join(cells))
    with open(tmp, 'w', newline='\n') as fh:
        fh.write('\n'.join(lines) + '\n')
    os.replace(tmp, path)
    return len(rows)


def logu(rng, lo, hi):
    """log-uniform random double in [lo, hi]."""
    return 10.0 ** rng.uniform(math.log10(lo), math.log10(hi))


def jitter(rng, e, half, lo, hi):
    """e + uniform(-half, half), kept inside [lo, hi] (exact ends stay
    exact)."""
    if e <= lo or e >= hi:
        return e
    return min(hi, max(lo, e + rng.uniform(-half, half)))


def decades(lo_exp, hi_exp, step=1):
    return [10.0 ** k for k in range(lo_exp, hi_exp + 1, step)]


# mechanical parameter sets used by the one-part tables ({} = all defaults);
# eta, gamma != 1 in most so that ell, Z are irrational
MECH_FIXED = [
    {},
    {'E': 1.0, 'eta': 2.5, 'gamma': 0.3},
    {'E': 0.7, 'eta': 0.4, 'gamma': 3.3},
    {'E': 2.0, 'eta': 1.7, 'gamma': 1.7},
    {'eta': 2.5, 'gamma': 0.3},
    {'E': 3.0, 'eta': 0.2, 'gamma': 5.0},
]


def mech(i, rng):
    """mechanical parameters for row-group i: fixed sets, then random ones."""
    if i % 3 != 2:
        return dict(MECH_FIXED[(i // 3 * 2 + i % 3) % len(MECH_FIXED)])
    return {'E': logu(rng, 0.3, 3.0), 'eta': logu(rng, 0.2, 5.0),
            'gamma': logu(rng, 0.2, 5.0)}


def floatpar(row, name):
    v = row.get(name)
    return DEFAULTS[name] if v is None else v


def drive_cols(rng, s_target, mode):
    """Input cells that give (very nearly, or exactly) the drive s_target.
    'sigma': sigma_b = s_target; 'zeta': zeta = 4 s_target with the default
    rho parameters (s = s_target exactly); 'zeta_rho': random rho0, rho_hat,
    rho_s (only for rows far from every threshold)."""
    if mode == 'sigma':
        return {'sigma_b': s_target}
    if mode == 'zeta':
        return {'zeta': 4.0 * s_target}
    assert mode == 'zeta_rho'
    while True:
        rho0 = round(rng.uniform(0.3, 3.0), 3)
        rho_hat = round(rng.uniform(0.5, 4.0), 3)
        rho_s = round(rng.uniform(0.2, 2.0), 3)
        fv = freg_float(rho0, rho_hat, rho_s)
        if abs(fv) > 0.05:
            break
    return {'zeta': s_target / fv, 'rho0': rho0, 'rho_hat': rho_hat,
            'rho_s': rho_s}


def pick_mode(k, far):
    """cycle through the drive modes; 'zeta_rho' only when far from threshold"""
    m = ('sigma', 'zeta', 'sigma', 'zeta_rho')[k % 4]
    if m == 'zeta_rho' and not far:
        m = 'sigma'
    return m


# ----------------------------------------------------------------------------
# 1. regime
# ----------------------------------------------------------------------------


def regime_out(row):
    s = drive(row)
    if row.get('E_l') is not None or row.get('E_r') is not None:
        assert row.get('E_l') is not None and row.get('E_r') is not None
        assert row.get('d') is None and row.get('E') is None
        El, Er = par(row, 'E_l'), par(row, 'E_r')
        mn, mx = min(El, Er), max(El, Er)
        check_drive(row, [mn, mx])
        if s < mn:
            reg = 'determinate'
        elif s == mn or s == mx:
            reg = 'threshold'
        elif s < mx:
            reg = 'mixed'
        else:
            reg = 'indeterminate'
        return {'regime': reg, 'control': s / mn, 'threshold': mn}
    dE = par(row, 'd') * par(row, 'E')
    check_drive(row, [dE])
    if s < dE:
        reg = 'determinate'
    elif s == dE:
        reg = 'threshold'
    else:
        reg = 'indeterminate'
    return {'regime': reg, 'control': s / dE, 'threshold': dE}


def gen_regime():
    rng = random.Random(SEED)
    up = lambda x: math.nextafter(x, math.inf)
    dn = lambda x: math.nextafter(x, -math.inf)
    rows = [
        # exact equality (threshold), with explicit and default parameters
        {'sigma_b': 1.0, 'E': 1.0}, {'sigma_b': 1.0}, {'zeta': 4.0},
        {'zeta': 4.0, 'E': 1.0, 'd': 1},
        {'sigma_b': 2.0, 'E': 1.0, 'd': 2}, {'sigma_b': 3.0, 'E': 1.0, 'd': 3},
        {'zeta': 8.0, 'd': 2}, {'zeta': 12.0, 'd': 3},
        {'sigma_b': 0.75, 'E': 0.25, 'd': 3}, {'zeta': 6.0, 'E': 0.5, 'd': 3},
        {'sigma_b': 5.0, 'E': 2.5, 'd': 2}, {'sigma_b': 0.1, 'E': 0.1},
        # one ulp either side of the threshold (d*E exact in binary)
        {'sigma_b': up(1.0), 'E': 1.0}, {'sigma_b': dn(1.0), 'E': 1.0},
        {'sigma_b': up(1.0)}, {'sigma_b': dn(1.0)},
        {'zeta': 4.0 * up(1.0)}, {'zeta': 4.0 * dn(1.0)},
        {'sigma_b': up(2.0), 'E': 1.0, 'd': 2},
        {'sigma_b': dn(2.0), 'E': 1.0, 'd': 2},
        {'sigma_b': up(1.5), 'E': 0.5, 'd': 3},
        {'sigma_b': dn(1.5), 'E': 0.5, 'd': 3},
        # scenes
        {'sigma_b': 0.5}, {'sigma_b': 1.5}, {'zeta': 2.0}, {'zeta': 10.0},
        # zero and compression (always determinate)
        {'sigma_b': 0.0}, {'zeta': 0.0}, {'sigma_b': -0.5}, {'sigma_b': -1e3},
        {'sigma_b': -1e-12, 'E': 1.0}, {'zeta': -3.0}, {'zeta': -3.0, 'd': 2},
        {'zeta': 2.0, 'rho0': 2.0},                        # f(2) = -1/5
        {'zeta': 1.0, 'rho0': 3.0, 'rho_hat': 2.0, 'rho_s': 0.5},
        {'zeta': 5.0, 'rho0': 1.5},                        # f(rho_hat) = 0
        # non-default regulation, far from threshold
        {'zeta': 3.0, 'rho0': 0.8, 'rho_hat': 2.0, 'rho_s': 0.5},
        {'zeta': 3.0, 'rho0': 0.8, 'rho_hat': 2.0, 'rho_s': 0.5, 'd': 3,
         'E': 2.0},
        {'zeta': 1.0, 'rho_hat': 2.0}, {'zeta': 9.0, 'rho_hat': 2.0},
        {'sigma_b': 1e6}, {'sigma_b': 1e-300, 'E': 1e-300},
    ]
    # eps = 1 - s/(dE) log-spaced on both sides of the threshold
    k = 0
    for e in range(-12, 1):
        eps = 10.0 ** e
        for side in (-1.0, 1.0):
            d = 1 + k % 3
            E = round(logu(rng, 0.2, 5.0), 6)
            s = d * E * (1.0 + side * eps)
            mode = ('sigma', 'zeta')[k % 2]
            r = {'E': E, 'd': d}
            r.update(drive_cols(rng, s, mode))
            rows.append(r)
            k += 1
    # random one-part rows
    for k in range(20):
        d = rng.choice([1, 1, 2, 3])
        E = logu(rng, 0.1, 10.0)
        c = rng.uniform(-1.0, 3.0)
        if abs(1 - c) < 0.15:
            c += 0.3
        r = {'E': E, 'd': d}
        r.update(drive_cols(rng, c * d * E, pick_mode(k, True)))
        rows.append(r)
    # two parts
    for El, Er in [(1.0, 1.0), (1.0, 1.25), (1.0, 3.0)]:        # scenes
        rows.append({'sigma_b': 2.0, 'E_l': El, 'E_r': Er})
    for El, Er in [(1.0, 3.0), (3.0, 1.0), (0.5, 2.25), (2.0, 2.0),
                   (1.75, 0.625)]:
        mn, mx = min(El, Er), max(El, Er)
        for s in [0.5 * mn, mn, 0.5 * (mn + mx), mx, 2.0 * mx, -1.0,
                  up(mn), dn(mn), up(mx), dn(mx)]:
            rows.append({'sigma_b': s, 'E_l': El, 'E_r': Er})
        rows.append({'zeta': 4.0 * mn, 'E_l': El, 'E_r': Er})
        rows.append({'zeta': 4.0 * mx, 'E_l': El, 'E_r': Er})
        rows.append({'zeta': 2.0 * (mn + mx), 'E_l': El, 'E_r': Er})
    rows.append({'zeta': 10.0, 'rho0': 0.8, 'rho_hat': 2.0, 'rho_s': 0.5,
                 'E_l': 1.0, 'E_r': 3.0})
    for k in range(10):
        El, Er = rng.uniform(0.5, 3.0), rng.uniform(0.5, 3.0)
        rows.append({'sigma_b': rng.uniform(0.0, 5.0), 'E_l': El, 'E_r': Er})
    table = [(r, regime_out(r)) for r in rows]
    return write_csv(
        'regime',
        ['one part: threshold = d*E, control = s/(d*E); regime determinate '
         'if s < d*E, threshold if s == d*E exactly, indeterminate if s > d*E',
         'two parts (E_l and E_r given, E and d empty): threshold = '
         'min(E_l,E_r), control = s/min; determinate if s < min, threshold '
         'if s == min or s == max, mixed if min < s < max, indeterminate if '
         's > max',
         'equality is exact on the binary inputs (d*E is exact in binary in '
         'every equality and one-ulp row)'],
        ['sigma_b', 'zeta', 'rho0', 'rho_hat', 'rho_s', 'E', 'd', 'E_l', 'E_r'],
        ['regime', 'control', 'threshold'], table)


# ----------------------------------------------------------------------------
# 2. steady states
# ----------------------------------------------------------------------------


def steady_out(row):
    s = drive(row)
    d = par(row, 'd')
    dE = d * par(row, 'E')
    check_drive(row, [dE])
    assert s < dE, row
    strain = s / dE
    ratio = 1 / (1 - strain)
    return {'length_ratio': ratio, 'length': par(row, 'L0') * ratio,
            'strain': strain, 'volume_ratio': ratio ** int(d)}


def gen_steady():
    rng = random.Random(SEED)
    rows = [{'sigma_b': 0.5}, {'zeta': 2.0}, {'sigma_b': 0.5, 'L0': 1.0},
            {'sigma_b': 0.5, 'd': 2}, {'zeta': 2.0, 'd': 3, 'L0': 30.0},
            {'sigma_b': 0.0}, {'zeta': 0.0, 'd': 2},
            {'zeta': 5.0, 'rho0': 1.5, 'd': 3},             # s = 0
            {'zeta': 3.0, 'rho0': 0.8, 'rho_hat': 2.0, 'rho_s': 0.5,
             'E': 2.0, 'd': 3},
            {'zeta': 1.0, 'rho_hat': 2.0, 'E': 2.0}]
    k = 0
    for e in range(-12, 1):
        for d in (1, 2, 3):
            eps = 10.0 ** jitter(rng, e, 0.5, -12, 0)
            E = round(logu(rng, 0.2, 5.0), 6) if k % 4 else None
            Ev = 1.0 if E is None else E
            r = {'E': E, 'd': d if (d != 1 or k % 2) else None,
                 'L0': logu(rng, 1e-6, 1e6) if k % 6 else None}
            r.update(drive_cols(rng, d * Ev * (1.0 - eps),
                                pick_mode(k, eps >= 0.2)))
            rows.append(r)
            k += 1
    # extremes: eps = 1e-12 exactly in construction, L0 at both ends
    for d in (1, 2, 3):
        for L0 in (1e-6, 1e6):
            rows.append({'sigma_b': d * (1.0 - 1e-12), 'E': 1.0, 'd': d,
                         'L0': L0})
    # compression
    for k, c in enumerate([-0.5, -1.0, -10.0, -1e3, -1e6]):
        d = 1 + k % 3
        E = logu(rng, 0.2, 5.0)
        r = {'E': E, 'd': d, 'L0': logu(rng, 1e-6, 1e6)}
        r.update(drive_cols(rng, c * d * E, pick_mode(k, True)))
        rows.append(r)
    # random
    for k in range(20):
        d = rng.choice([1, 2, 3])
        E = logu(rng, 0.1, 10.0)
        c = rng.uniform(-2.0, 0.9)
        r = {'E': E, 'd': d, 'L0': logu(rng, 1e-6, 1e6)}
        r.update(drive_cols(rng, c * d * E, pick_mode(k + 1, c <= 0.8)))
        rows.append(r)
    table = [(r, steady_out(r)) for r in rows]
    return write_csv(
        'steady',
        ['one-part steady state (only rows with s < d*E): strain = s/(d E), '
         'length_ratio = 1/(1 - strain), length = L0*length_ratio, '
         'volume_ratio = length_ratio^d',
         'near-threshold rows: 1 - s/(dE) is computed from the actual doubles '
         '(condition number ~ 1/eps for a double-precision consumer)'],
        DRIVE_COLS + ['E', 'd', 'L0'],
        ['length_ratio', 'length', 'strain', 'volume_ratio'], table)


def steady_two_part_out(row):
    s = drive(row)
    El, Er = par(row, 'E_l'), par(row, 'E_r')
    check_drive(row, [El, Er])
    assert s < min(El, Er), row
    Ll = par(row, 'L_l0') / (1 - s / El)
    Lr = par(row, 'L_r0') / (1 - s / Er)
    return {'length_l': Ll, 'length_r': Lr, 'length': Ll + Lr,
            'length_ratio': (Ll + Lr) / (par(row, 'L_l0') + par(row, 'L_r0'))}


def gen_steady_two_part():
    rng = random.Random(SEED)
    rows = [
        {'sigma_b': 0.5, 'E_l': 1.0, 'E_r': 1.0, 'L_l0': 15.0, 'L_r0': 15.0},
        {'sigma_b': 0.5, 'E_l': 1.0, 'E_r': 3.0, 'L_l0': 15.0, 'L_r0': 15.0},
        {'sigma_b': 0.9, 'E_l': 1.0, 'E_r': 1.25, 'L_l0': 10.0, 'L_r0': 20.0},
        {'zeta': 2.0, 'E_l': 1.0, 'E_r': 3.0, 'L_l0': 15.0, 'L_r0': 15.0},
        {'sigma_b': 0.0, 'E_l': 2.0, 'E_r': 0.7, 'L_l0': 1.0, 'L_r0': 3.0},
        {'zeta': 1.0, 'rho0': 0.8, 'rho_hat': 2.0, 'rho_s': 0.5,
         'E_l': 2.0, 'E_r': 3.0, 'L_l0': 4.0, 'L_r0': 5.0},
    ]
    k = 0
    for e in range(-12, 1):
        for side in range(3):
            eps = 10.0 ** jitter(rng, e, 0.5, -12, 0)
            a, b = rng.uniform(0.5, 3.0), rng.uniform(0.5, 3.0)
            if side == 2:
                b = a                                    # equal moduli
            El, Er = (min(a, b), max(a, b)) if side == 0 else \
                (max(a, b), min(a, b))
            mn = min(El, Er)
            r = {'E_l': El, 'E_r': Er, 'L_l0': logu(rng, 1e-6, 1e6),
                 'L_r0': logu(rng, 1e-6, 1e6)}
            r.update(drive_cols(rng, mn * (1.0 - eps), ('sigma', 'zeta')[k % 2]))
            rows.append(r)
            k += 1
    for k in range(15):
        El, Er = rng.uniform(0.5, 3.0), rng.uniform(0.5, 3.0)
        c = rng.uniform(-3.0, 0.85)
        r = {'E_l': El, 'E_r': Er, 'L_l0': logu(rng, 1e-3, 1e3),
             'L_r0': logu(rng, 1e-3, 1e3)}
        far = abs(1 - c) >= 0.2 and abs(1 - c * min(El, Er) / max(El, Er)) >= 0.2
        r.update(drive_cols(rng, c * min(El, Er), pick_mode(k, far)))
        rows.append(r)
    table = [(r, steady_two_part_out(r)) for r in rows]
    return write_csv(
        'steady_two_part',
        ['two-part steady state (only rows with s < min(E_l,E_r)): '
         'length_l = L_l0/(1 - s/E_l), length_r = L_r0/(1 - s/E_r), '
         'length = length_l + length_r, length_ratio = length/(L_l0 + L_r0)'],
        DRIVE_COLS + ['E_l', 'E_r', 'L_l0', 'L_r0'],
        ['length_l', 'length_r', 'length', 'length_ratio'], table)


# ----------------------------------------------------------------------------
# 3.-6. homogeneous growing phase
# ----------------------------------------------------------------------------


def one_part_rowbase(rng, i, j, s_minus_E_sign, delta):
    """mechanics of group i + a drive with s - E = sign*delta."""
    m = mech(i, rng)
    E = floatpar(m, 'E')
    s = E + s_minus_E_sign * delta
    r = dict(m)
    r.update(drive_cols(rng, s, pick_mode(i + j, delta / E >= 0.2)))
    check_drive(r, [par(r, 'E')])
    return r


def velocity_out(row):
    s, E = drive(row), par(row, 'E')
    ell, Z = ell_of(row), Z_of(row)
    L, x = par(row, 'L'), par(row, 'x')
    return {'v': (s - E) / Z * mp.sech(L / (2 * ell)) * mp.sinh(x / ell)}


def gen_velocity():
    rng = random.Random(SEED)
    rows = []
    LR = [1e-8, 1e-6, 1e-4, 1e-2, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0,
          1e3, 1e4, 1e5, 1e6]
    for i, r in enumerate(LR):
        for side in (1.0, -1.0):
            base = one_part_rowbase(rng, 2 * i + (side < 0), i, side,
                                    logu(rng, 1e-3, 3.0))
            ellf = math.sqrt(floatpar(base, 'eta') / floatpar(base, 'gamma'))
            L = r * ellf
            if side > 0:
                xs = [-L / 2, L / 2, 0.0, rng.uniform(-0.5, 0.5) * L]
                xs += [L / 2 - k * ellf for k in (0.5, 3.0, 50.0, 700.0)
                       if k < r / 2]
            else:
                xs = [L / 2, -L / 2, rng.uniform(-0.5, 0.5) * L]
                xs += [-L / 2 + k * ellf for k in (0.5, 3.0, 50.0)
                       if k < r / 2]
            for x in xs:
                assert -L / 2 <= x <= L / 2
                row = dict(base)
                row.update({'x': x, 'L': L})
                rows.append(row)
    table = [(r, velocity_out(r)) for r in rows]
    return write_csv(
        'velocity',
        ['homogeneous velocity field v = (s - E)/Z sech(L/(2 ell)) '
         'sinh(x/ell), ell = sqrt(eta/gamma), Z = sqrt(eta gamma); '
         'evaluated for s > E and s < E alike',
         'x = +-L/2 rows are exactly the edges (L/2 is exact in binary); '
         'x = 0 gives exactly 0'],
        DRIVE_COLS + ['E', 'eta', 'gamma', 'x', 'L'], ['v'], table)


def growth_rate_out(row):
    s, E = drive(row), par(row, 'E')
    assert s > E
    ell, Z = ell_of(row), Z_of(row)
    L = par(row, 'L')
    w = (s - E) / Z
    return {'dLdt': 2 * w * mp.tanh(L / (2 * ell)), 'dLdt_asymptotic': 2 * w}


def gen_growth_rate():
    rng = random.Random(SEED)
    rows = []
    deltas = [1e-12, 1e-9, 1e-6, 1e-3, 0.1, 1.0, 10.0]
    for i, r in enumerate(decades(-8, 6)):
        for j, delta in enumerate(deltas):
            base = one_part_rowbase(rng, i + j, j, 1.0, delta)
            ellf = math.sqrt(floatpar(base, 'eta') / floatpar(base, 'gamma'))
            base['L'] = (10.0 ** jitter(rng, math.log10(r), 0.3, -8, 6)
                         if j else r) * ellf
            rows.append(base)
    rows.append({'sigma_b': 1.5, 'L': 10.0})              # scene
    rows.append({'zeta': 10.0, 'L': 20.0})               # S2
    table = [(r, growth_rate_out(r)) for r in rows]
    return write_csv(
        'growth_rate',
        ['homogeneous growth rate (s > E only): dLdt = 2 (s - E)/Z '
         'tanh(L/(2 ell)), dLdt_asymptotic = 2 (s - E)/Z'],
        DRIVE_COLS + ['E', 'eta', 'gamma', 'L'],
        ['dLdt', 'dLdt_asymptotic'], table)


def growing_length_out(row):
    s, E = drive(row), par(row, 'E')
    assert s > E
    ell, Z = ell_of(row), Z_of(row)
    L0, t = par(row, 'L0'), par(row, 't')
    w = (s - E) / Z
    L = 2 * ell * mp.asinh(mp.sinh(L0 / (2 * ell)) * mp.exp(w * t / ell))
    return {'L': L}


def gen_growing_length():
    rng = random.Random(SEED)
    rows = []
    L0R = [1e-8, 1e-6, 1e-4, 1e-2, 1.0, 10.0, 100.0, 1e4, 1e6]
    TS = [0.0, 1e-6, 1e-3, 0.1, 1.0, 10.0, 100.0, 1e4, 1e6]
    for i, r in enumerate(L0R):
        for j, t in enumerate(TS):
            delta = 1e-12 if (i + j) % 11 == 0 else logu(rng, 1e-6, 10.0)
            base = one_part_rowbase(rng, i + j, j, 1.0, delta)
            ellf = math.sqrt(floatpar(base, 'eta') / floatpar(base, 'gamma'))
            base['L0'] = r * ellf
            base['t'] = t
            rows.append(base)
    rows.append({'sigma_b': 1.5, 't': 100.0})             # scene, L0 default
    rows.append({'sigma_b': 1.5, 't': 0.0})
    # issue 12: sinh(L0/2 ell) e^{w t/ell} overflows a double where L does not (L ~ 2000, 3000, 2e5)
    rows.append({'sigma_b': 1.5, 'L0': 1000.0, 't': 1000.0})
    rows.append({'sigma_b': 1.5, 'L0': 1e-3, 't': 3000.0})
    rows.append({'sigma_b': 1.5, 'L0': 1000.0, 't': 2e5})
    table = []
    for r in rows:
        out = growing_length_out(r)
        if abs(out['L']) < mpf('1e300'):
            table.append((r, out))
    return write_csv(
        'growing_length',
        ['homogeneous length in the growing phase (s > E, t >= 0): '
         'L = 2 ell asinh( sinh(L0/(2 ell)) exp(w t/ell) ), w = (s - E)/Z; '
         'L = L0 at t = 0'],
        DRIVE_COLS + ['E', 'eta', 'gamma', 'L0', 't'], ['L'], table)


def midpoint_out(row):
    s, E = drive(row), par(row, 'E')
    eta = par(row, 'eta')
    ell = ell_of(row)
    L, L0 = par(row, 'L'), par(row, 'L0')
    u = L0 / (4 * ell)
    if u < 1:
        logsep = -mp.log(mp.tanh(u))
    else:
        # -ln tanh u = 2 atanh(exp(-2u)): no cancellation for large u
        logsep = 2 * mp.atanh(mp.exp(-2 * u))
    return {'strain_rate': (s - E) / eta * mp.sech(L / (2 * ell)),
            'log_separation': logsep, 'separation_factor': mp.coth(u)}


def gen_midpoint():
    rng = random.Random(SEED)
    rows = []
    R = decades(-8, 6)
    for i, r in enumerate(R):
        for j in range(5):
            delta = logu(rng, 1e-6, 10.0)
            base = one_part_rowbase(rng, i + j, j, 1.0, delta)
            ellf = math.sqrt(floatpar(base, 'eta') / floatpar(base, 'gamma'))
            base['L'] = r * ellf
            r0 = r if j == 0 else 10.0 ** jitter(
                rng, math.log10(R[(i + 3 * j) % len(R)]), 0.5, -8, 6)
            base['L0'] = r0 * ellf
            rows.append(base)
    rows.append({'sigma_b': 1.5, 'L': 10.0})             # scene, L0 default
    table = [(r, midpoint_out(r)) for r in rows]
    return write_csv(
        'midpoint',
        ['midpoint of the homogeneous growing tissue: strain_rate = '
         '(s - E)/eta sech(L/(2 ell)); log_separation = -ln tanh(L0/(4 ell)) '
         '(evaluated as 2 atanh(exp(-L0/(2 ell))) for L0/(4 ell) >= 1); '
         'separation_factor = coth(L0/(4 ell))'],
        DRIVE_COLS + ['E', 'eta', 'gamma', 'L', 'L0'],
        ['strain_rate', 'log_separation', 'separation_factor'], table)


# ----------------------------------------------------------------------------
# 7. two-part tissue
# ----------------------------------------------------------------------------


def two_part_solve(row, dps):
    """v_l, v_I, v_r, dLdt from the 4x4 system, solved with mp.lu_solve at
    dps digits (the inputs are exact doubles, so raising the precision
    raises the accuracy of everything)."""
    with mp.workdps(dps):
        s = drive(row)
        El, Er = par(row, 'E_l'), par(row, 'E_r')
        ell_l, ell_r = ell_of(row, '_l'), ell_of(row, '_r')
        Zl, Zr = Z_of(row, '_l'), Z_of(row, '_r')
        a = par(row, 'L_l') / ell_l
        b = par(row, 'L_r') / ell_r
        ca, sa, cb, sb = mp.cosh(a), mp.sinh(a), mp.cosh(b), mp.sinh(b)
        # unknowns A, B (left), V, C (right)
        M = mp.matrix([[0, Zl, 0, 0],                 # sigma(x_l) = s
                       [0, 0, Zr * sb, Zr * cb],      # sigma(x_r) = s
                       [ca, sa, -1, 0],               # v continuous at x_I
                       [Zl * sa, Zl * ca, 0, -Zr]])   # sigma continuous
        rhs = mp.matrix([s - El, s - Er, 0, Er - El])
        A, B, V, C = mp.lu_solve(M, rhs)
        vr = V * cb + C * sb
        return [A, V, vr, vr - A]


def symmetric_zero(row, k):
    """True where output k (0 v_l, 1 v_I, 2 v_r, 3 dLdt) vanishes by symmetry:
    v_I when E_l = E_r and L_l/ell_l = L_r/ell_r; dLdt when in addition to
    a = b the impedances agree and s - E_l = -(s - E_r)."""
    s = drive(row)
    El, Er = par(row, 'E_l'), par(row, 'E_r')
    same_ab = par(row, 'L_l') / ell_of(row, '_l') == \
        par(row, 'L_r') / ell_of(row, '_r')
    if k == 1:
        return same_ab and El == Er
    if k == 3:
        return same_ab and Z_of(row, '_l') == Z_of(row, '_r') and \
            s - El == -(s - Er)
    return False


def two_part_velocities(row):
    """Solve at a precision large enough for the exponentially ill-conditioned
    cosh/sinh basis (cond ~ exp(a+b)) plus room for outputs as small as
    exp(-min(a,b)); confirm by re-solving with 40 more digits.  A result that
    keeps shrinking with precision is an exact zero (only allowed where a
    symmetry makes it vanish, see symmetric_zero)."""
    with mp.workdps(30):
        a = float(par(row, 'L_l') / ell_of(row, '_l'))
        b = float(par(row, 'L_r') / ell_of(row, '_r'))
    P = 90 + int((a + b + min(a, b)) / LN10)
    for _ in range(4):
        r1 = two_part_solve(row, P)
        r2 = two_part_solve(row, P + 40)
        with mp.workdps(P + 40):
            scale = max(abs(x) for x in r2)
            noise1 = mpf(10) ** (-(P - (a + b) / LN10)) * scale
            res, ok = [], True
            for k, (x1, x2) in enumerate(zip(r1, r2)):
                if x2 != 0 and abs(x1 - x2) <= mpf(10) ** -45 * abs(x2):
                    res.append(x2)
                elif (x1 == 0 and x2 == 0) or (
                        abs(x1) < 1e10 * noise1 and abs(x2) < 1e-20 * abs(x1)):
                    assert symmetric_zero(row, k), (row, k, x1, x2)
                    res.append(mpf(0))
                else:
                    ok = False
        if ok:
            return [+x for x in res]        # round to mp.dps
        P *= 2
    raise RuntimeError('two_part: no convergence for %r' % row)


def impedance_ratio(s, El, Er, Zr, phi):
    """z/Z_r for the positive root z of
    (E_r - E_l)/(z + Z_r) = phi w_r - (1 - phi)(s - E_l)/z;
    None if there is no positive root, or two distinct ones."""
    wr = (s - Er) / Zr
    qa = phi * wr
    qb = phi * wr * Zr - (Er - El) - (1 - phi) * (s - El)
    qc = -(1 - phi) * (s - El) * Zr
    if qa == 0:
        if qb == 0:
            return None
        roots = [-qc / qb]
    else:
        disc = qb * qb - 4 * qa * qc
        if disc < 0:
            return None
        sq = mp.sqrt(disc)
        q = -(qb + (sq if qb >= 0 else -sq)) / 2
        if q == 0:
            roots = [mpf(0)]
        else:
            roots = [q / qa, qc / q]
    pos = [z for z in roots if z > 0]
    if len(pos) == 2 and pos[0] != pos[1]:
        return None
    if not pos:
        return None
    z = pos[0]
    # the root must satisfy the original (unmultiplied) equation
    lhs = (Er - El) / (z + Zr)
    rhs = phi * wr - (1 - phi) * (s - El) / z
    assert abs(lhs - rhs) <= mpf(10) ** -45 * (abs(lhs) + abs(phi * wr) +
                                              abs((1 - phi) * (s - El) / z))
    return z / Zr


def two_part_out(row):
    s = drive(row)
    El, Er = par(row, 'E_l'), par(row, 'E_r')
    Zl, Zr = Z_of(row, '_l'), Z_of(row, '_r')
    check_drive(row, [El, Er])
    vl, vI, vr, dL = two_part_velocities(row)
    wl, wr = (s - El) / Zl, (s - Er) / Zr
    Delta = (Er - El) / (Zl + Zr)
    valid = bool(s > max(El, Er) and -wl < Delta < wr)
    out = {'v_l': vl, 'v_I': vI, 'v_r': vr, 'dLdt': dL, 'w_l': wl, 'w_r': wr,
           'Delta': Delta, 'proportions_valid': valid,
           'fraction_l': (wl + Delta) / (wl + wr) if valid else None,
           'fraction_r': (wr - Delta) / (wl + wr) if valid else None,
           'proportion_residual': None, 'impedance_ratio_to_preserve': None}
    if row.get('L_l0') is not None and row.get('L_r0') is not None:
        def resid():
            s_ = drive(row)
            Zl_, Zr_ = Z_of(row, '_l'), Z_of(row, '_r')
            El_, Er_ = par(row, 'E_l'), par(row, 'E_r')
            phi_ = par(row, 'L_l0') / (par(row, 'L_l0') + par(row, 'L_r0'))
            wl_, wr_ = (s_ - El_) / Zl_, (s_ - Er_) / Zr_
            D_ = (Er_ - El_) / (Zl_ + Zr_)
            return D_ - (phi_ * wr_ - (1 - phi_) * wl_), \
                abs(D_) + abs(phi_ * wr_) + abs((1 - phi_) * wl_)
        r60, sc = resid()
        with mp.workdps(150):
            r150, _ = resid()
        if abs(r150) <= mpf(10) ** -120 * sc:
            r60 = mpf(0)                     # exact cancellation (matched scene)
        else:
            assert abs(r60 - r150) <= mpf(10) ** -45 * abs(r150)
        out['proportion_residual'] = r60
        phi = par(row, 'L_l0') / (par(row, 'L_l0') + par(row, 'L_r0'))
        out['impedance_ratio_to_preserve'] = impedance_ratio(s, El, Er, Zr, phi)
    return out


def gen_two_part():
    rng = random.Random(SEED)
    rows = []

    def scene(**kw):
        r = {'sigma_b': 2.0, 'E_l': 1.0, 'E_r': 1.0, 'eta_l': 1.5,
             'eta_r': 1.0, 'gamma_l': 1.5, 'gamma_r': 1.0}
        r.update(kw)
        return r

    # two-part-untuned at 1:1, 1:2, 1:3 (t = 0 and later, when L_l/L ~ 0.4)
    for Ll0, Lr0 in [(15.0, 15.0), (10.0, 20.0), (7.5, 22.5)]:
        rows.append(scene(L_l=Ll0, L_r=Lr0, L_l0=Ll0, L_r0=Lr0))
        rows.append(scene(L_l=120.0, L_r=180.0, L_l0=Ll0, L_r0=Lr0))
    # two-part-moduli
    rows.append(scene(E_r=1.25, L_l=15.0, L_r=15.0, L_l0=15.0, L_r0=15.0))
    rows.append(scene(E_r=1.25, L_l=200.0, L_r=250.0, L_l0=15.0, L_r0=15.0))
    # two-part-matched (proportions preserved: residual 0, ratio 2)
    m = dict(eta_l=2.0, gamma_l=2.0, L_l0=10.0, L_r0=20.0)
    rows.append(scene(L_l=10.0, L_r=20.0, **m))
    rows.append(scene(L_l=100.0, L_r=200.0, **m))
    rows.append({'zeta': 8.0, 'E_l': 1.0, 'E_r': 1.0, 'eta_l': 2.0,
                 'gamma_l': 2.0, 'L_l': 10.0, 'L_r': 20.0, 'L_l0': 10.0,
                 'L_r0': 20.0})                              # active, defaults
    # two-part-mixed
    mixed = {'sigma_b': 2.0, 'E_l': 1.0, 'E_r': 3.0, 'eta_l': 1.0,
             'eta_r': 1.0, 'gamma_l': 1.0, 'gamma_r': 1.0}
    rows.append(dict(mixed, L_l=15.0, L_r=15.0, L_l0=15.0, L_r0=15.0))
    rows.append(dict(mixed, L_l=60.0, L_r=15.5, L_l0=15.0, L_r0=15.0))
    # identical parts, L_l = L_r: v_I = 0 exactly by symmetry
    rows.append({'sigma_b': 2.0, 'E_l': 1.3, 'E_r': 1.3, 'eta_l': 0.8,
                 'eta_r': 0.8, 'gamma_l': 2.1, 'gamma_r': 2.1, 'L_l': 5.0,
                 'L_r': 5.0})
    # s = E_r exactly (quadratic coefficient of the impedance equation is 0)
    rows.append({'sigma_b': 1.25, 'E_l': 1.0, 'E_r': 1.25, 'eta_l': 1.5,
                 'gamma_l': 1.5, 'L_l': 8.0, 'L_r': 9.0, 'L_l0': 8.0,
                 'L_r0': 9.0})
    rows.append({'sigma_b': 2.0, 'E_l': 2.0, 'E_r': 1.0, 'eta_l': 0.7,
                 'gamma_r': 3.0, 'L_l': 4.0, 'L_r': 6.0, 'L_l0': 3.0,
                 'L_r0': 1.0})                               # s = E_l
    # issue 12: equal moduli with s near E: the impedance ratio preserving
    # phi is exactly L_r0/L_l0 (well-conditioned), which the old quadratic
    # lost up to ~1,200 ulps of
    for k, (ds, Ll0, Lr0) in enumerate([(1e-8, 10.0, 20.0), (1e-12, 7.0, 3.0),
                                        (1e-4, 1.0, 1.0), (2e-16, 15.0, 22.5),
                                        (1e-10, 0.3, 97.0), (3e-6, 123.4, 5.6)]):
        rows.append({'sigma_b': 1.0 + ds, 'E_l': 1.0, 'E_r': 1.0,
                     'eta_l': [1.5, 0.4, 2.0, 1.0, 3.3, 0.7][k],
                     'gamma_l': [1.5, 2.5, 0.5, 1.0, 0.9, 4.0][k],
                     'L_l': 10.0, 'L_r': 12.0, 'L_l0': Ll0, 'L_r0': Lr0})
    # L_a/ell_a from 1e-6 to 1e4 in each part independently (moduli scene,
    # ell_l = ell_r = 1); and an irrational-ell variant along the diagonal
    G = [1e-6, 1e-4, 1e-2, 1.0, 10.0, 100.0, 1e4]
    for ra in G:
        for rb in G:
            rows.append(scene(E_r=1.25, L_l=ra, L_r=rb))
    for k, ra in enumerate(G):
        r = {'sigma_b': 2.5, 'E_l': 1.4, 'E_r': 0.9, 'eta_l': 2.5,
             'eta_r': 0.6, 'gamma_l': 0.3, 'gamma_r': 1.9}
        rb = G[(k + 3) % len(G)]
        r['L_l'] = ra * math.sqrt(2.5 / 0.3)
        r['L_r'] = rb * math.sqrt(0.6 / 1.9)
        r['L_l0'], r['L_r0'] = 2.0, 3.0
        rows.append(r)
    # random
    nrand, rand_table = 0, []
    while nrand < 60:
        El, Er = rng.uniform(0.5, 3.0), rng.uniform(0.5, 3.0)
        etal, etar = logu(rng, 0.2, 5.0), logu(rng, 0.2, 5.0)
        gl, gr = logu(rng, 0.2, 5.0), logu(rng, 0.2, 5.0)
        s = rng.uniform(0.0, 5.0)
        ra, rb = logu(rng, 1e-6, 1e4), logu(rng, 1e-6, 1e4)
        r = {'E_l': El, 'E_r': Er, 'eta_l': etal, 'eta_r': etar,
             'gamma_l': gl, 'gamma_r': gr,
             'L_l': ra * math.sqrt(etal / gl), 'L_r': rb * math.sqrt(etar / gr)}
        if nrand % 5 == 4:
            r['zeta'] = 4.0 * s
        else:
            r['sigma_b'] = s
        if nrand % 2 == 0:
            r['L_l0'], r['L_r0'] = logu(rng, 0.1, 100.0), logu(rng, 0.1, 100.0)
        out = two_part_out(r)
        # skip near-cancelling velocities (ill-conditioned for the consumer)
        nat = max(abs(out['w_l']), abs(out['w_r']), abs(out['Delta'])) * \
            min(1, ra + rb)
        if min(abs(out[k]) for k in ('v_l', 'v_I', 'v_r', 'dLdt')) < \
                mpf('1e-8') * nat:
            continue
        rand_table.append((r, out))
        nrand += 1
    table = [(r, two_part_out(r)) for r in rows] + rand_table
    return write_csv(
        'two_part',
        ['two-part tissue in the flowing state: velocities from the 4x4 '
         'system solved with mp.lu_solve (independent of the paper 3x3 '
         'matrix): left v = A cosh th + B sinh th, th = (x-x_l)/ell_l in '
         '[0,a], a = L_l/ell_l, sigma = E_l + Z_l (A sinh th + B cosh th); '
         'right v = V cosh th\' + C sinh th\', th\' = (x-x_I)/ell_r in [0,b], '
         'b = L_r/ell_r, sigma = E_r + Z_r (V sinh th\' + C cosh th\'); '
         'sigma = s at both ends, v and sigma continuous at the interface',
         'the solve runs at 90 + (a + b + min(a,b))/ln10 digits and is '
         'confirmed by a second solve with 40 more digits (the cosh/sinh '
         'basis is ill-conditioned, cond ~ e^(a+b))',
         'v_l = A, v_I = V, v_r = V cosh b + C sinh b, dLdt = v_r - v_l; '
         'w_a = (s - E_a)/Z_a, Delta = (E_r - E_l)/(Z_l + Z_r); '
         'proportions_valid = s > max(E_l,E_r) and -w_l < Delta < w_r; '
         'fraction_l = (w_l + Delta)/(w_l + w_r), fraction_r = (w_r - '
         'Delta)/(w_l + w_r), null unless proportions_valid',
         'phi = L_l0/(L_l0 + L_r0) (null when either is empty): '
         'proportion_residual = Delta - (phi w_r - (1 - phi) w_l); '
         'impedance_ratio_to_preserve = z/Z_r, z > 0 the root of '
         'phi w_r z^2 + [phi w_r Z_r - (E_r - E_l) - (1 - phi)(s - E_l)] z '
         '- (1 - phi)(s - E_l) Z_r = 0 (linear when phi w_r = 0); null if no '
         'positive root, or if there are two distinct positive roots',
         'exact zeros: v_I when E_l = E_r and L_l/ell_l = L_r/ell_r (e.g. '
         'two-part-untuned at 1:1); dLdt when also Z_l = Z_r and s - E_l = '
         '-(s - E_r) (two-part-mixed at L_l = L_r); proportion_residual of '
         'two-part-matched'],
        ['sigma_b', 'zeta', 'E_l', 'E_r', 'eta_l', 'eta_r', 'gamma_l',
         'gamma_r', 'L_l', 'L_r', 'L_l0', 'L_r0'],
        ['v_l', 'v_I', 'v_r', 'dLdt', 'w_l', 'w_r', 'Delta', 'fraction_l',
         'fraction_r', 'proportions_valid', 'proportion_residual',
         'impedance_ratio_to_preserve'], table)


# ----------------------------------------------------------------------------
# 8. Green's function
# ----------------------------------------------------------------------------

QUAD_MAX = 50   # L/ell above this: integral by the antiderivative


def green_out(row):
    eta, ell = par(row, 'eta'), ell_of(row)
    x, y, L = par(row, 'x'), par(row, 'y'), par(row, 'L')
    h = L / 2
    sL = mp.sinh(L / ell)
    c = ell / eta / sL
    lo, hi = min(x, y), max(x, y)
    G = c * mp.cosh((lo + h) / ell) * mp.cosh((hi - h) / ell)
    cr = mp.cosh((x - h) / ell)        # factor for y < x
    cl = mp.cosh((x + h) / ell)        # factor for y > x
    if L / ell <= QUAD_MAX:
        total = mpf(0)
        for a, b, f in ((-h, x, lambda yy: c * mp.cosh((yy + h) / ell) * cr),
                        (x, h, lambda yy: c * cl * mp.cosh((yy - h) / ell))):
            if a == b:
                continue
            v, err = mp.quad(f, [a, b], error=True)
            assert err <= mpf(10) ** -45 * abs(v), (row, v, err)
            total += v
    else:
        # antiderivatives: int_{-h}^{x} cosh((y+h)/ell) dy = ell sinh((x+h)/ell)
        # and int_{x}^{h} cosh((y-h)/ell) dy = -ell sinh((x-h)/ell)
        total = c * ell * (mp.sinh((x + h) / ell) * cr -
                           cl * mp.sinh((x - h) / ell))
    return {'G': G, 'integral': total}


def gen_green():
    rng = random.Random(SEED)
    rows = []
    MECH = [{}, {'eta': 2.5, 'gamma': 0.3}, {'eta': 0.4, 'gamma': 3.3},
            {'eta': 1.0, 'gamma': 1.0}, {'eta': 1.7, 'gamma': 0.6}]
    R = [1e-8, 1e-6, 1e-4, 1e-2, 0.1, 1.0, 3.0, 10.0, 30.0, 50.0, 100.0,
         1e3, 1e4, 1e5, 1e6]
    for i, r in enumerate(R):
        m = MECH[i % len(MECH)] if i % 3 else \
            {'eta': logu(rng, 0.2, 5.0), 'gamma': logu(rng, 0.2, 5.0)}
        ellf = math.sqrt(floatpar(m, 'eta') / floatpar(m, 'gamma'))
        L = r * ellf
        h = L / 2
        u = rng.uniform(-h, h)
        pts = [(-h, h), (h, -h), (h, h), (-h, -h), (u, u), (0.0, 0.0),
               (rng.uniform(-h, h), rng.uniform(-h, h))]
        for k in (0.5, 3.0, 50.0, 300.0, 700.0):
            if k < r:
                pts.append((-h, -h + k * ellf))                 # from an edge
                x0 = rng.uniform(-h, h - k * ellf)
                pts.append((min(x0 + k * ellf, h), x0))         # interior pair
        for x, y in pts:
            assert -h <= x <= h and -h <= y <= h
            row = dict(m)
            row.update({'x': x, 'y': y, 'L': L})
            rows.append(row)
    table = [(r, green_out(r)) for r in rows]
    return write_csv(
        'green',
        ['Green function of gamma - eta d^2/dx^2 with zero-flux ends on '
         '[-L/2, L/2]: G = (ell/eta) cosh((min(x,y) + L/2)/ell) '
         'cosh((max(x,y) - L/2)/ell) / sinh(L/ell)',
         'integral = int_{-L/2}^{L/2} G(x,y) dy (depends on x only; the paper '
         'says 1/gamma), by mp.quad (tanh-sinh) split at y = x for L/ell <= '
         '50, and for L/ell > 50 in closed form from the antiderivative of '
         'each piece, (ell^2/(eta sinh(L/ell))) [sinh((x+L/2)/ell) '
         'cosh((x-L/2)/ell) - cosh((x+L/2)/ell) sinh((x-L/2)/ell)]'],
        ['eta', 'gamma', 'x', 'y', 'L'], ['G', 'integral'], table)


# ----------------------------------------------------------------------------
# 9. relaxation rates
# ----------------------------------------------------------------------------


def relaxation_out(row):
    s, E = drive(row), par(row, 'E')
    check_drive(row, [E])
    assert s < E
    eta, gamma, L0 = par(row, 'eta'), par(row, 'gamma'), par(row, 'L0')
    n = row['n']
    assert isinstance(n, int) and n >= 0
    eps = 1 - s / E
    Lstar = L0 / eps
    k2 = n * n * mp.pi ** 2
    alpha2 = E * k2 / (gamma * Lstar ** 2 + eta * k2)
    return {'alpha2': alpha2, 'rate': -eps * alpha2, 'eps': eps,
            'eps3_asymptote': -(E * k2 / (gamma * L0 ** 2)) * eps ** 3}


def gen_relaxation():
    rng = random.Random(SEED)
    rows = []
    EPS = [1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 0.1, 0.5, 1.0, 2.0, 101.0]
    for i, eps in enumerate(EPS):
        for j, n in enumerate([0, 1, 2, 7, 100]):
            m = mech(i + j, rng)
            E = floatpar(m, 'E')
            s = E * (1.0 - eps)               # eps = 1 gives s = 0 exactly
            r = dict(m)
            r.update(drive_cols(rng, s, pick_mode(i + j, eps >= 0.2)))
            r['L0'] = logu(rng, 1e-3, 1e4) if (i + j) % 4 else None
            r['n'] = n
            rows.append(r)
    rows += [{'sigma_b': 0.5, 'n': 1}, {'zeta': 2.0, 'n': 1},
             {'sigma_b': 0.5, 'n': 0}, {'sigma_b': -0.5, 'n': 2},
             {'zeta': 1.0, 'rho_hat': 2.0, 'n': 3}]
    table = [(r, relaxation_out(r)) for r in rows]
    return write_csv(
        'relaxation',
        ['linear relaxation of the homogeneous steady state (s < E only): '
         'eps = 1 - s/E, Lstar = L0/eps, alpha2 = E n^2 pi^2/(gamma Lstar^2 '
         '+ eta n^2 pi^2), rate = -eps alpha2, eps3_asymptote = -(E n^2 pi^2/'
         '(gamma L0^2)) eps^3; n = 0 gives alpha2 = rate = asymptote = 0',
         'n is an integer column (written without a decimal point)'],
        DRIVE_COLS + ['E', 'eta', 'gamma', 'L0', 'n'],
        ['alpha2', 'rate', 'eps', 'eps3_asymptote'], table)


# ----------------------------------------------------------------------------
# 10. regulation function
# ----------------------------------------------------------------------------


def regulation_out(row):
    rho = mpf(row['rho'])
    rh, rs = par(row, 'rho_hat'), par(row, 'rho_s')
    D = rho * rho + rs * rs
    num = rh * rs * rs - 2 * rho * rs * rs - rh * rho * rho
    return {'f': freg(rho, rh, rs), 'df': num / D ** 2}, \
        abs(num) < mpf('1e-6') * (abs(rh * rs * rs) + abs(2 * rho * rs * rs) +
                                  abs(rh * rho * rho))


def gen_regulation():
    rng = random.Random(SEED)
    SETS = [{}, {'rho_hat': 1.5, 'rho_s': 1.0}, {'rho_hat': 2.0},
            {'rho_hat': 2.0, 'rho_s': 0.5}, {'rho_hat': 0.3, 'rho_s': 2.7},
            {'rho_hat': 10.0, 'rho_s': 0.1}]
    rows = [{'rho': 1.0}, {'rho': 1.5}, {'rho': 0.0}, {'rho': 1.0, 'rho_hat':
            1.5, 'rho_s': 1.0}]
    for k, st in enumerate(SETS):
        rh = floatpar(st, 'rho_hat')
        rows.append(dict(st, rho=rh))                    # f = 0 exactly
        rows.append(dict(st, rho=0.0))
        for e in range(-6, 7, 1 if k < 2 else 2):
            rows.append(dict(st, rho=10.0 ** (e + rng.uniform(-0.5, 0.5))))
    for k in range(15):
        rows.append({'rho': logu(rng, 1e-6, 1e6),
                     'rho_hat': logu(rng, 0.1, 10.0),
                     'rho_s': logu(rng, 0.1, 10.0)})
    table = []
    for r in rows:
        out, near0 = regulation_out(r)
        if not near0:
            table.append((r, out))
    return write_csv(
        'regulation',
        ['regulation function f = rho (rho_hat - rho)/(rho^2 + rho_s^2) and '
         'df = d f/d rho = (rho_hat rho_s^2 - 2 rho rho_s^2 - rho_hat rho^2)/'
         '(rho^2 + rho_s^2)^2',
         'rows whose df numerator is below 1e-6 of the sum of its terms\' '
         'magnitudes are left out'],
        ['rho', 'rho_hat', 'rho_s'], ['f', 'df'], table)


# ----------------------------------------------------------------------------
# 11. Seth-Hill strains
# ----------------------------------------------------------------------------


def seth_hill_out(row):
    lam, m = mpf(row['lambda']), mpf(row['m'])
    ln = mp.log1p(lam - 1)                  # lam - 1 is exact
    strain = ln if m == 0 else mp.expm1(m * ln) / m
    return {'strain': strain, 'threshold': -1 / m if m < 0 else None}


def gen_seth_hill():
    rng = random.Random(SEED)
    LAM = [1e-6, 1e-4, 1e-2, 0.1, 0.5, 1.0 - 1e-12, 1.0, 1.0 + 1e-12, 2.0,
           10.0, 100.0, 1e4, 1e6]
    M = [-2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 1e-9]
    rows = [{'lambda': lam, 'm': m} for lam in LAM for m in M]
    for k in range(16):
        rows.append({'lambda': logu(rng, 1e-6, 1e6), 'm': M[k % len(M)]})
    table = [(r, seth_hill_out(r)) for r in rows]
    return write_csv(
        'seth_hill',
        ['Seth-Hill strain (lambda^m - 1)/m (ln lambda at m = 0), evaluated '
         'as expm1(m ln lambda)/m; threshold = -1/m (the bound of the '
         'strain as lambda -> infinity) for m < 0, else null'],
        ['lambda', 'm'], ['strain', 'threshold'], table)


# ----------------------------------------------------------------------------

GENERATORS = [
    ('regime', gen_regime), ('steady', gen_steady),
    ('steady_two_part', gen_steady_two_part), ('velocity', gen_velocity),
    ('growth_rate', gen_growth_rate), ('growing_length', gen_growing_length),
    ('midpoint', gen_midpoint), ('two_part', gen_two_part),
    ('green', gen_green), ('relaxation', gen_relaxation),
    ('regulation', gen_regulation), ('seth_hill', gen_seth_hill),
]


def main():
    t0 = time.time()
    only = set(sys.argv[1:])                  # table names to remake (default all)
    for name, gen in GENERATORS:
        if only and name not in only:
            continue
        t = time.time()
        n = gen()
        print('%-16s %4d rows  (%.1f s)' % (name + '.csv', n, time.time() - t))
    print('total %.1f s' % (time.time() - t0))


if __name__ == '__main__':
    main()
