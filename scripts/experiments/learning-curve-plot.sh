#!/usr/bin/env bash
# The learning curves of `motiongen eval benchmark cmu-mocap --curve ... --json` runs as one figure:
# validation Euler error at 80, 400 and 1000 ms against training minutes, one line per run and horizon.
# usage: scripts/experiments/learning-curve-plot.sh OUT.png CURVE.json...
set -euo pipefail
out=${1:?usage: $0 OUT.png CURVE.json...}
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$work" "$@" <<'PY'
import json, sys
work, files = sys.argv[1], sys.argv[2:]
plots = []
for k, path in enumerate(files):
    j = json.load(open(path))
    c = j.get("learning_curve", j)
    frames = c["frames"]
    for h, label in ((1, "80 ms"), (9, "400 ms"), (24, "1000 ms")):
        i = frames.index(h)
        data = f"{work}/{k}_{h}.dat"
        with open(data, "w") as f:
            for p in c["points"]:
                f.write(f"{p['minutes']} {p['val_euler'][i]}\n")
        plots.append(f"'{data}' using 1:2 with linespoints lw 2 dt {k + 1} pt {k + 6} lc {h % 7} title '{c['name']}, {label}'")
with open(f"{work}/plot.gp", "w") as f:
    f.write("set terminal pngcairo noenhanced size 900,500 font 'sans,10'\n")
    f.write(f"set output '{work}/out.png'\n")
    f.write("set title 'CMU-Mocap benchmark: validation error (Euler, 6 actions) against training time'\n")
    f.write("set xlabel 'training minutes (one thread)'\nset ylabel 'Euler error'\nset key outside right\nset grid\n")
    f.write("plot " + ", ".join(plots) + "\n")
PY
gnuplot "$work/plot.gp"
mv "$work/out.png" "$out"
echo "wrote $out"
