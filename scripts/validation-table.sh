#!/usr/bin/env bash
# The paper's test iv against the model (issue 16, model-notes §7): the tool's deflection of the
# straight and the C-c arm at 45.4 / 90.8 / 136.2 g (motors holding their displacements), and the
# unloaded straight arm's sag, for each rig pose × hole layout × rods (linear over the pitch, linear
# over their free length: the default, or over it on NiTi's plateau: notes §7), beside the paper's bounds
# (< 8 mm up to 90.8 g; < 20 mm straight and < 32 mm C-c at 136.2 g). Writes the table between the
# markers of docs/validation.md (or prints it with --print).
#
# Usage: scripts/validation-table.sh [build-dir] [--print]
# About two minutes on two cores. The pivot land (a hypothesis of notes §7) is not in the model
# yet: every row is "land off".
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
mode=${2:-write}
cli="$build/apps/slender/slender"
[ -x "$cli" ] || { echo "no $cli: build the slender_cli target first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The rods on a robot file, each stage's backbone line (the body's first) given `keys`:
#   pitch    linear over the pitch (body 6.875 mm, tip 5.5 mm): the default robot before issue 16;
#   free     the robot file as it is: linear over the pitch less the 3 mm disk (the default);
#   plateau  over that free length, on NiTi's 450 MPa plateau (notes §7).
with_backbone_keys() {  # FILE BODY-KEYS TIP-KEYS
  awk -v body="$2" -v tip="$3" '/material: NiTi}/ { n++; sub(/material: NiTi}/, "material: NiTi" (n == 1 ? body : tip) "}") } { print }' "$1"
}
for layout in default compact; do
  robot=robots/aeroengine-16dof.yaml
  [ "$layout" = compact ] && robot=robots/aeroengine-16dof-compact.yaml
  cp "$robot" "$work/$layout-free.yaml"
  with_backbone_keys "$robot" ", free_length_mm: 6.875" ", free_length_mm: 5.5" >"$work/$layout-pitch.yaml"
  with_backbone_keys "$robot" ", plateau_stress_mpa: 450" ", plateau_stress_mpa: 450" >"$work/$layout-plateau.yaml"
  [ "$(grep -c free_length_mm "$work/$layout-pitch.yaml")" = 2 ] || { echo "$robot: not two backbone lines" >&2; exit 2; }
done
for rig in vertical horizontal; do
  for layout in default compact; do
    for rods in pitch free plateau; do
      for shape in straight cc; do
        # Exit 1 (a point unstable or not converged) still writes its document: the table says so.
        "$cli" stiffness --rig "$rig" --robot "$work/$layout-$rods.yaml" --shape "$shape" --payloads-g 0,45.4,90.8,136.2 \
          --json >"$work/$rig-$layout-$rods-$shape.json" 2>"$work/$rig-$layout-$rods-$shape.err" || [ $? -eq 1 ]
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
for rig in ("vertical", "horizontal"):
  for layout in ("default", "compact"):
    for rods in ("pitch", "free", "plateau"):
        for shape in ("straight", "cc"):
            doc = json.loads((work / f"{rig}-{layout}-{rods}-{shape}.json").read_text())
            points = {round(p["payload_kg"] * 1000, 1): p for p in doc["points"]}
            cells, meets = [], True
            for payload, bound in zip((45.4, 90.8, 136.2), bounds[shape]):
                p = points[payload]
                d = p["deflection_m"] * 1000
                note = "" if p["status"] == "converged" and p["stable"] else f" ({p['status']}{'' if p['stable'] else ', unstable'})"
                meets = meets and d < bound
                cells.append(f"{d:.1f} ({d / bound:.1f}×){note}")
            # The tool's distance from the base axis (world Y through the base disk's centre).
            x, _, z = doc["unloaded_tool_W"]["position_m"]
            sag = f"{math.hypot(x, z) * 1000:.1f}" if shape == "straight" else "-"
            rods_text = {"pitch": "over the pitch", "free": "free length", "plateau": "free length, plateau"}[rods]
            rows.append(f"| {rig} | {layout} | {rods_text} | off | {'C-c' if shape == 'cc' else shape} | " + " | ".join(cells) +
                        f" | {sag} | {'yes' if meets else 'no'} |")
print("\n".join(rows))
EOF
)
header="Tool deflection [mm] (and its ratio to the paper's bound: < 8 mm up to 90.8 g, < 20 mm straight
and < 32 mm C-c at 136.2 g), motors holding their displacements, friction as the shape was set
(pull), each cable kept at or above half its pretension (the default tension floor); rods linear
over the pitch (the model before issue 16), linear over their free length (pitch − 3 mm: the
default robot) or over it on NiTi's 450 MPa plateau; unloaded sag: the unloaded straight arm's tool from the base axis [mm]. Made by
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
