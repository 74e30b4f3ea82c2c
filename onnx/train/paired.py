"""Paired difference of two pvhpose eval.json files over the same frames: mean and its standard
error over the split's runs of 20 frames (frames within a run are not independent)."""
import json, sys, math
def rows(p):
    return {r["data"]: r for r in json.load(open(p))["rows"]}
a, b = rows(sys.argv[1]), rows(sys.argv[2])
for split in a:
    if split not in b: continue
    for key in ("per_frame_mm", "per_frame_lstm_mm"):
        x, y = a[split].get(key), b[split].get(key)
        if not x or not y or len(x) != len(y): continue
        d = [p - q for p, q in zip(x, y) if p is not None and q is not None]
        runs = [sum(d[i:i+20]) / len(d[i:i+20]) for i in range(0, len(d), 20)]
        m = sum(runs) / len(runs)
        se = math.sqrt(sum((r - m) ** 2 for r in runs) / (len(runs) - 1) / len(runs))
        print(f"{split} {key}: mean diff {m:+.2f} mm, SE {se:.2f} over {len(runs)} runs")
