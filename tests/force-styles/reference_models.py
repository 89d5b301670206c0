"""The numpy models of the PLANTCELL force styles that make_references.py computes the harness'
reference numbers with: the formulas of doc/*.rst written out (forces from the analytic
gradient, checked against central differences of the energy; the wall energy by 48-point
Gauss-Legendre quadrature of the force), and the 4 steps of fix nve the harness runs,
integrated with LAMMPS' velocity Verlet. None of it calls the PLANTCELL C++ code.
"""

import math

import numpy as np

DT = 0.005            # timestep of in.cells
NSTEPS = 4            # run_lammps() of the harness: run 4
SPECIAL = {1: 0.5, 2: 0.75, 3: 1.0}     # special_bonds lj of in.cells (bond, angle, dihedral)
MASS = {1: 1.0, 2: 0.5}


def minimg(d, box):
    L = np.array([hi - lo for lo, hi in box])
    return d - L * np.round(d / L)


def special_factors(s):
    """special_bonds lj factor of each atom pair: shortest bond path 1, 2, 3 (LAMMPS' 1-2, 1-3,
    1-4 lists), 1.0 otherwise"""
    n = len(s["x"])
    adj = [set() for _ in range(n)]
    for _, i, j in s["bonds"]:
        adj[i - 1].add(j - 1)
        adj[j - 1].add(i - 1)
    fac = np.ones((n, n))
    for i in range(n):
        dist = {i: 0}
        frontier = [i]
        for level in (1, 2, 3):
            nxt = []
            for a in frontier:
                for b in adj[a]:
                    if b not in dist:
                        dist[b] = level
                        nxt.append(b)
            frontier = nxt
        for j, lev in dist.items():
            if lev > 0:
                fac[i, j] = SPECIAL[lev]
    return fac


# ---------------------------------------------------------------------------------------------
# force models: f(x, v, state) -> energy, forces (n, 3), virial [xx yy zz xy xz yz]

def virial_add(W, d, f):
    W += [d[0] * f[0], d[1] * f[1], d[2] * f[2], d[0] * f[1], d[0] * f[2], d[1] * f[2]]


class Pectin:
    """eqn (22): F = -k (r - T_p) e, U = k/2 (r - T_p)^2"""

    def __init__(self, s, coeff):
        self.s, self.c = s, coeff

    def __call__(self, x, v):
        s = self.s
        E, F, W = 0.0, np.zeros_like(x), np.zeros(6)
        for t, i, j in s["bonds"]:
            k, tp = self.c[t]
            d = minimg(x[i - 1] - x[j - 1], s["box"])
            r = np.linalg.norm(d)
            fi = -k * (r - tp) * d / r
            E += 0.5 * k * (r - tp) ** 2
            F[i - 1] += fi
            F[j - 1] -= fi
            virial_add(W, d, fi)
        return E, F, W


GL_X, GL_W = np.polynomial.legendre.leggauss(48)


