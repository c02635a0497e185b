#!/usr/bin/python3
"""scripts/plot as CI runs it: short two- and three-joint scenarios, every
figure checked for existence, size and pixel dimensions; a malformed or
foreign CSV must exit 2."""
import os
import struct
import subprocess
import sys
import tempfile

import matplotlib.image
import numpy as np

elbench, root = sys.argv[1], sys.argv[2]
plot = os.path.join(root, "scripts", "plot")
FIGURES = ["angles", "errors", "velocity_errors", "torques", "adaptive_estimates"]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    return struct.unpack(">II", head[16:24])


def check_figures(figs, svg=True, height=650, adaptive_laws=4):
    for name in FIGURES:
        png = os.path.join(figs, name + ".png")
        check(os.path.exists(png), f"{name}.png exists")
        if os.path.exists(png):
            check(os.path.getsize(png) > 20000, f"{name}.png is a real picture ({os.path.getsize(png)} bytes)")
            # One panel per adaptive law (proposed, ablf, asmc, slotine_li), not per joint: 160 px each past three.
            want = 650 + 160 * max(0, adaptive_laws - 3) if name == "adaptive_estimates" else height
            check(png_size(png) == (1000, want), f"{name}.png is 1000x{want} (got {png_size(png)})")
            # Nothing drawn at the picture's left and right edges: a legend wider than the figure was
            # clipped there (long verdicts in seven columns).
            pixels = matplotlib.image.imread(png)[:, :, :3]
            edges = np.concatenate([pixels[:, :3], pixels[:, -3:]], axis=1)
            check(edges.min() > 0.95, f"{name}.png: nothing clipped at its left or right edge")
        if svg:
            check(os.path.exists(os.path.join(figs, name + ".svg")), f"{name}.svg exists")


