#!/usr/bin/python3
"""Every JSON and CSV that slender writes, checked as other programs read them (issue 26).

Runs the CLI over a list of requests (the samples below: every command with --json, the files
that --out writes, success and failure cases) and checks:
  - every JSON document names its schema ("schema": "slender.X/N"), docs/schemas/X.vN.json is a
    valid JSON Schema (draft-07), and the document validates against it;
  - every CSV reads with Python's csv module without options: a header, then rows of its width,
    no '#' comment lines; the metadata a CSV carries is in its sidecar FILE-metadata.json, which
    validates against slender.csv-metadata/1; a partial or synthetic CSV says so in its sidecar
    and in its (or its directory's) name.

  output-formats.py --slender BUILD/apps/slender/slender [--slow]        check (the ctest)
  output-formats.py --slender BUILD/apps/slender/slender --write-schemas draft docs/schemas

--write-schemas drafts each schema from the samples' documents (types, required keys, units from
the key's suffix) and keeps what docs/schemas already says of a key (descriptions written by
hand); run it with --slow after a change of a format, bump the schema's version where a key
changed meaning or went away, and review the diff. Run with Debian's /usr/bin/python3, which has
python3-jsonschema (scripts/install-deps.sh).
"""
import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCHEMAS = ROOT / "docs" / "schemas"
TENSIONS_6N = ",".join(["6"] * 29)
DISPLACEMENTS_MM = ",".join(["0.05"] * 29)
TDCR = str(ROOT / "robots" / "tdcr-two-segment.yaml")

# (name, arguments, exit codes accepted, slow). {out} is a fresh directory for the sample's files,
# {work} the directory of all samples' (a sample may read what an earlier one wrote).
SAMPLES = [
    ("robot", ["robot", "show", "--json"], {0}, False),
    ("check", ["check", "--json"], {0}, False),
    ("fk", ["fk", "--shape", "cc", "--json"], {0}, False),
    ("fk-tool", ["fk", "--shape", "cc", "--tool-only", "--json"], {0}, False),
    ("cables", ["cables", "--shape", "cc", "--json"], {0}, False),
    ("inverse", ["statics", "inverse", "--shape", "cc", "--json"], {0}, False),
    ("inverse-overload", ["statics", "inverse", "--shape", "cc", "--payload-g", "3000", "--json"], {1}, False),
    ("forward-tension", ["statics", "forward", "--tensions-n", TENSIONS_6N, "--json"], {0}, False),
    # A continuous backbone that twists: its joint vectors come with their coordinates' names.
    ("robot-tdcr", ["robot", "show", "--robot", TDCR, "--json"], {0}, False),
    ("robot-compact", ["robot", "show", "--robot", str(ROOT / "robots" / "aeroengine-16dof-compact.yaml"), "--json"],
     {0}, False),
    ("fk-tdcr", ["fk", "--robot", TDCR, "--sections-deg", "30:90,20:330", "--json"], {0}, False),
    ("forward-tdcr", ["statics", "forward", "--robot", TDCR, "--friction", "none", "--tensions-n", "2,0,0,0,1,0",
                      "--tool-force-n", "0.05,0,0", "--json"], {0}, False),
    ("forward-displacement", ["statics", "forward", "--displacements-mm", DISPLACEMENTS_MM, "--json"], {0}, False),
    ("forward-mixed", ["statics", "forward", "--displacements-mm", DISPLACEMENTS_MM, "--tensions-n", TENSIONS_6N,
                       "--hold", "s1+=tension", "--json"], {0}, False),
    ("forward-stick", ["statics", "forward", "--friction", "stick", "--tool-force-n", "0,0.2,0", "--json"], {0}, False),
    ("reversal", ["statics", "reversal", "--shape", "cc", "--json"], {0}, False),
    ("reversal-held", ["statics", "reversal", "--shape", "cc", "--held", "--json"], {0}, True),
    ("stiffness", ["stiffness", "--json"], {0}, False),
    ("stiffness-horizontal", ["stiffness", "--rig", "horizontal", "--json"], {0}, False),
    ("friction", ["experiment", "friction", "--out", "{out}", "--json"], {0}, False),
    ("section", ["experiment", "section", "--out", "{out}", "--json"], {0}, False),
    ("cc", ["experiment", "cc", "--out", "{out}", "--json"], {0}, False),
    ("stiffness-test", ["experiment", "stiffness", "--out", "{out}", "--json"], {0}, False),
    ("experiments", ["experiment", "all", "--out", "{out}", "--json"], {0}, False),
    ("synthetic", ["experiment", "section", "--write-synthetic", "{out}/section-synthetic.csv", "--json"], {0}, False),
    ("fit", ["fit", "--measured", str(ROOT / "data" / "section-test-ii-synthetic.csv"), "--json"], {0}, False),
    ("navigate", ["navigate", "--to-feed-mm", "40", "--out", "{out}/plan", "--json"], {0}, False),
    ("navigate-retract", ["navigate", "--to-feed-mm", "20", "--retract", "--json"], {0}, False),
    ("reach", ["reach", "--json"], {0}, True),
    ("patch", ["reach", "--patch", "--json"], {0}, True),
    ("hold", ["control", "hold", "--shape", "cc", "--json"], {0}, False),
    ("insert", ["control", "insert", "--to-feed-mm", "30", "--out", "{out}/loop", "--json"], {0}, False),
    ("hold-cycle", ["control", "hold", "--loop", "cycle", "--out", "{out}/cycle", "--json"], {0}, False),
    ("replay", ["control", "replay", "{work}/hold-cycle/cycle/cycle-log.csv", "--json"], {0}, False),
    ("insert-cycle", ["control", "insert", "--loop", "cycle", "--to-feed-mm", "20", "--log-every", "50", "--out",
                      "{out}/cycle", "--json"], {0}, False),
    ("mission-partial", ["mission", "--to-feed-mm", "80", "--out", "{out}/mission", "--json"], {1}, False),
    ("mission", ["mission", "--out", "{out}/mission", "--json"], {0}, True),
    ("urdf-report", ["export", "urdf", "--report", "--json"], {0}, False),
    ("urdf-report-tdcr", ["export", "urdf", "--report", "--robot", TDCR, "--json"], {0}, False),
    ("frames", ["export", "frames", "--shape", "cc", "--json"], {0}, False),
    ("frames-csv", ["export", "frames", "--shape", "cc", "--out", "{out}/frames.csv"], {0}, False),
    ("plan-frames", ["export", "frames", "--plan", "{work}/navigate/plan/insertion.json", "--loaded", "--json"], {0}, False),
    ("plan-frames-csv", ["export", "frames", "--plan", "{work}/navigate/plan/insertion.json", "--out", "{out}/plan-frames.csv"], {0}, False),
    ("doctor", ["doctor", "--json"], {0}, False),
]

