#!/usr/bin/python3
"""elbench report as a reader gets it, from a run with traces, a sweep with
a grid, a sweep of draws, a tune and a run with --repeat 3 of
test/data/tune_small.yaml, and the suite test/data/suite_small.yaml:

- static (no browser): every table and figure is in the file, each figure
  titled and described; no address outside the file; a metric cell holds
  the run's own JSON value; the provenance's checksums are the files'
  (hashlib, independently of elbench's SHA-256).
- --browser: Debian's chromium renders it headless: the DOM it builds has
  every table and figure, the sorting script ran (each header got its
  aria-sort), no script error is logged (a page with a deliberate error is
  caught, so the check can fail), an inline script injected into the page
  does not run (its policy allows the page's own script alone, by hash),
  and a screenshot is kept.
Exit 77 (skipped) with --browser and no chromium."""
import base64
import hashlib
import html.parser
import os
import re
import shutil
import subprocess
import sys
import tempfile

elbench, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
browser = "--browser" in sys.argv
scenario = os.path.join(source, "test", "data", "tune_small.yaml")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


class Page(html.parser.HTMLParser):
    """Tables, figures (with their SVG's title and desc), headers' attributes, addresses."""

    def __init__(self):
        super().__init__()
        self.tables, self.figures, self.headers, self.cells, self.links = 0, [], [], [], []
        self.stack, self.text = [], ""

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.stack.append(tag)
        self.text = ""
        if tag == "table":
            self.tables += 1
        elif tag == "figure":
            self.figures.append({"title": "", "desc": "", "svg": False})
        elif tag == "svg" and self.figures:
            self.figures[-1]["svg"] = True
        elif tag == "th":
            self.headers.append(a)
        elif tag == "td" and "data-v" in a:
            self.cells.append(a["data-v"])
        for key in ("href", "src"):
            if key in a:
                self.links.append(a[key])

    def handle_data(self, data):
        self.text += data

    def handle_endtag(self, tag):
        if tag in ("title", "desc") and self.figures and "svg" in self.stack:
            self.figures[-1][tag] = self.text.strip()
        while self.stack and self.stack.pop() != tag:
            pass


def parse(text):
    p = Page()
    p.feed(text)
    return p