with tempfile.TemporaryDirectory() as tmp:
    csv, figs = os.path.join(tmp, "csv"), os.path.join(tmp, "figs")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "pick_place.yaml"), "--quiet", "--csv", csv,
                    "--set", "simulation.duration=4", "--set", "metrics.window=[1,4]",
                    "--set", "payloads.0.attach=1", "--set", "payloads.0.detach=3"], check=True)
    r = subprocess.run([plot, csv, figs, "--svg"], capture_output=True, text=True)
    check(r.returncode == 0, f"plot exits 0 ({r.stderr.strip()})")
    check_figures(figs)

    # The same run's traces as .npy (run --npy; python.module checks their columns against the CSV's):
    # the same figures; an infeasible run's empty .npy is left out as its empty CSV is.
    npy, figsn = os.path.join(tmp, "npy"), os.path.join(tmp, "figsn")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "pick_place.yaml"), "--quiet", "--npy", npy,
                    "--set", "simulation.duration=4", "--set", "metrics.window=[1,4]",
                    "--set", "payloads.0.attach=1", "--set", "payloads.0.detach=3"], check=True)
    r = subprocess.run([plot, npy, figsn], capture_output=True, text=True)
    check(r.returncode == 0, f"plot exits 0 on an --npy folder ({r.stderr.strip()})")
    check_figures(figsn, svg=False)
    npyi = os.path.join(tmp, "npyi")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "pick_place.yaml"), "--quiet", "--npy", npyi,
                    "--controllers", "funnel,proposed", "--set", "controllers.funnel.psi0=[100,50]",
                    "--set", "simulation.duration=2", "--set", "metrics.window=[0,2]"], check=True)
    r = subprocess.run([plot, npyi, os.path.join(tmp, "figsni")], capture_output=True, text=True)
    check(r.returncode == 0 and "funnel never started (infeasible" in r.stderr,
          f"an infeasible run's empty .npy is left out ({r.returncode}: {r.stderr.strip()})")
    with open(os.path.join(npyi, "proposed.npy"), "r+b") as f:
        f.truncate(200)
    r = subprocess.run([plot, npyi, os.path.join(tmp, "figsni")], capture_output=True, text=True)
    check(r.returncode == 2 and "proposed.npy" in r.stderr, f"a damaged .npy: exit 2, named ({r.stderr.strip()[-200:]})")

    # Long legend entries (laws that leave the bound carry their verdict, "cbf_qp (violated at 28.57 s (j2))"):
    # the legend takes the rows it needs inside the picture (seven columns of them ran off both edges).
    csvl, figsl = os.path.join(tmp, "csvl"), os.path.join(tmp, "figsl")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "pick_place.yaml"), "--quiet", "--csv", csvl,
                    "--set", "simulation.duration=30", "--set", "metrics.window=[20,30]"], check=True)
    r = subprocess.run([plot, csvl, figsl], capture_output=True, text=True)
    check(r.returncode == 0, f"plot exits 0 on a run whose laws leave the bound ({r.stderr.strip()})")
    check_figures(figsl, svg=False)

    # Three joints: one row per joint, from the same script.
    csv3, figs3 = os.path.join(tmp, "csv3"), os.path.join(tmp, "figs3")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "three_link_pick_place.yaml"), "--quiet",
                    "--csv", csv3, "--set", "simulation.duration=4", "--set", "metrics.window=[0,4]"], check=True)
    r = subprocess.run([plot, csv3, figs3], capture_output=True, text=True)
    check(r.returncode == 0, f"plot exits 0 on three_link_pick_place ({r.stderr.strip()})")
    check_figures(figs3, svg=False)

    # Six joints (the PUMA 560): one panel per joint, 160 px each past three.
    csv6, figs6 = os.path.join(tmp, "csv6"), os.path.join(tmp, "figs6")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "puma560_pick_place.yaml"), "--quiet", "--csv", csv6,
                    "--controllers", "proposed,computed_torque", "--set", "simulation.duration=3",
                    "--set", "metrics.window=[1,3]"], check=True, stderr=subprocess.DEVNULL)
    r = subprocess.run([plot, csv6, figs6], capture_output=True, text=True)
    check(r.returncode == 0, f"plot exits 0 on puma560_pick_place ({r.stderr.strip()})")
    check_figures(figs6, svg=False, height=650 + 3 * 160, adaptive_laws=1)

    # An infeasible run has a header-only trace: it is named and left out, the others drawn.
    csvi, figsi = os.path.join(tmp, "csvi"), os.path.join(tmp, "figsi")
    subprocess.run([elbench, "run", os.path.join(root, "configs", "pick_place.yaml"), "--quiet", "--csv", csvi,
                    "--controllers", "funnel,proposed", "--set", "controllers.funnel.psi0=[100,50]",
                    "--set", "simulation.duration=2", "--set", "metrics.window=[0,2]"], check=True)
    r = subprocess.run([plot, csvi, figsi], capture_output=True, text=True)
    check(r.returncode == 0 and "funnel never started (infeasible" in r.stderr,
          f"an infeasible run is left out, not an error ({r.returncode}: {r.stderr.strip()})")
    check_figures(figsi, svg=False, adaptive_laws=1)
    os.remove(os.path.join(csvi, "summary.json"))  # without the outcome, an empty trace is an error
    r = subprocess.run([plot, csvi, figsi], capture_output=True, text=True)
    check(r.returncode == 2 and "no rows" in r.stderr, f"an empty trace of unknown outcome: exit 2 ({r.stderr.strip()})")

    bad = os.path.join(tmp, "bad")
    os.makedirs(bad)
    with open(os.path.join(bad, "proposed.csv"), "w") as f:
        f.write("t,q1,q2,q3,q_ref1,q_ref2,q_ref3,e1,e2,e3,ed1,ed2,ed3,b1,b2,b3,tau1,tau2,tau3\n0,1,2,3\n")
    r = subprocess.run([plot, bad, os.path.join(tmp, "out")], capture_output=True, text=True)
    check(r.returncode == 2 and r.stderr.count("\n") == 1 and "proposed.csv" in r.stderr,
          f"malformed CSV: exit 2 with one line ({r.returncode}: {r.stderr.strip()})")
    r = subprocess.run([plot, os.path.join(tmp, "missing"), os.path.join(tmp, "out")], capture_output=True, text=True)
    check(r.returncode == 2 and "no such directory" in r.stderr, f"missing directory: exit 2 ({r.stderr.strip()})")
    with open(os.path.join(bad, "proposed.csv"), "w") as f:
        f.write("time,angle\n0,1\n")
    r = subprocess.run([plot, bad, os.path.join(tmp, "out")], capture_output=True, text=True)
    check(r.returncode == 2 and "not an elbench trace" in r.stderr, f"foreign CSV: exit 2 ({r.stderr.strip()})")
    with open(os.path.join(bad, "proposed.csv"), "w") as f:  # the old two-joint header, qd for the reference
        f.write("t,q1,q2,qd1,qd2,e1,e2,ed1,ed2,b1,b2,tau1,tau2\n" + ",".join(["0"] * 13) + "\n")
    r = subprocess.run([plot, bad, os.path.join(tmp, "out")], capture_output=True, text=True)
    check(r.returncode == 2 and "not an elbench trace" in r.stderr, f"old-format CSV: exit 2 ({r.stderr.strip()})")
    with open(os.path.join(bad, "proposed.csv"), "w") as f:  # groups of unequal size
        f.write("t,q1,q2,q_ref1,q_ref2,e1,e2,ed1,ed2,b1,b2,tau1,tau2,tau3\n" + ",".join(["0"] * 14) + "\n")
    r = subprocess.run([plot, bad, os.path.join(tmp, "out")], capture_output=True, text=True)
    check(r.returncode == 2 and "not an elbench trace" in r.stderr, f"ragged joint groups: exit 2 ({r.stderr.strip()})")

    # A sweep's figures.
    sweep = os.path.join(tmp, "sweep")
    subprocess.run([elbench, "sweep", os.path.join(root, "test", "data", "sweep_small.yaml"), "--out", sweep, "--quiet"],
                   check=True)
    r = subprocess.run([plot, "--sweep", sweep, figs], capture_output=True, text=True)
    check(r.returncode == 0, f"plot --sweep exits 0 ({r.stderr.strip()})")
    for name in ["sweep_errors", "sweep_bound"]:
        png = os.path.join(figs, name + ".png")
        check(os.path.exists(png) and png_size(png) == (1000, 650) and os.path.getsize(png) > 20000,
              f"{name}.png exists, 1000x650, > 20 kB")
    # A sweep folder whose files were not all committed (runs.csv newer than meta.json) is refused.
    with open(os.path.join(sweep, "runs.csv"), "a") as f:
        f.write("\n")
    r = subprocess.run([plot, "--sweep", sweep, os.path.join(tmp, "out3")], capture_output=True, text=True)
    check(r.returncode == 2 and "does not match meta.json" in r.stderr,
          f"--sweep on a half-written sweep: exit 2 ({r.stderr.strip()})")
    r = subprocess.run([plot, "--sweep", csv, os.path.join(tmp, "out2")], capture_output=True, text=True)
    check(r.returncode == 2 and "not an elbench sweep" in r.stderr, f"--sweep on a run's traces: exit 2 ({r.stderr.strip()})")

    # elbench break --json, drawn: a short search of pd_gravity's breaking bound.
    found = os.path.join(tmp, "break.json")
    subprocess.run([elbench, "break", os.path.join(root, "configs", "pick_place.yaml"), "--axis", "bounds.rho_ss_deg",
                    "--from", "30", "--to", "0.5", "--controllers", "pd_gravity", "--replicas", "2", "--steps", "2",
                    "--set", "simulation.duration=80", "--set", "metrics.window=[20,80]", "--json", found, "--quiet"],
                   check=True)
    r = subprocess.run([plot, "--break", found, figs], capture_output=True, text=True)
    png = os.path.join(figs, "breaking_points.png")
    check(r.returncode == 0 and os.path.exists(png) and png_size(png) == (1000, 650) and os.path.getsize(png) > 20000,
          f"plot --break writes breaking_points.png, 1000x650, > 20 kB ({r.stderr.strip()})")
    r = subprocess.run([plot, "--break", os.path.join(sweep, "summary.json"), figs], capture_output=True, text=True)
    check(r.returncode == 2 and "not an elbench break file" in r.stderr, f"--break on a sweep summary: exit 2 ({r.stderr.strip()})")

    # elbench tune's best-cost curve, from a real (tiny) tune's journals.
    tuned = os.path.join(tmp, "tune")
    subprocess.run([elbench, "tune", os.path.join(root, "test", "data", "tune_small.yaml"), "--budget", "24",
                    "--out", tuned, "--quiet"], check=True)
    curve = os.path.join(tmp, "best_cost.png")
    r = subprocess.run([os.path.join(root, "scripts", "plot-tune"), tuned, curve], capture_output=True, text=True)
    check(r.returncode == 0 and os.path.exists(curve) and png_size(curve) == (1000, 600) and os.path.getsize(curve) > 20000,
          f"plot-tune writes the best-cost curve, 1000x600, > 20 kB ({r.stderr.strip()})")
    r = subprocess.run([os.path.join(root, "scripts", "plot-tune"), sweep, curve], capture_output=True, text=True)
    check(r.returncode != 0 and "no evaluations-LAW.csv" in r.stderr, f"plot-tune on a sweep folder refuses ({r.stderr.strip()})")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