TITLES = {  # schema → what writes it
    "slender.robot/1": "slender robot show --json: the resolved robot in SI",
    "slender.check/1": "slender check --json: the paper's requirements (Sec. II) and Table I",
    "slender.fk/1": "slender fk --json: every disk frame and the tool pose in W",
    "slender.cables/1": "slender cables --json: every cable's length change and motor displacement",
    "slender.statics/1": "slender statics inverse|forward --json: one equilibrium",
    "slender.statics-reversal/1": "slender statics reversal --json: the arm's motion when a cable's friction reverses",
    "slender.stiffness/1": "slender stiffness --json: tool deflection per payload",
    "slender.experiment.friction/1": "slender experiment friction --json: test i",
    "slender.experiment.section/1": "slender experiment section --json: test ii",
    "slender.experiment.cc/1": "slender experiment cc --json: test iii",
    "slender.experiment.stiffness/1": "slender experiment stiffness --json: test iv",
    "slender.experiment.synthetic/1": "slender experiment section|cc|stiffness --write-synthetic --json",
    "slender.experiment.all/1": "slender experiment all --json: the four tests",
    "slender.fit/1": "slender fit --json: fitted parameters, standard errors, residuals",
    "slender.navigate/1": "slender navigate --json: the insertion (and retraction) summaries",
    "slender.plan/1": "navigate --out DIR/insertion.json and mission's out/mission/insertion.json: one plan, step by step",
    "slender.trajectory/1": "navigate --out DIR/insertion-trajectory.json, mission's trajectory.json",
    "slender.reach/1": "slender reach --json: the tool placed at one liner point",
    "slender.reach-patch/1": "slender reach --patch --json: the repair patch map",
    "slender.mission/1": "slender mission --json and out/mission/summary.json",
    "slender.control-hold/1": "slender control hold --json",
    "slender.control-insert/1": "slender control insert --json and --out DIR/closed-loop.json",
    "slender.control-cycle/1": "slender control hold|insert --loop cycle, control retract --json and --out DIR/control-cycle.json: the per-cycle controller's run",
    "slender.cycle-log/1": "control hold|insert --loop cycle, control retract --out DIR/cycle-log.json: the cycle log's sidecar (controller options, slow-loop updates)",
    "slender.control-replay/1": "slender control replay LOG --json: the controller re-run on a cycle log's inputs",
    "slender.closed-loop-steps/1": "control insert --out DIR/closed-loop-steps.json: the loop's steps as a plan's (slender view --plan plays it)",
    "slender.export-urdf-report/1": "slender export urdf --report --json: hinge chain against the arc step",
    "slender.export-frames/1": "slender export frames --json: disk frames, n×16",
    "slender.export-plan-frames/1": "slender export frames --plan FILE --json: every step's disk frames",
    "slender.doctor/1": "slender doctor --json: what a bug report needs",
}

