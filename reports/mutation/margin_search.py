#!/usr/bin/env python3
"""Directed search for step 1* inputs that tell its double-ulp margins apart (issue 7, BM-2).

Step 1* (core/include/sams/detail/braking_model_impl.hpp, braking_model_interval) evaluates each
bound in double with a chain of outward steps (4 ulps on u, 4 on tau, 1 on tau + latency, 1 after
each product) and then rounds it outward to float32. Removing one step, or turning it inward, moves
a double bound by a few units of 2^-52, and the final rounding to float32 (2^-23) hides that unless
the exact BM lies within those few double ulps of a float32 value, on the side the step protects.
Random inputs land there about once in 2^26 to 2^29, so the mutation run found these mutants alive
and the tests never failed on them.

This script builds such inputs on purpose, for one velocity point (v, w) per case:
  latency  tau = s_1 / v_1 (one measurement, speed below v_1) is tiny against the latency, so the
           time tau + latency sits next to a double; s_1 is then tuned float by float until
           v (tau + latency) lands within a double ulp of a float32 value;
  steep    a table whose second segment is steep, and a speed one float above v_1: tau changes by
           ~2^23 times the relative change of u there, so a step on u that goes the wrong way moves
           the bound by far more than a float32 ulp;
  phase    the worst rounding phases on purpose: a time x = latency + n ulp whose product with v
           rounds down by almost half an ulp, then tau placed so that the exact BM lies in the
           sliver between the mutant's bound and the next float32 value.
Each candidate is evaluated by an emulation of braking_model_interval<float> in Python doubles
(the same operations in the same order; IEEE double, round to nearest) for the unmutated code and
for each mutant, against BM evaluated at 60 decimal digits. The unmutated code must always hold
(it is reported if not: that would be a core bug); a case kills a mutant when the mutant's box
misses BM. The emulation only finds the inputs: properties/bm_props.cpp pins them and judges the
real float32 core against the MPFR oracle, and `mutate.py run --ids ... --rerun` confirms the kills.

  python3 reports/mutation/margin_search.py            # the cases, as C++ initialisers
  python3 reports/mutation/margin_search.py --stats    # how many candidates kill each mutant
"""
import argparse
import decimal
import math
import random
import struct
from decimal import Decimal as Dec

decimal.getcontext().prec = 60
EPS = 2.0 ** -52
BM = "core/include/sams/detail/braking_model_impl.hpp"
SC = "core/include/sams/scalar.hpp"

# mutate.py id -> (statement of braking_model_interval, variant)
MUTANTS = {
    f"{BM}:200:24:call.swap": ("tau_lo", "outer_inward"),
    f"{BM}:200:67:call.swap": ("tau_lo", "u_inward"),
    f"{BM}:200:81:constant.to_one": ("tau_lo", "u_k1"),
    f"{BM}:200:86:constant.to_one": ("tau_lo", "outer_k1"),
    f"{BM}:201:24:call.swap": ("tau_hi", "outer_inward"),
    f"{BM}:201:65:call.swap": ("tau_hi", "u_inward"),
    f"{BM}:201:77:constant.to_one": ("tau_hi", "u_k1"),
    f"{BM}:201:82:constant.to_one": ("tau_hi", "outer_k1"),
    f"{BM}:202:25:call.swap": ("time_lo", "inward"),
    f"{BM}:202:54:constant.one_to_zero": ("time_lo", "k0"),
    f"{BM}:203:25:call.swap": ("time_hi", "inward"),
    f"{BM}:203:52:constant.one_to_zero": ("time_hi", "k0"),
    f"{BM}:209:22:call.swap": ("s_lo", "inward"),
    f"{BM}:209:33:call.swap": ("s_lo", "swap"),
    f"{BM}:209:51:constant.one_to_zero": ("s_lo", "k0"),
    f"{BM}:210:22:call.swap": ("s_hi", "inward"),
    f"{BM}:210:31:call.swap": ("s_hi", "swap"),
    f"{BM}:210:49:constant.one_to_zero": ("s_hi", "k0"),
    f"{BM}:211:22:call.swap": ("a_lo", "inward"),
    f"{BM}:211:33:call.swap": ("a_lo", "swap"),
    f"{BM}:211:51:constant.one_to_zero": ("a_lo", "k0"),
    f"{BM}:212:22:call.swap": ("a_hi", "inward"),
    f"{BM}:212:31:call.swap": ("a_hi", "swap"),
    f"{BM}:212:49:constant.one_to_zero": ("a_hi", "k0"),
    f"{SC}:47:14:call.drop": ("widen_up", "no_abs"),
    f"{SC}:53:14:call.drop": ("widen_down", "no_abs"),
}


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def f32_step(x, up):
    """The float32 neighbour of float32 x towards +inf (up) or -inf."""
    if x == 0.0:
        return f32(2.0 ** -149 if up else -2.0 ** -149)
    b = struct.unpack("I", struct.pack("f", x))[0]
    b += 1 if (x > 0) == up else -1
    return struct.unpack("f", struct.pack("I", b))[0]


