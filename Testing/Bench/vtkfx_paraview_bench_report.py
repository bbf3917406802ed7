# /usr/bin/python3 vtkfx_paraview_bench_report.py OUT_DIR [RESOLUTION ...]: the plugin's scale
# rows. For each resolution (default 300 and 1000: 0.18M and 2M triangles) the bench scene of
# vtkfx_paraview_bench.py is drawn by pvbatch on one rank and by mpirun -np 2 pvbatch, in the
# ParaView environment; writes OUT_DIR/paraview.md (the table) and OUT_DIR/paraview.csv.
# Environment: VTKFX_SOURCE_DIR, VTKFX_BUILD_DIR (vtkfx-compare for the image differences).
import csv
import json
import os
import re
import subprocess
import sys

source = os.environ["VTKFX_SOURCE_DIR"]
build = os.environ["VTKFX_BUILD_DIR"]
out = sys.argv[1]
resolutions = [int(r) for r in sys.argv[2:]] or [300, 1000]
os.makedirs(out, exist_ok=True)
env = os.path.join(source, "Plugin", "Environment", "vtkfx-paraview-env.sh")
bench = os.path.join(source, "Testing", "Bench", "vtkfx_paraview_bench.py")
runs = {}
for resolution in resolutions:
    for ranks in (1, 2):
        prefix = os.path.join(out, "paraview_%d_np%d" % (resolution, ranks))
        command = ["timeout", "1800"] + (["mpirun", "-np", "2"] if ranks == 2 else []) + [
            "pvbatch", bench, prefix, str(resolution), "8"]
        subprocess.run([env, "run"] + command, check=True)
        with open(prefix + ".json") as f:
            runs[(resolution, ranks)] = json.load(f)


def difference(a, b):
    # vtkfx-compare's first line: "... max error E levels at ..., RMS R levels, N bad pixels"
    text = subprocess.run([os.path.join(build, "bin", "vtkfx-compare"), a, b, "--pixel-tolerance",
                           "0"], capture_output=True, text=True).stdout
    m = re.search(r"max error ([0-9.]+) levels.*RMS ([0-9.]+) levels, ([0-9]+) bad pixels", text)
    return (float(m.group(1)), float(m.group(2)), int(m.group(3))) if m else (None, None, None)


rows = []
for resolution in resolutions:
    one, two = runs[(resolution, 1)], runs[(resolution, 2)]
    for r1, r2 in zip(one["rows"], two["rows"]):
        effect = r1["effect"]
        prefix1 = os.path.join(out, "paraview_%d_np1.%s.png" % (resolution, effect.split()[0]))
        prefix2 = os.path.join(out, "paraview_%d_np2.%s.png" % (resolution, effect.split()[0]))
        err, rms, bad = difference(prefix1, prefix2)
        rows.append({"effect": effect, "triangles": one["triangles"],
                     "np1_plain_ms": r1["plain_ms"], "np1_effect_ms": r1["effect_ms"],
                     "np1_ratio": r1["ratio"], "np2_plain_ms": r2["plain_ms"],
                     "np2_effect_ms": r2["effect_ms"], "np2_ratio": r2["ratio"],
                     "np2_vs_np1_max_levels": err, "np2_vs_np1_rms": rms,
                     "np2_vs_np1_pixels": bad})
with open(os.path.join(out, "paraview.csv"), "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    writer.writeheader()
    writer.writerows(rows)
size = runs[(resolutions[0], 1)]["size"]
with open(os.path.join(out, "paraview.md"), "w") as f:
    f.write("# ParaView plugin: scale rows\n\n")
    f.write("pvbatch on one rank and mpirun -np 2 pvbatch, %dx%d, ParaView's default light kit "
            "and depth peeling; median of %d frames, plain and effect frames interleaved; the "
            "ratio is the effect's frame time over ParaView's plain Surface (the same "
            "opacity). The difference is the -np 2 picture against the -np 1 picture, 8-bit "
            "levels.\n\n" % (size[0], size[1], runs[(resolutions[0], 1)]["frames"]))
    f.write("| effect | triangles | -np 1 plain ms | -np 1 effect ms | -np 1 ratio | -np 2 plain "
            "ms | -np 2 effect ms | -np 2 ratio | -np 2 vs -np 1: max, RMS, pixels |\n")
    f.write("|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| %s | %d | %.0f | %.0f | %.2fx | %.0f | %.0f | %.2fx | %s, %s, %s |\n" % (
            r["effect"], r["triangles"], r["np1_plain_ms"], r["np1_effect_ms"], r["np1_ratio"],
            r["np2_plain_ms"], r["np2_effect_ms"], r["np2_ratio"], r["np2_vs_np1_max_levels"],
            r["np2_vs_np1_rms"], r["np2_vs_np1_pixels"]))
print("vtkfx: ParaView scale rows in %s" % os.path.join(out, "paraview.md"))