class Wall:
    """eqns (2)-(4), (8) of doc/bond_plantcell_wall.rst. state: per bond [L0, Lt0]; Lt0 = 0 is
    captured (= current length) at the first evaluation with X/X0 < 1."""

    def __init__(self, s, coeff, state, damping="bond"):
        self.s, self.c, self.damping = s, coeff, damping
        self.state = {b: list(v) for b, v in state.items()}

    @staticmethod
    def fe(lam, G, Z0, T0, beta):
        alpha2 = 0.5 * (beta + np.sqrt(beta * beta - 4.0 * (beta - 1.0) / lam ** 6))
        return G * Z0 * T0 * (lam - 1.0 / (alpha2 * lam ** 5))

    def ue(self, r, L0, G, Z0, T0, beta):
        # U^e = int_{L0}^{r} F^e(L/L0) dL, Gauss-Legendre on [L0, r]
        mid, half = 0.5 * (r + L0), 0.5 * (r - L0)
        L = mid + half * GL_X
        return half * np.sum(GL_W * self.fe(L / L0, G, Z0, T0, beta))

    def __call__(self, x, v, energy=True):
        s = self.s
        E, F, W = 0.0, np.zeros_like(x), np.zeros(6)
        for t, i, j in s["bonds"]:
            c = self.c[t]
            st = self.state[(i, j)]
            d = minimg(x[i - 1] - x[j - 1], s["box"])
            r = np.linalg.norm(d)
            e = d / r
            X = c["moisture"]
            if st[1] == 0.0 and X < 1.0:
                st[1] = r
            L0, Lt0 = st
            tension = self.fe(r / L0, c["G"], c["Z0"], c["T0"], c["beta"])
            if energy:
                E += self.ue(r, L0, c["G"], c["Z0"], c["T0"], c["beta"])
            if Lt0 > 0.0:
                target = Lt0 * (1.0 - c["a"] / c["b"] * (1.0 - X))
                tension += c["k_wc"] * (r - target)
                E += 0.5 * c["k_wc"] * (r - target) ** 2
            vrel = v[i - 1] - v[j - 1]
            fi = -tension * e
            if self.damping == "bond":
                fi = fi - c["gamma"] * np.dot(vrel, e) * e
            else:
                fi = fi - c["gamma"] * vrel
            F[i - 1] += fi
            F[j - 1] -= fi
            virial_add(W, d, fi)
        return E, F, W


def wrap(a):
    while a > math.pi:
        a -= 2.0 * math.pi
    while a <= -math.pi:
        a += 2.0 * math.pi
    return a


class Bend:
    """eqn (7) of doc/angle_plantcell_bend.rst: U = -2 k_b ln cos(dphi/2), phi the signed external
    angle in the x-y plane. coeff[type] = (k_b, reference in degrees or 'capture')."""

    def __init__(self, s, coeff):
        self.s, self.c = s, coeff
        self.phi0 = {}

    @staticmethod
    def phi(x1, x2, x3):
        a, b = x2[:2] - x1[:2], x3[:2] - x2[:2]
        return math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])

    def __call__(self, x, v, energy=True):
        s = self.s
        E, F, W = 0.0, np.zeros_like(x), np.zeros(6)
        for n, (t, i1, i2, i3) in enumerate(s["angles"]):
            kb, ref = self.c[t]
            p1, p2, p3 = x[i1 - 1], x[i2 - 1], x[i3 - 1]
            ph = self.phi(p1, p2, p3)
            if ref == "capture":
                if n not in self.phi0:
                    self.phi0[n] = ph            # the angle's own shape at its first step
                ph0 = self.phi0[n]
            else:
                ph0 = 0.0 if ref == "straight" else math.radians(ref)
            dphi = wrap(ph - ph0)
            E += -2.0 * kb * math.log(math.cos(0.5 * dphi))
            du = kb * math.tan(0.5 * dphi)                    # dU/dphi
            a, b = p2[:2] - p1[:2], p3[:2] - p2[:2]
            # dphi/dx1 = (-a_y, a_x)/|a|^2, dphi/dx3 = (-b_y, b_x)/|b|^2, dphi/dx2 = -(sum)
            g1 = np.array([-a[1], a[0], 0.0]) / np.dot(a, a)
            g3 = np.array([-b[1], b[0], 0.0]) / np.dot(b, b)
            f1, f3 = -du * g1, -du * g3
            F[i1 - 1] += f1
            F[i3 - 1] += f3
            F[i2 - 1] -= f1 + f3
            virial_add(W, p1 - p2, f1)
            virial_add(W, p3 - p2, f3)
        return E, F, W


