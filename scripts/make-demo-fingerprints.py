#!/usr/bin/env python3
"""Writes the bundled demo fingerprints (datasets/demo/*.fp): three made-up places and, for each,
queries seen from a turned robot with features dropped, added and jittered, as a real revisit
would. Deterministic (fixed seed). Standard library only.

Run from the repository root: python3 scripts/make-demo-fingerprints.py
"""
import math
import random

TWO_PI = 2 * math.pi
STEP = math.radians(20)  # one 'n' per 20 degrees of gap, as fp::FingerprintBuilder


def with_empty_space(features):
    """Inserts the 'n' features as fp::FingerprintBuilder does (u = 0.99 * min(1, gap / 90 deg))."""
    features = sorted(features, key=lambda f: f[1])
    out = []
    for i, (s, b, u, v) in enumerate(features):
        out.append((s, b, u, v))
        nxt = features[i + 1][1] if i + 1 < len(features) else features[0][1] + TWO_PI
        gap = nxt - b
        count = int(math.floor(gap / STEP + 1e-9))
        un = 0.99 * min(1.0, math.degrees(gap) / 90.0)
        for k in range(1, count + 1):
            out.append(("n", (b + gap * k / (count + 1)) % TWO_PI, un, gap))
    return sorted(out, key=lambda f: f[1])


def fmt(x):
    return repr(round(x, 6))


def line(fid, label, features):
    return "id=%s label=%s symbols=%s u=%s bearing=%s value=%s" % (
        fid, label, "".join(f[0] for f in features), ",".join(fmt(f[2]) for f in features),
        ",".join(fmt(f[1]) for f in features), ",".join(fmt(f[3]) for f in features))


def place(rng, n):
    pool = "ccccvvvvvfbAACEGGKM"
    return [(rng.choice(pool), rng.uniform(0, TWO_PI), rng.uniform(0.6, 0.99), 1.0) for _ in range(n)]


def revisit(rng, features):
    turn = rng.uniform(0, TWO_PI)
    seen = []
    for s, b, u, v in features:
        if rng.random() < 0.75 * u:  # uncertain features are missed more often
            seen.append((s, (b - turn + rng.gauss(0, 0.02)) % TWO_PI, u, v))
    for _ in range(rng.randint(0, 2)):  # something new in view
        seen.append((rng.choice("cvA"), rng.uniform(0, TWO_PI), 0.6, 1.0))
    return seen


def main():
    rng = random.Random(2004)
    places = {"office": place(rng, 14), "corridor": place(rng, 9), "lab": place(rng, 18)}
    refs = ["# demo reference fingerprints (made by scripts/make-demo-fingerprints.py)"]
    queries = ["# demo query fingerprints: revisits of the reference places"]
    for label, feats in places.items():
        refs.append(line("ref_" + label, label, with_empty_space(feats)))
        for k in range(3):
            queries.append(line("%s_%d" % (label, k + 1), label, with_empty_space(revisit(rng, feats))))
    open("datasets/demo/references.fp", "w").write("\n".join(refs) + "\n")
    open("datasets/demo/queries.fp", "w").write("\n".join(queries) + "\n")


if __name__ == "__main__":
    main()
