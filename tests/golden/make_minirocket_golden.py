#!/usr/bin/python3
"""Independent reference for the MiniRocket transform (Dempster, Schmidt and
Webb, KDD 2021), written from the paper's description with numpy, not from the
C++ code: each kernel is built as nine explicit weights (-1, and 2 at three
positions), convolved with zero padding at each dilation over the sum of a
channel subset, biases are numpy.quantile of one example's output at the
levels (i * golden ratio) mod 1, features are proportions of positive values
(over the valid part for pairs with odd dilation index + kernel index).

Inputs are multiples of 1/64 so that every convolution output is exact in
float32 as in float64. Run with Debian's python3 + numpy:

  /usr/bin/python3 tests/golden/make_minirocket_golden.py > tests/golden/minirocket.json
"""
import itertools
import json

import numpy as np

KERNELS = list(itertools.combinations(range(9), 3))


def dilations(length, features=10000, max_dilations=32):
    per_kernel = features // 84
    true_max = min(per_kernel, max_dilations)
    multiplier = per_kernel / true_max
    max_exponent = max(0.0, np.log2(max(length - 1, 1) / 8))
    d, counts = np.unique(np.logspace(0, max_exponent, true_max, base=2).astype(np.int32), return_counts=True)
    per = (counts * multiplier).astype(np.int32)
    remainder = per_kernel - per.sum()
    i = 0
    while remainder > 0:
        per[i] += 1
        remainder -= 1
        i = (i + 1) % len(per)
    return [int(v) for v in d], [int(v) for v in per]


def conv(x, subset, dilation, kernel):
    s = x[subset].sum(axis=0).astype(np.float64)
    n = len(s)
    w = np.full(9, -1.0)
    w[list(kernel)] = 2.0
    out = np.zeros(n)
    for t in range(n):
        for j in range(9):
            u = t + (j - 4) * dilation
            if 0 <= u < n:
                out[t] += w[j] * s[u]
    return out


def series(channels, length, phase):
    t = np.arange(length)
    rows = [np.round(64 * np.sin(0.3 * (c + 1) * t + phase + c)) / 64 + (c % 2) * np.round(8 * t / length) / 8
            for c in range(channels)]
    return np.array(rows)


def main():
    features = 84 * 3
    channels, length = 3, 40
    examples = [series(channels, length, 0.0), series(channels, 31, 1.0)]
    x = series(channels, length, 0.5)
    short = series(channels, 20, 2.0)
    d, per = dilations(length, features)
    # Channel subsets and bias examples chosen by a fixed rule (the C++ fit
    # draws them at random; the test hands these in).
    subsets, example_of_pair = [], []
    for p in range(len(d) * 84):
        n = 1 + p % channels
        subsets.append(sorted({(p + 2 * k) % channels for k in range(n)}))
        example_of_pair.append(p % len(examples))
    phi = (np.sqrt(5) + 1) / 2
    total = sum(per) * 84
    q = [((i + 1) * phi) % 1 for i in range(total)]
    biases, f = [], 0
    for di, dil in enumerate(d):
        for k, kernel in enumerate(KERNELS):
            p = di * 84 + k
            c = conv(examples[example_of_pair[p]], subsets[p], dil, kernel)
            for _ in range(per[di]):
                biases.append(float(np.quantile(c, q[f])))
                f += 1

    def transform(s):
        out, f = [], 0
        for di, dil in enumerate(d):
            for k, kernel in enumerate(KERNELS):
                p = di * 84 + k
                c = conv(s, subsets[p], dil, kernel)
                pad = 4 * dil
                if (di + k) % 2 == 1 and len(c) - 2 * pad >= 1:
                    c = c[pad:len(c) - pad]
                for _ in range(per[di]):
                    out.append(float(np.mean(c > biases[f])))
                    f += 1
        return out

    lengths = [1, 9, 10, 40, 240, 1000]
    golden = {
        "features": features,
        "dilations_10000": {str(n): dilations(n) for n in lengths},
        "dilations": d,
        "features_per_dilation": per,
        "channel_subsets": subsets,
        "example_of_pair": example_of_pair,
        "examples": [e.tolist() for e in examples],
        "x": x.tolist(),
        "short": short.tolist(),
        "biases": biases,
        "x_features": transform(x),
        "short_features": transform(short),
        "quantiles_5": q[:5],
    }
    print(json.dumps(golden))


main()
