#!/usr/bin/env bash
# Regenerate the bundled scenario set and its SUMO networks (what a fresh install runs on).
#
#   scripts/make_bundled.sh            # 15 scenarios, 3 of every default kind, seed 2024, and
#                                      # 4 of the hard kinds (overpass, uturn4), busy traffic, seed 2025
#   COUNT=20 SEED=7 HARD_COUNT=2 scripts/make_bundled.sh
#
# Writes networks/scenarios/synth-<seed>.tfrecord-00000-of-00001 (gzip) for both seeds, the manifest
# (networks/scenarios/manifest.json: id, kind, conflict of every scenario) and networks/<ID>/
# (p4p-sumo convert --all), after removing the previous set's scenario and network folders.
# Same COUNT and SEED give byte-identical scenario files. Fails if any network misses the
# converter's fidelity targets.
set -euo pipefail
cd "$(dirname "$0")/.."
COUNT="${COUNT:-15}"
SEED="${SEED:-2024}"
HARD_COUNT="${HARD_COUNT:-4}"
HARD_SEED="${HARD_SEED:-2025}"
HARD_KINDS="${HARD_KINDS:-overpass uturn4}"
# The scenario `p4p-sumo run` takes when neither --data nor --scenario is given (a signalised
# 4-way of seed 2024 with many conflicts); any other set falls back to its first scenario.
DEFAULT_ID="${DEFAULT_ID:-94e9f55fa7010e49}"
PY="${PYTHON:-python}"

if [[ -f networks/scenarios/manifest.json ]]; then
    "$PY" - <<'PY'
import json, shutil
from pathlib import Path
for s in json.loads(Path("networks/scenarios/manifest.json").read_text())["scenarios"]:
    shutil.rmtree(Path("networks") / s["scenario_id"], ignore_errors=True)
PY
fi
rm -rf networks/scenarios
mkdir -p networks/scenarios
"$PY" -m p4p_sumo.cli synth --out networks/scenarios --count "$COUNT" --seed "$SEED" --gzip --json \
    > /tmp/p4p-bundled-default.json
# A few scenarios of the hard kinds (an overpass, U-turn chains) with busy traffic (parked rows,
# pedestrian groups, fragmented tracks), in a file of their own so the default kinds' file stays
# byte-identical to a set made without them.
"$PY" -m p4p_sumo.cli synth --out networks/scenarios --count "$HARD_COUNT" --seed "$HARD_SEED" --kinds $HARD_KINDS \
    --traffic busy --gzip --json > /tmp/p4p-bundled-hard.json
"$PY" - <<'PY' > networks/scenarios/manifest.json
import json
parts = [json.load(open(f"/tmp/p4p-bundled-{name}.json")) for name in ("default", "hard")]
scenarios = [dict(s, traffic=traffic) for part, traffic in zip(parts, ("normal", "busy")) for s in part["scenarios"]]
m = {"out": "networks/scenarios", "seed": parts[0]["seed"], "hard_seed": parts[1]["seed"], "scenarios": scenarios,
     "conflict_share": sum(s["conflict"] for s in scenarios) / len(scenarios)}
print(json.dumps(m, indent=1, sort_keys=True))
PY
DEFAULT_ID="$DEFAULT_ID" "$PY" - <<'PY'
import json, os
from pathlib import Path
p = Path("networks/scenarios/manifest.json")
m = json.loads(p.read_text())
ids = [s["scenario_id"] for s in m["scenarios"]]
m["default_scenario_id"] = os.environ["DEFAULT_ID"] if os.environ["DEFAULT_ID"] in ids else ids[0]
p.write_text(json.dumps(m, indent=1, sort_keys=True) + "\n")
PY
"$PY" -m p4p_sumo.cli convert --data networks/scenarios --all --force --out networks --json > /tmp/p4p-bundled-convert.json
"$PY" - <<'PY'
import json, sys
from p4p_sumo.synth.network import meets_targets
d = json.load(open("/tmp/p4p-bundled-convert.json"))
bad = [(r["scenario_id"], meets_targets(r)) for r in d["results"] if meets_targets(r)] + \
      [(f["scenario_id"], [f["message"]]) for f in d["failures"]]
for sid, why in bad:
    print(f"{sid}: {'; '.join(why)}", file=sys.stderr)
worst = max(r["path_error_max_m"] for r in d["results"])
print(f"bundled: {d['converted']} converted, {d['failed']} failed, path_error_max_m {worst}, "
      f"min conflict_coverage {min(r['conflict_coverage'] for r in d['results'])}, "
      f"min route_coverage {min(r['route_coverage'] for r in d['results'])}")
sys.exit(1 if bad else 0)
PY