UNITS = [  # key suffix → what its numbers are
    ("_m_s", "metres per second"), ("_per_s", "per second"), ("_nm_per_rad", "newton metres per radian"), ("_n_per_m", "newtons per metre"),
    ("_mm_s", "millimetres per second"), ("_m_s2", "metres per second squared"), ("_mm", "millimetres"),
    ("_m", "metres"), ("_rad", "radians"), ("_deg", "degrees"), ("_nm", "newton metres"), ("_n", "newtons"),
    ("_kg", "kilograms"), ("_g", "grams"), ("_s", "seconds"), ("_hz", "hertz"), ("_pct", "per cent"),
]


def schema_file(name):
    """slender.X/N → docs/schemas/X.vN.json"""
    if not name.startswith("slender.") or "/" not in name:
        raise ValueError(f"schema name {name!r} is not slender.X/N")
    base, version = name[len("slender."):].rsplit("/", 1)
    return SCHEMAS / f"{base}.v{version}.json"


def run_samples(slender, slow, work):
    """Runs every sample; returns [(sample, path or 'stdout', document)] and the CSV files."""
    documents, csvs, failures = [], [], []
    env = dict(os.environ, SLENDER_DATA_DIR=str(ROOT))
    for name, args, codes, is_slow in SAMPLES:
        if is_slow and not slow:
            continue
        out = work / name
        out.mkdir()
        argv = [slender] + [a.replace("{out}", str(out)).replace("{work}", str(work)) for a in args]
        p = subprocess.run(argv, capture_output=True, text=True, env=env)
        if p.returncode not in codes:
            failures.append(f"{name}: exit {p.returncode}, expected {sorted(codes)}: {p.stderr.strip()[-300:]}")
            continue
        if "--json" in args:
            try:
                documents.append((name, "stdout", json.loads(p.stdout)))
            except json.JSONDecodeError as e:
                failures.append(f"{name}: stdout is not JSON ({e})")
        for f in sorted(out.rglob("*")):
            if f.suffix == ".json" and not f.name.endswith("-metadata.json"):
                documents.append((name, str(f.relative_to(work)), json.loads(f.read_text())))
            elif f.suffix == ".csv":
                csvs.append((name, f))
        sys.stderr.write(f"output-formats: {name} done\n")
    return documents, csvs, failures


def describe(key):
    for suffix, unit in UNITS:
        if key.endswith(suffix):
            return unit
    return None


def infer(values, key=None):
    """A draft-07 schema that every one of values satisfies."""
    kinds = set()
    for v in values:
        kinds.add("null" if v is None else "boolean" if isinstance(v, bool) else "integer" if isinstance(v, int)
                  else "number" if isinstance(v, float) else "string" if isinstance(v, str)
                  else "array" if isinstance(v, list) else "object")
    if {"integer", "number"} <= kinds:
        kinds.discard("integer")
    s = {}
    if key == "schema" and len({json.dumps(v) for v in values}) == 1:
        return {"const": values[0], "description": "the name and version of this document's schema"}
    s["type"] = sorted(kinds)[0] if len(kinds) == 1 else sorted(kinds)
    unit = describe(key or "")
    if unit and kinds & {"number", "integer", "array"}:
        s["description"] = unit
    objects = [v for v in values if isinstance(v, dict)]
    if objects:
        keys = sorted({k for o in objects for k in o})
        s["properties"] = {k: infer([o[k] for o in objects if k in o], k) for k in keys}
        s["required"] = [k for k in keys if all(k in o for o in objects)]
    arrays = [v for v in values if isinstance(v, list)]
    items = [x for a in arrays for x in a]
    if items:
        s["items"] = infer(items, key)
        s["items"].pop("description", None)
    return s