os.makedirs(work, exist_ok=True)
d = tempfile.mkdtemp(dir=work)
try:
    quiet = ["--quiet"]
    subprocess.run([elbench, "run", scenario, "--csv", os.path.join(d, "run")] + quiet, check=True)
    subprocess.run([elbench, "sweep", scenario, "--out", os.path.join(d, "grid"), "--set", "sweep.runs=3",
                    "--set", "sweep.grid={payloads.0.mass: [0.5, 1.5, 2.5]}", "--set", "sweep.draws={}"] + quiet,
                   check=True)
    subprocess.run([elbench, "sweep", scenario, "--out", os.path.join(d, "draws"), "--set", "sweep.runs=6"] + quiet,
                   check=True)
    subprocess.run([elbench, "tune", scenario, "--budget", "8", "--out", os.path.join(d, "tune")] + quiet, check=True)
    subprocess.run([elbench, "run", scenario, "--repeat", "3", "--json", os.path.join(d, "ensemble.json")] + quiet,
                   check=True)
    subprocess.run([elbench, "suite", os.path.join(source, "test", "data", "suite_small.yaml"), "--out",
                    os.path.join(d, "suite")] + quiet, check=True)
    report = os.path.join(d, "report.html")
    inputs = [os.path.join(d, x) for x in ("run", "grid", "draws", "tune", "suite", "ensemble.json")]
    subprocess.run([elbench, "report"] + inputs + ["-o", report], check=True, stdout=subprocess.DEVNULL)
    with open(report, encoding="utf-8") as f:
        text = f.read()
    page = parse(text)
    # run: verdicts, metrics; each sweep: its groups; tune: its table; suite: ranking, scores, wins;
    # the ensemble run: verdicts, metrics, replicas; provenance: the files.
    # ... and each run's margin heatmap (the run and the ensemble run).
    check(page.tables == 14, f"fourteen tables ({page.tables})")
    check("Over 3 replicas" in text, "the ensemble's replicas table")
    # run: |e| per joint and law (2 × 2 small multiples), τ per joint (2) and one adaptive-estimate figure
    # per adaptive law (asmc); the grid sweep: one per joint; the draws sweep: one per joint; the tune: one;
    # the suite: its profile; and each run's arm moving, one drawing per law (two laws, the run and the
    # ensemble run).
    check(len(page.figures) == 7 + 2 + 2 + 1 + 1 + 4, f"seventeen figures ({len(page.figures)})")
    # The small multiples: each law on its own axes (one solid curve and its dashed bound per chart), and a
    # joint's charts on the same axes (the same y ticks), so they read against each other.
    for joint in ("1", "2"):
        charts = re.findall(r"<figure>\n<svg[^>]*>\n<title[^>]*>[^<]*: \|e" + joint + r"\|.*?</svg>", text, re.S)
        solid = [len(re.findall(r'<path d="[^"]*" fill="none" stroke="[^"]*" stroke-width="1.3"/>', c)) for c in charts]
        dashed = [c.count('stroke-dasharray="5 3"') for c in charts]
        ticks = {tuple(re.findall(r'text-anchor="end">([^<]+)</text>', c)) for c in charts}
        check(len(charts) >= 2 and solid == [1] * len(charts) and dashed == [1] * len(charts) and len(ticks) == 1,
              f"joint {joint}: one law per chart with its bound, every chart on the same axes "
              f"({len(charts)} charts, {solid}, {dashed}, {len(ticks)} tick sets)")
    check(all(f["svg"] and f["title"] and f["desc"] for f in page.figures), "every figure is an SVG with a title and a description")
    bound_swatches = re.findall(r'<span><i style="([^"]*)"></i>bound b1</span>', text)
    check(bound_swatches and all("dashed" in style for style in bound_swatches),
          f"the bound's legend swatch is dashed, as its line is ({bound_swatches[:1]})")
    addresses = [a for a in re.findall(r"(?:https?|ftp)://[^\s\"'<>]+", text) if a != "http://www.w3.org/2000/svg"]
    check(not addresses and not page.links, f"no address outside the file ({addresses[:3]}, {page.links[:3]})")

    import json
    with open(os.path.join(d, "run", "summary.json")) as f:
        summary = json.load(f)
    # The motion view: per law a drawing of its summary's frames, the first shown, the others hidden.
    motion = re.search(r'<h3>The arm moving</h3>.*?<div class="motion">(.*?)</div>', text, re.S)
    drawings = re.findall(r"<svg.*?</svg>", motion.group(1), re.S) if motion else []
    laws = summary["controllers"]
    frames_ok = len(drawings) == len(laws) and all(
        d.count('<g class="frame"') == len(c["motion"]["t"]) and d.count('style="display:none"') == len(c["motion"]["t"]) - 1
        for d, c in zip(drawings, laws))
    check(bool(motion) and frames_ok, f"the motion view draws every law's frames, the first alone shown ({len(drawings)} drawings)")
    joints = len(summary["joints"])
    check(all(len(c["motion"]["skeleton_m"][0]) == 3 * (joints + 2) for c in laws),
          "each frame is the base, every joint and the tip")
    rms = summary["controllers"][0]["metrics"]["rms_e_deg"][0]
    check(any(float(v) == rms for v in page.cells), f"the run's RMS e1 of {summary['controllers'][0]['name']} ({rms}) is a cell, exactly")

    listed = dict(re.findall(r"<tr><td>([^<]+)</td><td class=\"n\" data-v=\"[^\"]+\">[^<]+</td><td>([0-9a-f]{64})</td></tr>", text))
    wanted = [os.path.join(d, "run", "summary.json"), os.path.join(d, "run", "asmc.csv"),
              os.path.join(d, "grid", "summary.json"), os.path.join(d, "draws", "runs.csv"),
              os.path.join(d, "tune", "evaluations-asmc.csv")]
    sums_ok = all(p in listed and listed[p] == hashlib.sha256(open(p, "rb").read()).hexdigest() for p in wanted)
    check(sums_ok, f"the provenance lists the files read with their SHA-256 ({len(listed)} files)")
    check("scenario as it ran" in text and "tune_small" in text and "elbench report" in text,
          "the provenance has the scenario text and the command lines")

    # The same run's traces as .npy (run --npy): the same figures, drawn from the exact doubles rather than
    # the CSV's 9 significant digits, so equal where a figure's coordinates round them (3 significant
    # digits); a damaged .npy is refused, naming it.
    subprocess.run([elbench, "run", scenario, "--npy", os.path.join(d, "run_npy")] + quiet, check=True)
    for name, inp in (("csv", "run"), ("npy", "run_npy")):
        subprocess.run([elbench, "report", os.path.join(d, inp), "-o", os.path.join(d, name + ".html")], check=True,
                       stdout=subprocess.DEVNULL)
    figures = [re.findall(r"<svg.*?</svg>", open(os.path.join(d, name + ".html"), encoding="utf-8").read(), re.S)
               for name in ("csv", "npy")]
    check(len(figures[1]) == 9 and figures[0] == figures[1],
          f"a report from an --npy folder draws the --csv folder's figures ({len(figures[1])} figures)")
    damaged = os.path.join(d, "run_npy", "asmc.npy")
    with open(damaged, "r+b") as f:
        f.truncate(os.path.getsize(damaged) - 8)
    r = subprocess.run([elbench, "report", os.path.join(d, "run_npy"), "-o", os.path.join(d, "damaged.html")],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "asmc.npy: not an elbench .npy trace" in r.stderr,
          f"a truncated .npy is refused, named: exit {r.returncode}, {r.stderr.strip()}")

    if browser:
        chromium = shutil.which("chromium")
        if not chromium:
            print("skipped: no chromium (scripts/test-browser installs it)")
            sys.exit(77)

        def render(path, *extra):
            profile = tempfile.mkdtemp(dir=d)
            r = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                                f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0", *extra,
                                "file://" + path], capture_output=True, text=True, timeout=120)
            errors = [line for line in r.stderr.splitlines() if "CONSOLE" in line and ("Uncaught" in line or "Error" in line)]
            return r, errors

        r, errors = render(report, "--dump-dom")
        dom = parse(r.stdout)
        check(r.returncode == 0 and dom.tables == page.tables and len(dom.figures) == len(page.figures),
              f"chromium's DOM has every table and figure ({dom.tables}, {len(dom.figures)})")
        check(dom.headers and all(h.get("aria-sort") == "none" for h in dom.headers),
              f"the sorting script ran: every header has aria-sort ({len(dom.headers)} headers)")
        check(not errors, f"no script error logged ({errors[:2]})")
        # The policy runs the page's own script alone (by its SHA-256): an inline script that got in does not run.
        injected = os.path.join(d, "injected.html")
        with open(injected, "w", encoding="utf-8") as f:
            f.write(text.replace("</body>", "<script>document.title = 'injected ran'</script></body>"))
        r, _ = render(injected, "--dump-dom")
        check(r.returncode == 0 and "<title>" in r.stdout and "<title>injected ran</title>" not in r.stdout,
              "an inline script injected into the page does not run (its Content-Security-Policy)")
        # A script error is caught (the check can fail): the page's own script made to throw, its hash updated.
        own = re.search(r"<script>(.*?)</script>", text, re.S).group(1)
        throwing = "throw new Error('a deliberate error');" + own

        def digest(script):
            return base64.b64encode(hashlib.sha256(script.encode()).digest()).decode()
        broken = os.path.join(d, "broken.html")
        with open(broken, "w", encoding="utf-8") as f:
            f.write(text.replace(own, throwing).replace(digest(own), digest(throwing)))
        _, caught = render(broken, "--dump-dom")
        check(bool(caught), "a page with a script error is caught (the check can fail)")
        # The slider moves every law to its frame: the page's script, followed by a move of the slider to its
        # end (the hash updated so the policy runs it), leaves each drawing's last frame shown and the time said.
        slid = os.path.join(d, "slid.html")
        move = own + ("var r = document.querySelector('input[type=range]'); r.value = r.max;"
                      "r.dispatchEvent(new Event('input'));")
        with open(slid, "w", encoding="utf-8") as f:
            f.write(text.replace(own, move).replace(digest(own), digest(move)))
        r, errors = render(slid, "--dump-dom")
        moved = re.search(r'<div class="motion">(.*?)</div>', r.stdout, re.S)
        shown = []
        for svg in re.findall(r"<svg.*?</svg>", moved.group(1), re.S) if moved else []:
            groups = re.findall(r'<g class="frame"([^>]*)>', svg)
            shown.append([k for k, attrs in enumerate(groups) if "display: none" not in attrs and "display:none" not in attrs])
        last_t = summary["controllers"][0]["motion"]["t"][-1]
        check(not errors and shown and all(s == [len(laws[i]["motion"]["t"]) - 1] for i, s in enumerate(shown))
              and f"t = {last_t:g} s" in r.stdout.replace(f"t = {last_t} s", f"t = {last_t:g} s"),
              f"the slider at its end shows each law's last frame alone and its time ({shown[:2]}, t = {last_t})")
        shot = os.path.join(work, "report_screenshot.png")
        r, _ = render(report, "--window-size=1280,3000", f"--screenshot={shot}")
        check(r.returncode == 0 and os.path.getsize(shot) > 50000, f"a screenshot is kept: {shot}")
finally:
    shutil.rmtree(d, ignore_errors=True) if not os.environ.get("KEEP") else None

sys.exit(1 if failures else 0)