def round_down(x):
    r = f32(x)
    return f32_step(r, False) if r > x else r


def round_up(x):
    r = f32(x)
    return f32_step(r, True) if r < x else r


def min_of(a, b):
    return b if b < a else a


def max_of(a, b):
    return b if a < b else a


class Step1:
    """braking_model_interval<float> for a point box, with at most one mutant applied."""

    def __init__(self, mutant=None):
        self.stmt, self.variant = MUTANTS[mutant] if mutant else (None, None)

    def widen_up(self, x, k):
        if self.stmt == "widen_up":
            return x + x * (k * EPS)
        return x + abs(x) * (k * EPS)

    def widen_down(self, x, k):
        if self.stmt == "widen_down":
            return x - x * (k * EPS)
        return x - abs(x) * (k * EPS)

    def outward(self, stmt, x, k, up):
        """widen_up / widen_down of one statement, as the mutant has it."""
        if self.stmt == stmt:
            if self.variant == "k0":
                k = 0
            elif self.variant == "inward":
                up = not up
        return self.widen_up(x, k) if up else self.widen_down(x, k)

    @staticmethod
    def tau(u, table):
        v1, s1 = table[0]
        if u <= v1:
            return s1 / v1
        for (lo_v, lo_s), (hi_v, hi_s) in zip(table, table[1:]):
            if u <= hi_v:
                f = max_of(0.0, min_of(1.0, (u - lo_v) / (hi_v - lo_v)))
                return (lo_s + (hi_s - lo_s) * f) / u
        last_v, last_s = table[-1]
        ratio = u / last_v
        return (last_s / last_v) * (ratio * ratio)

    def tau_bound(self, stmt, u, table, up):
        u_up, u_k, t_up, t_k = up, 4, up, 4
        if self.stmt == stmt:
            if self.variant == "u_inward":
                u_up = not up
            elif self.variant == "u_k1":
                u_k = 1
            elif self.variant == "outer_inward":
                t_up = not up
            elif self.variant == "outer_k1":
                t_k = 1
        uu = self.widen_up(u, u_k) if u_up else self.widen_down(u, u_k)
        t = self.tau(uu, table)
        return self.widen_up(t, t_k) if t_up else self.widen_down(t, t_k)

    def pick(self, stmt, a, b, lo):
        if self.stmt == stmt and self.variant == "swap":
            lo = not lo
        return min_of(a, b) if lo else max_of(a, b)

    def box(self, table, latency, v, w, radius):
        u = math.sqrt(v * v + (radius * w) * (radius * w))
        tau_lo = self.tau_bound("tau_lo", u, table, False)
        tau_hi = self.tau_bound("tau_hi", u, table, True)
        time_lo = self.outward("time_lo", tau_lo + latency, 1, False)
        time_hi = self.outward("time_hi", tau_hi + latency, 1, True)
        s_a, s_b, a_a, a_b = v * time_lo, v * time_hi, w * time_lo, w * time_hi
        s_lo = self.outward("s_lo", self.pick("s_lo", s_a, s_b, True), 1, False)
        s_hi = self.outward("s_hi", self.pick("s_hi", s_a, s_b, False), 1, True)
        a_lo = self.outward("a_lo", self.pick("a_lo", a_a, a_b, True), 1, False)
        a_hi = self.outward("a_hi", self.pick("a_hi", a_a, a_b, False), 1, True)
        return round_down(s_lo), round_up(s_hi), round_down(a_lo), round_up(a_hi)


