"""Statistics of the study scripts (claims-table.py, source-study.py): the Student t
distribution (two-sided p-values and quantiles, from the regularised incomplete beta function),
the Wilson interval of a binomial fraction, a weighted line fit, and the realisations an
interval needs to exclude a value. Standard library only."""
import math


def _betacf(a, b, x):
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 400):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        de = d * c
        h *= de
        if abs(de - 1.0) < 1e-15:
            break
    return h


def betainc(a, b, x):
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
    front = math.exp(lbeta + a * math.log(x) + b * math.log(1 - x))
    if x < (a + 1) / (a + b + 2):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1 - x) / b


def t_two_sided(t, dof):
    """Two-sided p-value of Student's t with dof degrees of freedom."""
    return betainc(dof / 2.0, 0.5, dof / (dof + t * t))


def t_quantile(p, dof):
    """The t with P(T < t) = p (p > 0.5), by bisection."""
    lo, hi = 0.0, 1e3
    for _ in range(200):
        mid = (lo + hi) / 2
        if 1 - t_two_sided(mid, dof) / 2 < p:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def wilson(k, n, z=1.959964):
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def weighted_slope(x, y, err):
    """Weighted least-squares line y = a + b x: the slope b, its standard error (scaled up by
    sqrt(chi^2 / dof) when the scatter exceeds the errors) and the degrees of freedom."""
    w = [1.0 / e ** 2 for e in err]
    sw = sum(w)
    sx = sum(wi * xi for wi, xi in zip(w, x))
    sy = sum(wi * yi for wi, yi in zip(w, y))
    sxx = sum(wi * xi * xi for wi, xi in zip(w, x))
    sxy = sum(wi * xi * yi for wi, xi, yi in zip(w, x, y))
    det = sw * sxx - sx * sx
    b = (sw * sxy - sx * sy) / det
    a = (sy - b * sx) / sw
    dof = len(x) - 2
    chi2 = sum(wi * (yi - a - b * xi) ** 2 for wi, xi, yi in zip(w, x, y))
    return b, math.sqrt(sw / det * max(1.0, chi2 / dof)), dof


def realisations_to_decide(n, half_width, distance):
    """Realisations that shrink a 95 % interval of half-width `half_width` (at n) below
    `distance`, the interval width scaling as 1 / sqrt(n)."""
    if not (half_width > 0) or not (distance > 0):
        return None
    return int(math.ceil(n * (half_width / distance) ** 2))