class LJ:
    """eqns (5)-(6), (23) of doc/pair_plantcell_lj.rst; terms[(ti, tj)] = list of
    (branch, f0, r0, rc, cells)"""

    def __init__(self, s, terms):
        self.s, self.terms = s, terms
        self.fac = special_factors(s)
        self.cut = {k: max(t[3] if t[0] == "attractive" else t[2] for t in ts) if ts else 0.0
                    for k, ts in terms.items()}

    @staticmethod
    def term(t, r):
        branch, f0, r0, rc, _ = t
        s = r0 / r
        if branch == "repulsive":
            if r >= r0:
                return 0.0, 0.0
            return f0 * ((s ** 8 - 1) / 8 - (s ** 4 - 1) / 4), f0 * (s ** 8 - s ** 4) / r ** 2
        sc = r0 / rc
        if r >= rc:
            return 0.0, 0.0
        if r <= r0:
            return f0 * ((1 - sc ** 8) / 8 - (1 - sc ** 4) / 4), 0.0
        return (f0 * ((s ** 8 - sc ** 8) / 8 - (s ** 4 - sc ** 4) / 4),
                f0 * (s ** 8 - s ** 4) / r ** 2)

    def __call__(self, x, v, energy=True):
        s = self.s
        n = len(x)
        E, F, W = 0.0, np.zeros_like(x), np.zeros(6)
        for i in range(n):
            for j in range(i + 1, n):
                key = tuple(sorted((s["type"][i], s["type"][j])))
                ts = self.terms[key]
                d = minimg(x[i] - x[j], s["box"])
                r = np.linalg.norm(d)
                if not ts or r >= self.cut[key]:
                    continue
                rel = "same" if s["mol"][i] == s["mol"][j] else "other"
                e = fp = 0.0
                for t in ts:
                    if t[4] in ("any", rel):
                        de, df = self.term(t, r)
                        e += de
                        fp += df
                fac = self.fac[i, j]
                E += fac * e
                fi = fac * fp * d
                F[i] += fi
                F[j] -= fi
                virial_add(W, d, fi)
        return E, F, W


class Segment:
    """doc/pair_plantcell_segment.rst (eqn 23 against wall segments): every wall particle p
    against every segment (a, b) of another cell's wall ring, the ring being the particles of
    one molecule (cell) of the types the style acts on, in atom-ID order, the last joined to the
    first. c = a + t (b - a) the nearest point of the segment (0 <= t <= 1), d = |p - c|; for
    d < r0

        F_p = f0 [(r0/d)^8 - (r0/d)^4] (p - c) / d^2,   F_a = -(1 - t) F_p,   F_b = -t F_p
        U   = f0 [((r0/d)^8 - 1)/8 - ((r0/d)^4 - 1)/4]

    with the coefficients of the type pair (p, a). Special-bond factors are not applied (the
    doc). coeff[(ti, tj)] = (f0, r0, L) or None ('none'); the virial is sum_i x_i (x) F_i over
    the three particles (at the images nearest to p), not the style's (p - c) (x) F_p."""

    def __init__(self, s, coeff):
        self.s = s
        self.c = {tuple(sorted(k)): v for k, v in coeff.items()}
        acts = {t for k, v in self.c.items() if v is not None for t in k}
        self.rings = {}
        for i in range(len(s["x"])):    # atom ID i + 1: in ID order
            if s["type"][i] in acts:
                self.rings.setdefault(int(s["mol"][i]), []).append(int(i))
        for m, ring in self.rings.items():    # the documented requirement (checked at init)
            assert ring == list(range(ring[0], ring[0] + len(ring))), f"cell {m}: IDs not in order"

    def contacts(self, x):
        """(p, a, b, t, p - c, d, coefficients) of every particle-segment pair with d < r0"""
        s, out = self.s, []
        for mp, ring_p in self.rings.items():
            for p in ring_p:
                for ma, ring in self.rings.items():
                    if ma == mp:
                        continue
                    for k, a in enumerate(ring):
                        b = ring[(k + 1) % len(ring)]
                        c = self.c.get(tuple(sorted((s["type"][p], s["type"][a]))))
                        if c is None:
                            continue
                        f0, r0, L = c
                        ab = minimg(x[b] - x[a], s["box"])
                        ap = minimg(x[p] - x[a], s["box"])
                        assert np.linalg.norm(ab) <= L, "segment longer than L: the style stops"
                        t = min(1.0, max(0.0, float(np.dot(ap, ab) / np.dot(ab, ab))))
                        pc = ap - t * ab
                        d = float(np.linalg.norm(pc))
                        if d < r0:
                            out.append((p, a, b, t, pc, d, c))
        return out

    def closest(self, x):
        """smallest d / r0 over the contacts (the style refuses < 0.9 at a run's first step)"""
        return min((d / c[1] for *_, d, c in self.contacts(x)), default=math.inf)

    def __call__(self, x, v, energy=True):
        s = self.s
        E, F, W = 0.0, np.zeros_like(x), np.zeros(6)
        for p, a, b, t, pc, d, (f0, r0, _) in self.contacts(x):
            q = r0 / d
            E += f0 * ((q ** 8 - 1) / 8 - (q ** 4 - 1) / 4)
            fp = f0 * (q ** 8 - q ** 4) / d ** 2 * pc
            F[p] += fp
            F[a] -= (1.0 - t) * fp
            F[b] -= t * fp
            # sum x_i (x) F_i of the three, a and b at their images nearest to p, measured
            # from p (the three forces sum to zero)
            ra = -minimg(x[p] - x[a], s["box"])
            rb = ra + minimg(x[b] - x[a], s["box"])
            virial_add(W, ra, -(1.0 - t) * fp)
            virial_add(W, rb, -t * fp)
        return E, F, W