def exact_bm(table, latency, v, w, radius):
    """BM(v, w) of SPEC §2 at 60 digits."""
    T = [(Dec(a), Dec(b)) for a, b in table]
    u = (Dec(v) ** 2 + (Dec(radius) * Dec(w)) ** 2).sqrt()
    if u <= T[0][0]:
        tau = T[0][1] / T[0][0]
    else:
        for (lo_v, lo_s), (hi_v, hi_s) in zip(T, T[1:]):
            if u <= hi_v:
                tau = (lo_s + (hi_s - lo_s) * (u - lo_v) / (hi_v - lo_v)) / u
                break
        else:
            tau = T[-1][1] * u * u / T[-1][0] ** 3
    t = tau + Dec(latency)
    return t * Dec(v), t * Dec(w)


def contains(bounds, s, a):
    s_lo, s_hi, a_lo, a_hi = (Dec(x) for x in bounds)
    return s_lo <= s <= s_hi and a_lo <= a <= a_hi


def judge(case, mutants):
    """None when the unmutated emulation misses BM (a core bug), else the mutants the case kills."""
    s, a = exact_bm(*case)
    if not contains(Step1().box(*case), s, a):
        return None
    return [m for m in mutants if not contains(Step1(m).box(*case), s, a)]


def in_domain(table, latency, v, w, radius):
    vs = [p[0] for p in table]
    ss = [p[1] for p in table]
    if not all(0 < x <= 30 for x in vs) or any(b <= a for a, b in zip(vs, vs[1:])):
        return False
    if not all(0 < x <= 1000 for x in ss) or not 0 <= latency <= 10:
        return False
    slopes = [ss[0] / vs[0]] + [(s2 - s1) / (v2 - v1) for (v1, s1), (v2, s2) in zip(table, table[1:])]
    if any(b < a for a, b in zip(slopes, slopes[1:])):
        return False
    u = math.sqrt(v * v + (radius * w) ** 2)
    return abs(v) <= 30 and abs(w) <= 20 and u <= 1.5 * vs[-1]


def point_case(table, latency, x, on_w):
    """(v, w) = (x, 0) or (0, x); the footprint radius is 1, so u = |x| exactly."""
    return (tuple(table), latency, 0.0 if on_w else x, x if on_w else 0.0, 1.0)


def latency_family(rng):
    latency = f32(rng.uniform(0.25, 10.0))
    x = f32(rng.choice((-1, 1)) * rng.uniform(0.3, 4.0))
    v1 = f32(rng.uniform(max(abs(x), 0.5), 30.0))
    tau0 = latency * 2.0 ** -rng.randint(26, 50)
    target = Dec(f32(float(Dec(x) * (Dec(latency) + Dec(tau0)))))  # a float32 next to BM
    s1 = f32(float((target / Dec(x) - Dec(latency)) * Dec(v1)))
    if s1 <= 0:
        return
    for d in range(-60, 61):
        s = s1
        for _ in range(abs(d)):
            s = f32_step(s, d > 0)
        yield point_case([(v1, s)], latency, x, rng.random() < 0.5)


