"""What the wall law implies for a dried cell's perimeter (the check behind Fig. 13(c)).

A wall element of a cell at moisture X/X0 carries, per eqns (2)-(3) and (8),

    T(lambda) = G Z0 T0 (lambda - 1/(alpha^2 lambda^5)) + k_wc L0 (lambda - c lambda_t),
    c = 1 - (a/b)(1 - X/X0),

where lambda = L/L0 is its stretch against the builder's width L0 and lambda_t the stretch of
the fresh (turgid) state, at which L'0 was captured. In equilibrium T balances the turgor load
of the element, P_T Z R (hoop balance, R = the cell's radius). So the perimeter relative to
the fresh state is P/P0 = lambda / lambda_t with lambda the root of T(lambda) = P_T Z R.
"""

import math
import numbers

from . import tissue as _tissue


def alpha(lam, beta=0.5):
    """Eqn (3)."""
    return math.sqrt(0.5 * (beta + math.sqrt(beta * beta - 4.0 * (beta - 1.0) / lam ** 6)))


def perimeter_ratio(x, lam_t, n_wall=96, d0=150e-6, p_t0=200e3, g=18e6, z0=100e-6, t0=6e-6,
                    k_wc=4e4, a=0.2, b=0.9, pressure=None, k_wc_length=None):
    """Predicted P/P0 of a cell dried to X/X0 = x whose fresh wall stretch was lam_t.

    Parameters
    ----------
    x : float
        X/X0 (1); the turgor is x p_t0 (Pa).
    lam_t : float
        Fresh-state stretch of the wall elements, fresh perimeter / builder perimeter (1).
    n_wall, d0 : int, float
        Wall particles per cell and cell diameter (m): give the element width L0.
    k_wc_length : float, optional
        The contraction coefficient per unit wall length (N; the parameter file's
        ``pc_k_wc_L``, builder formulation 'length'): replaces k_wc L0, so that the result
        does not depend on n_wall but through lam_t.
    pressure : float, optional
        The cell's pressure (Pa) if not its turgor x p_t0 (e.g. a run's measured mean: with
        fix plantcell/drying 'water mass' the drained cells hold almost none).

    Raises ``ValueError`` for x outside [0, 1], a stretch, size or material constant that is
    not finite and > 0, or a load no stretch between 0.3 and 2 balances.
    """
    if not (isinstance(x, numbers.Real) and 0.0 <= x <= 1.0):
        raise ValueError(f"x (X/X0) must be in [0, 1], got {x!r}")
    for name, value in (("lam_t", lam_t), ("n_wall", n_wall), ("d0", d0), ("z0", z0),
                        ("g", g), ("t0", t0), ("b", b)):
        if not (isinstance(value, numbers.Real) and value > 0 and math.isfinite(value)):
            raise ValueError(f"{name} must be > 0 and finite, got {value!r}")
    if pressure is not None and not (isinstance(pressure, numbers.Real) and math.isfinite(pressure)):
        raise ValueError(f"pressure must be a finite number, got {pressure!r}")
    load = x * p_t0 if pressure is None else pressure
    l0 = 6.0 * _tissue.hexagon_side(d0) / n_wall
    c = 1.0 - a / b * (1.0 - x)
    kl = k_wc * l0 if k_wc_length is None else k_wc_length
    r_fresh = lam_t * n_wall * l0 / (2.0 * math.pi)

    def residual(lam):
        fe = g * z0 * t0 * (lam - 1.0 / (alpha(lam) ** 2 * lam ** 5))
        fc = kl * (lam - c * lam_t) if x < 1.0 else 0.0
        return fe + fc - load * z0 * r_fresh * lam / lam_t

    lo, hi = 0.3, 2.0
    if not residual(lo) <= 0.0 <= residual(hi):
        raise ValueError(f"no wall stretch between {lo} and {hi} balances the load of "
                         f"{load:g} Pa at X/X0 = {x:g} (lam_t {lam_t:g})")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(mid) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi) / lam_t