def keep_descriptions(new, old):
    """Carries over what a committed schema says of a key that the draft does not."""
    if not isinstance(old, dict):
        return new
    for k in ("title", "description", "$comment"):
        if k in old and k not in new:
            new[k] = old[k]
    # A hand-written description that says more than the unit the draft infers ("metres: how far
    # the tool moved") is kept.
    if isinstance(old.get("description"), str) and isinstance(new.get("description"), str) and \
            old["description"].startswith(new["description"] + ":"):
        new["description"] = old["description"]
    for k in ("properties",):
        for name, sub in new.get(k, {}).items():
            keep_descriptions(sub, old.get(k, {}).get(name))
    if "items" in new:
        keep_descriptions(new["items"], old.get("items"))
    return new


def write_schemas(documents):
    by_schema = {}
    for sample, where, doc in documents:
        by_schema.setdefault(doc.get("schema"), []).append(doc)
    SCHEMAS.mkdir(parents=True, exist_ok=True)
    for name, docs in sorted(by_schema.items(), key=lambda kv: str(kv[0])):
        if name is None:
            continue
        path = schema_file(name)
        old = json.loads(path.read_text()) if path.exists() else {}
        draft = infer(docs)
        schema = {"$schema": "http://json-schema.org/draft-07/schema#", "$id": name}
        schema.update(keep_descriptions(draft, old))
        schema["title"] = TITLES.get(name, schema.get("title", name))
        path.write_text(json.dumps(schema, indent=1, ensure_ascii=False) + "\n")
        print(f"wrote {path.relative_to(ROOT)} from {len(docs)} document(s)")


def check_documents(documents):
    import jsonschema
    failures = []
    for sample, where, doc in documents:
        name = doc.get("schema") if isinstance(doc, dict) else None
        if not name:
            failures.append(f"{sample} ({where}): the document names no schema")
            continue
        try:
            path = schema_file(name)
        except ValueError as e:
            failures.append(f"{sample} ({where}): {e}")
            continue
        if not path.exists():
            failures.append(f"{sample} ({where}): no {path.relative_to(ROOT)} for {name}")
            continue
        schema = json.loads(path.read_text())
        jsonschema.Draft7Validator.check_schema(schema)
        for e in jsonschema.Draft7Validator(schema).iter_errors(doc):
            failures.append(f"{sample} ({where}) against {name}: at /{'/'.join(map(str, e.path))}: {e.message[:200]}")
    return failures


def check_csv(path, label):
    """A CSV that Python's csv module reads without options; its sidecar if it has one."""
    failures = []
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [f"{label}: empty"]
    header = rows[0]
    if any(c.startswith("#") for row in rows for c in row[:1]):
        failures.append(f"{label}: has '#' lines (the metadata goes into the sidecar)")
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            failures.append(f"{label}: line {i} has {len(row)} fields, the header {len(header)}")
            break
    sidecar = path.with_name(path.name[:-len(".csv")] + "-metadata.json")
    if sidecar.exists():
        meta = json.loads(sidecar.read_text())
        import jsonschema
        schema = json.loads(schema_file("slender.csv-metadata/1").read_text())
        for e in jsonschema.Draft7Validator(schema).iter_errors(meta):
            failures.append(f"{label}: its sidecar at /{'/'.join(map(str, e.path))}: {e.message[:200]}")
        if meta.get("columns") != header:
            failures.append(f"{label}: its sidecar's columns are not the CSV's header")
        if meta.get("synthetic") and "synthetic" not in path.name:
            failures.append(f"{label}: synthetic, but its name does not say so")
        if meta.get("status") == "partial" and "partial" not in str(path):
            failures.append(f"{label}: partial, but neither its name nor its directory's says so")
    elif "synthetic" in path.name or "partial" in str(path):
        failures.append(f"{label}: partial or synthetic without a sidecar that says so")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--slender", required=True, help="the slender binary")
    ap.add_argument("--slow", action="store_true", help="also the slow samples (the whole mission, reach)")
    ap.add_argument("--write-schemas", action="store_true", help="draft docs/schemas from the samples")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        documents, csvs, failures = run_samples(a.slender, a.slow, pathlib.Path(tmp))
        if a.write_schemas:
            write_schemas(documents)
        else:
            failures += check_documents(documents)
            for sample, path in csvs:
                failures += check_csv(path, f"{sample} ({path.relative_to(tmp)})")
            for path in sorted((ROOT / "data").glob("*.csv")):
                failures += check_csv(path, str(path.relative_to(ROOT)))
    for f in failures:
        print("FAILED " + f)
    print(f"{len(documents)} JSON documents, {len(csvs)} CSV files checked, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