def steep_family(rng):
    v1 = f32(rng.uniform(0.5, 8.0))
    s1 = f32(v1 * 2.0 ** -rng.randint(5, 40))
    v2 = f32(v1 * rng.uniform(1.1, 3))
    s2 = f32(rng.uniform(s1 * v2 / v1 * 1.01, 1000.0))
    latency = rng.choice((0.0, f32(rng.uniform(0, 1e-3))))
    on_w, sign, x = rng.random() < 0.5, rng.choice((-1, 1)), v1
    for _ in range(80):
        x = f32_step(x, True)
        yield point_case([(v1, s1), (v2, s2)], latency, sign * x, on_w)


def phase_family(rng, draws=200):
    # latency L and |x| with mantissas chosen so that one lost half-ulp is not made good by the
    # next step (see the module comment). Most draws have no such phase; a cheap test in doubles
    # keeps only the times t = L + n ulp (the double that tau + L rounds to) where a bound without
    # one step passes the extreme BM that rounds to t: x (t + ulp(t) / 2) above, or
    # x (t - ulp_below(t) / 2) below. tau is then placed between that BM and the bound.
    for _ in range(draws):
        upper = rng.random() < 0.5
        tight = upper and rng.random() < 0.5
        latency = f32((rng.uniform(1.0, 1.1) if tight else rng.uniform(1.0, 2.0)) * 2.0 ** rng.randint(-2, 3))
        x = f32((rng.uniform(1.3, 1.5) if tight else rng.uniform(1.0, 2.0)) * 2.0 ** rng.randint(-3, 1))
        if latency > 10:
            continue
        product = Dec(x) * Dec(latency)
        boundary = Dec(round_up(float(product)))
        if boundary <= product:
            boundary = Dec(f32_step(float(boundary), True))
        ulp = math.ulp(latency)
        n0 = int((boundary - product) / (Dec(x) * Dec(ulp)))
        for n in range(max(1, n0 - 12), n0 + 13):
            t = latency + n * ulp
            if upper:
                extreme = Dec(x) * (Dec(t) + Dec(math.ulp(t)) / 2)
                bound = min(round_up(x * (t + t * EPS)), round_up((x * t) + (x * t) * EPS))
                if Dec(bound) >= extreme:
                    continue
                lo, hi = Dec(bound) / Dec(x) - Dec(latency), Dec(t) + Dec(math.ulp(t)) / 2 - Dec(latency)
            else:
                extreme = Dec(x) * (Dec(t) - Dec(t - math.nextafter(t, 0.0)) / 2)
                bound = max(round_down(x * (t - t * EPS)), round_down((x * t) - (x * t) * EPS))
                if Dec(bound) <= extreme:
                    continue
                lo, hi = extreme / Dec(x) - Dec(latency), Dec(bound) / Dec(x) - Dec(latency)
            on_w = rng.random() < 0.5
            for _ in range(10):
                v1 = f32(rng.uniform(x, 30.0))
                s1 = f32(float((lo + hi) / 2 * Dec(v1)))
                for d in range(-8, 9):
                    s = s1
                    for _ in range(abs(d)):
                        s = f32_step(s, d > 0)
                    yield point_case([(v1, s)], latency, x, on_w)


