#!/usr/bin/python3
"""Checks scripts/study_statistics.py against independent values: Student t quantiles from
printed tables, the t distribution's closed forms for 1 and 2 degrees of freedom, the normal
limit, the Wilson interval's closed form at k = 0 and a worked example, and a weighted line
fit on exact data. Usage: test_study_statistics.py SCRIPTS_DIR"""
import math
import sys

sys.path.insert(0, sys.argv[1])
from study_statistics import realisations_to_decide, t_quantile, t_two_sided, weighted_slope, wilson  # noqa: E402

failures = []


def close(name, got, want, tol):
    if not abs(got - want) <= tol:
        failures.append(f"{name}: got {got!r}, want {want!r} (tolerance {tol})")


# Two-sided 95 % and 99 % quantiles (tables of the t distribution, e.g. Abramowitz-Stegun 26.10).
for dof, q95, q99 in ((1, 12.706, 63.657), (2, 4.303, 9.925), (5, 2.571, 4.032), (19, 2.093, 2.861), (30, 2.042, 2.750)):
    close(f"t_0.975({dof})", t_quantile(0.975, dof), q95, 1.5e-3)
    close(f"t_0.995({dof})", t_quantile(0.995, dof), q99, 1.5e-3)
# Closed forms: dof 1 is Cauchy, P(|T| > t) = 1 - 2 atan(t) / pi; dof 2: 1 - t / sqrt(2 + t^2).
for t in (0.3, 1.0, 2.5, 7.0):
    close(f"p_1({t})", t_two_sided(t, 1), 1 - 2 * math.atan(t) / math.pi, 1e-12)
    close(f"p_2({t})", t_two_sided(t, 2), 1 - t / math.sqrt(2 + t * t), 1e-12)
# Large dof: the normal, P(|Z| > 1.959964) = 0.05.
close("p_1e6(1.96)", t_two_sided(1.959964, 10 ** 6), 0.05, 1e-5)
# Wilson: k = 0 gives [0, z^2 / (n + z^2)]; 15 of 20 gives [0.531, 0.888] (z = 1.96).
lo, hi = wilson(0, 20)
close("wilson(0, 20) low", lo, 0.0, 1e-15)
close("wilson(0, 20) high", hi, 1.959964 ** 2 / (20 + 1.959964 ** 2), 1e-12)
lo, hi = wilson(15, 20)
close("wilson(15, 20) low", lo, 0.5313, 5e-4)
close("wilson(15, 20) high", hi, 0.8881, 5e-4)
# Weighted line on exact data: slope 0.5, error from the weights alone (chi^2 = 0 < dof).
b, se, dof = weighted_slope([0, 1, 2, 3], [1.0, 1.5, 2.0, 2.5], [0.1, 0.1, 0.1, 0.1])
close("slope", b, 0.5, 1e-12)
close("slope error", se, 0.1 / math.sqrt(5.0), 1e-12)  # sigma / sqrt(sum (x - mean)^2)
if dof != 2:
    failures.append(f"dof: got {dof}, want 2")
# An interval of half-width 0.2 at n = 20 reaches 0.1 at n = 80.
if realisations_to_decide(20, 0.2, 0.1) != 80:
    failures.append(f"realisations_to_decide: got {realisations_to_decide(20, 0.2, 0.1)}, want 80")

for f in failures:
    print(f)
print("study_statistics: " + ("ok" if not failures else f"{len(failures)} failures"))
sys.exit(1 if failures else 0)