class SPH:
    """doc/pair_plantcell_sph.rst, eqns (10)-(12), (14), (16), and the integration of
    doc/fix_plantcell_fluid.rst (rho* in two velocity Verlet half steps with the rates of the old
    and new positions), for a system without a wall type in fix plantcell/fluid (Z = Z0 and
    D/D0 = 1 in every cell, so h = h0). Only fluid pairs of one cell (molecule) interact. state:
    per fluid atom (ID) mass, rho* and the viscosity correction c that the step-0 forces use
    ('viscosity corrected': c_ij = (c_i + c_j)/2, each step's c_i = -2/tr M_i bounded to
    [0.5, 2], measured at the previous force evaluation, tr M_i = sum_j V_j r dW/dr with the
    2-d volume V = m/rho*). No potential energy (the style tallies none)."""

    # eqn (12): W = 15/(7 pi h^2) P(S), P(S) = 2/3 - 9/8 S^2 + 19/24 S^3 - 5/32 S^4, S = r/h <= 2
    POLY = np.array([2.0 / 3.0, 0.0, -9.0 / 8.0, 19.0 / 24.0, -5.0 / 32.0])
    DPOLY = np.polynomial.polynomial.polyder(POLY)

    def __init__(self, s, coeff, fluid_type, z0, turgor, state, corrected=True):
        self.s, self.c, self.ft, self.z0, self.pt = s, coeff, fluid_type, z0, turgor
        self.state, self.corrected = state, corrected
        n = len(s["x"])
        self.fluid = [i for i in range(n) if s["type"][i] == fluid_type]
        self.m = np.array([state[i + 1][0] if i in self.fluid else MASS[s["type"][i]]
                           for i in range(n)])

    def dwdr(self, r):
        h = self.c["h0"]
        S = r / h
        if S >= 2.0:
            return 0.0
        return 15.0 / (7.0 * math.pi * h * h) * np.polynomial.polynomial.polyval(S, self.DPOLY) / h

    def pressure(self, rho):
        c = self.c
        return self.pt + c["K"] * ((rho / c["rho0"]) ** 7 - 1.0)

    def forces(self, x, v, rhostar, corr):
        """forces, d rho*/dt, tr M and the virial [xx yy zz xy xz yz] (sum over pairs of
        (x_i - x_j) (x) F_i, as LAMMPS tallies a pair)"""
        s, c, Z = self.s, self.c, self.z0
        F, D, trM, W = np.zeros_like(x), np.zeros(len(x)), np.zeros(len(x)), np.zeros(6)
        for a, i in enumerate(self.fluid):
            for j in self.fluid[a + 1:]:
                if s["mol"][i] != s["mol"][j]:
                    continue           # cells never interact
                d = minimg(x[i] - x[j], s["box"])
                r = np.linalg.norm(d)
                g = self.dwdr(r) * d / r                       # grad_i W
                if not g.any():
                    continue
                mi, mj = self.m[i], self.m[j]
                rho_i, rho_j = rhostar[i] / Z, rhostar[j] / Z  # eqn (15): rho = rho*/Z
                fp = -mi * mj * (self.pressure(rho_i) / rho_i ** 2 +
                                 self.pressure(rho_j) / rho_j ** 2) / Z * g        # eqn (10)
                vij = v[i] - v[j]
                fv = (mi * mj * 2.0 * c["mu"] * vij / (rho_i * rho_j) / Z *
                      self.dwdr(r) / r)                                            # eqn (11)
                if self.corrected:
                    fv = fv * 0.5 * (corr[i] + corr[j])
                fi = fp + fv
                F[i] += fi
                F[j] -= fi
                virial_add(W, d, fi)
                D[i] += mj * np.dot(vij, g)                     # eqn (16)
                D[j] += mi * np.dot(-vij, -g)
                trM[i] += mj / rhostar[j] * r * self.dwdr(r)
                trM[j] += mi / rhostar[i] * r * self.dwdr(r)
        return F, D, trM, W

    @staticmethod
    def correction(trM):
        assert (trM < 0.0).all(), trM      # every fluid particle here has a neighbour
        return np.clip(-2.0 / trM, 0.5, 2.0)

    def run(self, s):
        """init (step 0) and after NSTEPS steps of fix nve + fix plantcell/fluid: per step rho*
        += dt/2 D and velocity Verlet's first half, the forces (half-step velocities, the
        correction measured at the previous evaluation), rho* += dt/2 D and the second half"""
        x, v = s["x"].copy(), s["v"].copy()
        m = self.m[:, None]
        rho = np.zeros(len(x))
        corr = np.ones(len(x))
        for i in self.fluid:
            rho[i], corr[i] = self.state[i + 1][1], self.state[i + 1][2]
        F, D, trM, W = self.forces(x, v, rho, corr)
        init = (0.0, F.copy(), W)
        fl = self.fluid
        dtf = 0.5 * DT
        for _ in range(NSTEPS):
            corr[fl] = self.correction(trM[fl])
            rho = rho + dtf * D
            v = v + dtf * F / m
            x = x + DT * v
            F, D, trM, W = self.forces(x, v, rho, corr)
            rho = rho + dtf * D
            v = v + dtf * F / m
        return init, (0.0, F, W)


