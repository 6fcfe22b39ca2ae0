#!/usr/bin/env python3
"""Wave height, wavelength and celerity at the gauges of sinusoidalWave against linear theory.

Reads postProcessing/gauges/*/surfaceElevation.dat (every start-time folder, in time order)
and constant/waveProperties' period, height and depth. For each gauge at x the window of
steady waves starts one period after the ramped front has passed, t >= x / c_g + (N + 1) T
(c_g the linear group speed, N the ramp periods), and holds a whole number of periods up to
the end of the record. In it:
  H_zc  the mean zero-up-crossing height (crest minus trough in each wave);
  H_1   twice the first-harmonic amplitude |2/(nT) sum eta e^{-i omega t} dt|;
  phase the first harmonic's phase, from which k = -d(phase)/dx between gauges (unwrapped
        with the estimate from the pair 2 / 2.25 m, a quarter wavelength apart), L = 2 pi / k
        and c = omega / k, each pair over the later gauge's window.
Plain Python (no numpy). Usage: gaugeAnalysis.py [case]
"""
import cmath
import glob
import math
import os
import re
import sys

case = sys.argv[1] if len(sys.argv) > 1 else "."
g = 9.81


def keyword(text, name):
    return float(re.search(r"\b" + name + r"\s+([-+0-9.eE]+)\s*;", text).group(1))


props = open(os.path.join(case, "constant/waveProperties")).read()
maker = props[props.index("waveMaker"):]
T, H, d = keyword(maker, "period"), keyword(maker, "height"), keyword(maker, "depth")
ramp = keyword(maker, "rampPeriods") if re.search(r"\brampPeriods\b", maker) else 3.0
omega = 2 * math.pi / T
k = omega / math.sqrt(g * d)
for _ in range(100):  # Newton on omega^2 = g k tanh(k d)
    f = g * k * math.tanh(k * d) - omega ** 2
    k -= f / (g * math.tanh(k * d) + g * k * d / math.cosh(k * d) ** 2)
L, c = 2 * math.pi / k, omega / k
cg = 0.5 * c * (1 + 2 * k * d / math.sinh(2 * k * d))

files = sorted(glob.glob(os.path.join(case, "postProcessing/gauges/*/surfaceElevation.dat")),
               key=lambda p: float(os.path.basename(os.path.dirname(p))))
if not files:
    sys.exit("gaugeAnalysis: no postProcessing/gauges/*/surfaceElevation.dat (run ispHMudFoam)")
xs, rows = None, []
for path in files:
    for line in open(path):
        if line.startswith("# time"):
            xs = [float(v) for v in re.findall(r"\b(?:z|eta)\(x=([-+0-9.eE]+)\)", line)]
        elif not line.startswith("#") and line.strip():
            row = [float(v) for v in line.split()]
            if not rows or row[0] > rows[-1][0]:
                rows.append(row)
times = [r[0] for r in rows]
tEnd = times[-1]


def window(x):
    start = x / cg + (ramp + 1) * T
    n = int((tEnd - start) / T)
    return (start, start + n * T) if n >= 2 else None


def series(j, t0, t1):
    return [(r[0], r[j + 1]) for r in rows if t0 <= r[0] <= t1 and not math.isnan(r[j + 1])]


def harmonic(data, t0, t1):
    """Twice the first-harmonic amplitude and its phase (trapezoidal rule)."""
    s = 0
    for (ta, ea), (tb, eb) in zip(data, data[1:]):
        s += 0.5 * (tb - ta) * (ea * cmath.exp(-1j * omega * ta) + eb * cmath.exp(-1j * omega * tb))
    a = 2 * s / (t1 - t0)
    return 2 * abs(a), cmath.phase(a)


def zeroCrossingHeight(data):
    mean = sum(e for _, e in data) / len(data)
    eta = [e - mean for _, e in data]
    ups = [i for i in range(1, len(eta)) if eta[i - 1] < 0 <= eta[i]]
    heights = [max(eta[a:b]) - min(eta[a:b]) for a, b in zip(ups, ups[1:])]
    return sum(heights) / len(heights) if heights else float("nan"), len(heights)


print(f"linear theory: T = {T} s, d = {d} m, H = {H} m: k = {k:.4f} rad/m, L = {L:.4f} m, "
      f"c = {c:.4f} m/s, c_g = {cg:.4f} m/s")
print("gauge x [m]  window [s]      waves  H_zc [m]  H_zc/H  H_1 [m]  H_1/H")
phases = {}
heights = []
for j, x in enumerate(xs):
    w = window(x)
    if not w:
        print(f"{x:10g}  no steady window before t = {tEnd:g} s")
        continue
    data = series(j, *w)
    Hzc, n = zeroCrossingHeight(data)
    H1, phase = harmonic(data, *w)
    phases[x] = phase
    if x >= 3 * d:  # beyond the paddle's evanescent modes
        heights.append((x, H1))
    print(f"{x:10g}  {w[0]:6.2f}-{w[1]:6.2f}  {n:5d}  {Hzc:.5f}   {Hzc / H:.3f}  {H1:.5f}  {H1 / H:.3f}")

# Damping: least-squares ln H_1 = ln H_0 - k_i x over the gauges 3 depths or more from the
# paddle; H_0 is the height the fit puts at the paddle.
if len(heights) >= 2:
    n = len(heights)
    mx = sum(x for x, _ in heights) / n
    my = sum(math.log(h) for _, h in heights) / n
    slope = sum((x - mx) * (math.log(h) - my) for x, h in heights) / sum(
        (x - mx) ** 2 for x, _ in heights)
    H0 = math.exp(my - slope * mx)
    print(f"damping fit over x = {heights[0][0]:g}-{heights[-1][0]:g} m: k_i = {-slope:.4f} 1/m, "
          f"H_0 = {H0:.5f} m = {H0 / H:.3f} H")

# Wavelength from the phase differences, each pair over the later gauge's window.
def pairPhase(x1, x2):
    w = window(max(x1, x2))
    p1 = harmonic(series(xs.index(x1), *w), *w)[1]
    p2 = harmonic(series(xs.index(x2), *w), *w)[1]
    return p1 - p2  # eta = cos(k x - omega t + c) projects on e^{-i omega t} with phase -(k x + c)


if 2.0 in xs and 2.25 in xs and window(2.25):
    kNear = pairPhase(2.0, 2.25) % (2 * math.pi) / 0.25
    print(f"pair 2-2.25 m: k = {kNear:.4f} rad/m, L = {2 * math.pi / kNear:.4f} m "
          f"({100 * (2 * math.pi / kNear / L - 1):+.2f}%)")
    for x1, x2 in [(2.0, 4.0), (4.0, 6.0), (2.0, 6.0), (2.0, 8.0)]:
        if x1 in xs and x2 in xs and window(x2):
            dx = x2 - x1
            raw = pairPhase(x1, x2)
            n = round((kNear * dx - raw) / (2 * math.pi))
            kk = (raw + 2 * math.pi * n) / dx
            print(f"pair {x1:g}-{x2:g} m: k = {kk:.4f} rad/m, L = {2 * math.pi / kk:.4f} m "
                  f"({100 * (2 * math.pi / kk / L - 1):+.2f}%), c = {omega / kk:.4f} m/s "
                  f"({100 * (k / kk - 1):+.2f}%)")