def tau_family(rng):
    # tau dominant and the latency only a fine adjustment: first a speed (or s_1) for which BM
    # without latency lies just below a float32 value F (within 2^-32 relative), then the latency
    # tuned float by float so that BM crosses F in steps of about 2^-56 F. The margins on u and
    # tau (4 ulps each) then decide the side of F, which the latency family cannot reach.
    interp = rng.random() < 0.5
    v1 = f32(rng.uniform(0.5, 20.0))
    if interp:
        s1 = f32(rng.uniform(0.05, 2.0) * v1)
        v2 = f32(v1 * rng.uniform(1.2, 1.5))
        s2 = f32(rng.uniform(s1 * v2 / v1 * 1.05, min(1000.0, s1 * v2 / v1 * 20)))
        table = [(v1, s1), (v2, s2)]
    else:
        table = [(v1, f32(rng.uniform(0.05, 2.0) * v1))]
    sign = rng.choice((-1, 1))
    on_w = rng.random() < 0.5
    x = f32(rng.uniform(v1 * 1.01, table[-1][0]) if interp else rng.uniform(0.3, v1))
    # with a turn rate as well, u = sqrt(v^2 + w^2) is irrational and its rounding (the 4 ulps
    # on u) enters; the speed x is then the one stepped
    turn = f32(rng.uniform(0.1, 0.5) * x) if interp and rng.random() < 0.5 else 0.0
    for _ in range(3000):
        if interp:
            x = f32_step(x, True)
            if x >= table[-1][0]:
                return
        else:
            s1 = f32_step(table[0][1], True)
            table = [(v1, s1)]
        q = abs(exact_bm(table, 0.0, x, turn, 1.0)[0])
        boundary = Dec(round_up(float(q)))
        if boundary <= q:
            boundary = Dec(f32_step(float(boundary), True))
        if (boundary - q) / boundary > Dec(2) ** -32:
            continue
        target = f32(float((boundary - q) / Dec(x)))
        for d in range(-40, 41):
            latency = target
            for _ in range(abs(d)):
                latency = f32_step(latency, d > 0)
            if latency <= 0:
                continue
            if turn:
                yield (tuple(table), latency, sign * x, turn, 1.0)
            else:
                yield point_case(table, latency, sign * x, on_w)
        return


FAMILIES = {"latency": latency_family, "steep": steep_family, "phase": phase_family, "tau": tau_family}


def search(seed, rounds, per_mutant):
    rng = random.Random(seed)
    found = {m: [] for m in MUTANTS}
    stats = {m: 0 for m in MUTANTS}
    core_faults = []
    evaluated = 0
    for _ in range(rounds):
        for name, family in FAMILIES.items():
            for case in family(rng):
                if not in_domain(*case):
                    continue
                evaluated += 1
                killed = judge(case, MUTANTS)
                if killed is None:
                    core_faults.append(case)
                    continue
                for m in killed:
                    stats[m] += 1
                    if len(found[m]) < per_mutant:
                        found[m].append((name, case))
        if all(len(c) >= per_mutant for c in found.values()):
            break
    return found, stats, core_faults, evaluated


def hexf(x):
    """A float32 value as a C++ hexadecimal float literal (exact, short)."""
    if x == 0:
        return "0.0f"
    mant, exp = float(x).hex().split("p")
    return f"{mant.rstrip('0').rstrip('.')}p{exp}f"


def cxx(case, name, ids):
    table, latency, v, w, radius = case
    t = ", ".join(f"{{{hexf(a)}, {hexf(b)}}}" for a, b in table)
    return f"    {{{{{t}}}, {hexf(latency)}, {hexf(v)}, {hexf(w)}, \"{name}\"}},  // {', '.join(ids)}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rounds", type=int, default=4000)
    ap.add_argument("--per-mutant", type=int, default=1)
    ap.add_argument("--stats", action="store_true")
    args = ap.parse_args()
    found, stats, faults, evaluated = search(args.seed, args.rounds, args.per_mutant)
    for c in faults:
        print("CORE MISSES BM:", c)
    if args.stats:
        print(f"{evaluated} cases evaluated")
        for m in MUTANTS:
            print(f"{stats[m]:8d}  {m}")
        return
    # one case per mutant, merging the cases that kill several
    cases = {}
    for m, hits in found.items():
        for name, case in hits:
            cases.setdefault((name, case), []).append(m.split("/")[-1])
    for (name, case), ids in cases.items():
        print(cxx(case, name, ids))
    alive = [m for m, hits in found.items() if not hits]
    if alive:
        print("// no case found for: " + ", ".join(alive))


if __name__ == "__main__":
    main()
