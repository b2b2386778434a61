#!/usr/bin/env bash
# The paper's test iv against the model (issue 16, model-notes §7): the tool's deflection of the
# straight and the C-c arm at 45.4 / 90.8 / 136.2 g (motors holding their displacements), and the
# unloaded straight arm's sag, for each rig pose × hole layout × rods (linear over the pitch, or over
# their free length: the default, notes §7; NiTi's plateau is left out: docs/robot-file.md) × pivot land (off, or fitted: notes §7's hypothesis,
# docs/statics.md "The pivot land"), beside the paper's bounds
# (< 8 mm up to 90.8 g; < 20 mm straight and < 32 mm C-c at 136.2 g). Writes the table between the
# markers of docs/validation.md (or prints it with --print).
#
# The fitted land: `slender fit --params land` of each robot to notes §7's reading of the paper's
# straight curve (Fig. 11(b)), about 7 / 13 / 20 mm at 45.4 / 90.8 / 136.2 g — the straight rows
# with the land fitted are so by construction, the C-c rows are the check.
#
# Usage: scripts/validation-table.sh [build-dir] [--print]
# About ten minutes on two cores (eight fits).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
mode=${2:-write}
cli="$build/apps/slender/slender"
[ -x "$cli" ] || { echo "no $cli: build the slender_cli target first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The rods on a robot file: "free", the file as it is (linear over their free length, the pitch less
# the 3 mm disk: the default since issue 16); "pitch", each stage's backbone (the body's line comes
# first) given the pitch as its free length (body 6.875 mm, tip 5.5 mm: the model before issue 16).
over_the_pitch() {
  awk '/material: NiTi}/ { n++; sub(/material: NiTi}/, "material: NiTi, free_length_mm: " (n == 1 ? "6.875" : "5.5") "}") } { print }' "$1"
}
for layout in default compact; do
  robot=robots/aeroengine-16dof.yaml
  [ "$layout" = compact ] && robot=robots/aeroengine-16dof-compact.yaml
  cp "$robot" "$work/$layout-free.yaml"
  over_the_pitch "$robot" >"$work/$layout-pitch.yaml"
  [ "$(grep -c free_length_mm "$work/$layout-pitch.yaml")" = 2 ] || { echo "$robot: not two backbone lines" >&2; exit 2; }
done
cat >"$work/straight-iv.csv" <<'CSV'
pose,payload_g,deflection_mm
0,45.4,7
0,90.8,13
0,136.2,20
CSV
for rig in vertical horizontal; do
  for layout in default compact; do
    for rods in pitch free; do
      cp "$work/$layout-$rods.yaml" "$work/$rig-$layout-$rods-off.yaml"
      # Without an identifiable land the fit writes the robot as it was: the table says so.
      "$cli" fit --rig "$rig" --robot "$work/$layout-$rods.yaml" --measured "$work/straight-iv.csv" --params land \
        --write-robot "$work/$rig-$layout-$rods-fitted.yaml" --json >"$work/fit-$rig-$layout-$rods.json" \
        2>"$work/fit-$rig-$layout-$rods.err" || [ $? -eq 1 ]
      [ -s "$work/$rig-$layout-$rods-fitted.yaml" ] || cp "$work/$layout-$rods.yaml" "$work/$rig-$layout-$rods-fitted.yaml"
      for land in off fitted; do
        for shape in straight cc; do
          # Exit 1 (a point unstable or not converged) still writes its document: the table says so.
          "$cli" stiffness --rig "$rig" --robot "$work/$rig-$layout-$rods-$land.yaml" --shape "$shape" \
            --payloads-g 0,45.4,90.8,136.2 --json >"$work/$rig-$layout-$rods-$land-$shape.json" \
            2>"$work/$rig-$layout-$rods-$land-$shape.err" || [ $? -eq 1 ]
        done
      done
    done
  done
done

table=$(/usr/bin/python3 - "$work" <<'EOF'
import json, math, pathlib, sys
work = pathlib.Path(sys.argv[1])
bounds = {"straight": (8, 8, 20), "cc": (8, 8, 32)}
rows = ["| rig | layout | rods | land | shape | 45.4 g | 90.8 g | 136.2 g | unloaded sag | meets the paper |",
        "|---|---|---|---|---|---|---|---|---|---|"]
def land_text(rig, layout, rods, land):
    if land == "off":
        return "off"
    path = work / f"fit-{rig}-{layout}-{rods}.json"
    try:
        fit = json.loads(path.read_text())
        f = next(p for p in fit["parameters"] if p["name"] == "land")
    except (ValueError, StopIteration, KeyError):
        return "fit failed"
    # The default robots have no land: the scale multiplies 1 mm (docs/experiments.md).
    return f"{f['scale']:.2f} mm" if f["identifiable"] else "not identifiable"

for rig in ("vertical", "horizontal"):
  for layout in ("default", "compact"):
    for rods in ("pitch", "free"):
      for land in ("off", "fitted"):
        for shape in ("straight", "cc"):
            doc = json.loads((work / f"{rig}-{layout}-{rods}-{land}-{shape}.json").read_text())
            # No points: the unloaded shape's inverse found no equilibrium (its message says why).
            points = {round(p["payload_kg"] * 1000, 1): p for p in doc.get("points", [])}
            cells, meets = [], True
            for payload, bound in zip((45.4, 90.8, 136.2), bounds[shape]):
                p = points.get(payload)
                if p is None:
                    cells.append("— (unloaded shape not solved)")
                    meets = False
                    continue
                d = p["deflection_m"] * 1000
                note = "" if p["status"] == "converged" and p["stable"] else f" ({p['status']}{'' if p['stable'] else ', unstable'})"
                meets = meets and d < bound and p["status"] == "converged"
                cells.append(f"{d:.1f} ({d / bound:.1f}×){note}")
            # The tool's distance from the base axis (world Y through the base disk's centre).
            sag = "-"
            if shape == "straight" and "unloaded_tool_W" in doc:
                x, _, z = doc["unloaded_tool_W"]["position_m"]
                sag = f"{math.hypot(x, z) * 1000:.1f}"
            rods_text = "over the pitch" if rods == "pitch" else "free length"
            rows.append(f"| {rig} | {layout} | {rods_text} | {land_text(rig, layout, rods, land)} | {'C-c' if shape == 'cc' else shape} | " + " | ".join(cells) +
                        f" | {sag} | {'yes' if meets else 'no'} |")
print("\n".join(rows))
EOF
)
header="Tool deflection [mm] (and its ratio to the paper's bound: < 8 mm up to 90.8 g, < 20 mm straight
and < 32 mm C-c at 136.2 g), motors holding their displacements, friction as the shape was set
(pull), each cable kept at or above half its pretension (test iv's default tension floor); rods
linear over the pitch (the model before issue 16) or over their free length (pitch − 3 mm: the
default robot); land: off, or w fitted by \`slender fit --params land\` to notes §7's reading of
the paper's straight curve, 7 / 13 / 20 mm (so its straight rows are fitted, its C-c rows predicted);
unloaded sag: the unloaded straight arm's tool from the base axis [mm]. Made by
\`scripts/validation-table.sh\` ($(git rev-parse --short HEAD 2>/dev/null || echo '?'))."
if [ "$mode" = --print ]; then
  printf '%s\n\n%s\n' "$header" "$table"
  exit 0
fi
doc=docs/validation.md
grep -q '^<!-- validation-table begin -->$' "$doc" || { echo "$doc has no validation-table markers" >&2; exit 2; }
/usr/bin/python3 - "$doc" "$header" "$table" <<'EOF'
import sys
path, header, table = sys.argv[1:4]
text = open(path).read()
begin, end = "<!-- validation-table begin -->", "<!-- validation-table end -->"
a, b = text.index(begin) + len(begin), text.index(end)
open(path, "w").write(text[:a] + "\n" + header + "\n\n" + table + "\n" + text[b:])
EOF
echo "wrote the table into $doc"
