#!/usr/bin/python3
"""`elbench tune --budget 16,32 --seeds 2` as a user runs it: one tune per
budget in DIR/budget-B (each the same as a plain tune at that budget), and
DIR/budget_curve.json whose medians, ranks and stability statement are
recomputed here from the budgets' own summary.json files."""
import json
import os
import statistics
import subprocess
import tempfile

from pycheck import build, check, finish, source

elbench = os.path.join(build, "apps", "elbench", "elbench")
scenario = os.path.join(source, "test", "data", "tune_small.yaml")


def tune(out, budget, extra=()):
    return subprocess.run([elbench, "tune", scenario, "--budget", budget, "--seeds", "2", "--out", out,
                           "--no-progress"] + list(extra), capture_output=True, text=True)


with tempfile.TemporaryDirectory() as d:
    curve_dir = os.path.join(d, "curve")
    r = tune(curve_dir, "16,32")
    check(r.returncode == 0, "a curve of two budgets runs: " + r.stderr[-300:])
    check("budget curve:" in r.stdout and "the ranking holds" in r.stdout, "the curve and its statement are printed")
    with open(os.path.join(curve_dir, "budget_curve.json")) as f:
        curve = json.load(f)["budget_curve"]
    check(curve["budgets_simulations"] == [16, 32], "budgets in order")
    summaries = []
    for b in (16, 32):
        with open(os.path.join(curve_dir, "budget-%d" % b, "summary.json")) as f:
            summaries.append(json.load(f))
        check(summaries[-1]["budget_simulations"] == b, "budget-%d holds the tune at %d" % (b, b))
    ranks = []
    for k, s in enumerate(summaries):
        names = [law["name"] for law in s["laws"]]
        check([law["law"] for law in curve["laws"]] == names, "the same laws in the same order")
        for i, law in enumerate(s["laws"]):
            median = statistics.median(search["test_objective"] for search in law["searches"])
            check(curve["laws"][i]["median_test_objective"][k] == median,
                  "%s's median at %d is its searches' median" % (names[i], s["budget_simulations"]))
            check(curve["laws"][i]["rank"][k] == s["ranking"]["rank"][i], "%s's rank at %d is the tune's ranking"
                  % (names[i], s["budget_simulations"]))
        ranks.append(s["ranking"]["rank"])
    # The rule, recomputed: the first budget below the largest whose intervals hold every later rank.
    stable = None
    for k in range(len(ranks) - 1):
        if all(ranks[k][l]["interval_95"][0] <= ranks[j][l]["estimate"] <= ranks[k][l]["interval_95"][1]
               for l in range(len(ranks[k])) for j in range(k + 1, len(ranks))):
            stable = curve["budgets_simulations"][k]
            break
    check(curve["stable_from_simulations"] == stable, "stable_from recomputed: %s" % stable)

    # Each budget of a curve is the plain tune at that budget, bit for bit.
    plain = os.path.join(d, "plain")
    r = tune(plain, "32")
    with open(os.path.join(plain, "summary.json")) as f:
        alone = json.load(f)
    check(alone["laws"] == summaries[1]["laws"], "budget-32 of the curve equals a plain tune at 32")
    check(not os.path.exists(os.path.join(plain, "budget_curve.json")), "one budget writes no curve")

    for bad, message in (("32,16", "must increase"), ("16,x", "'x' must be a whole number"), ("16,0", "'0' must")):
        r = tune(os.path.join(d, "bad"), bad)
        check(r.returncode == 2 and message in r.stderr, "--budget %s refused: %s" % (bad, r.stderr.splitlines()[0]))

finish()