def check_gradient(model, x, h=1e-6):
    """central differences of the energy vs the analytic forces, at zero velocity (no damping);
    captured per-bond/per-angle state is taken at x first and then kept"""
    import copy
    v = np.zeros_like(x)
    m0 = copy.deepcopy(model)
    _, F, _ = m0(x, v)
    err = 0.0
    for i in range(len(x)):
        for a in range(3):
            xp, xm = x.copy(), x.copy()
            xp[i, a] += h
            xm[i, a] -= h
            num = -(copy.deepcopy(m0)(xp, v)[0] - copy.deepcopy(m0)(xm, v)[0]) / (2 * h)
            err = max(err, abs(num - F[i, a]) / max(1.0, abs(F[i, a])))
    return err


def run(model, s):
    """init (step 0) and after NSTEPS steps of LAMMPS' fix nve (velocity Verlet, ftm2v = 1)"""
    x, v = s["x"].copy(), s["v"].copy()
    m = np.array([MASS[t] for t in s["type"]])[:, None]
    E0, F, W0 = model(x, v)
    init = (E0, F.copy(), W0)
    dtf = 0.5 * DT
    for _ in range(NSTEPS):
        v = v + dtf * F / m
        x = x + DT * v
        E, F, W = model(x, v)          # forces see the half-step velocities
        v = v + dtf * F / m
    return init, (E, F, W)
