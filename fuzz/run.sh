#!/bin/bash
# make fuzz: every harness of fuzz/ for FUZZ_SECONDS (default 60) on seeds from tests/ and
# ../shared/data ($GRIDNBV_DATA), one after another. Findings (crash-*, leak-*, timeout-*, oom-*)
# land in BUILD/fuzz/findings/NAME/; the table of executions and coverage in BUILD/fuzz/report.md
# ($FUZZ_REPORT names another; FUZZ_TARGETS a subset). The corpus grows in BUILD/fuzz/corpus/NAME.
# Exit status 1 if any harness found something.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build-fuzz}" && pwd)
SECONDS_EACH=${FUZZ_SECONDS:-60}
DATA=${GRIDNBV_DATA:-$ROOT/../shared/data}
TARGETS=${FUZZ_TARGETS:-"ply pcd text_cloud poses world_yaml ros_map plan_image sdf mesh config suite"}
OUT=$BUILD/fuzz
mkdir -p "$OUT"
HOSTILE=$ROOT/tests/fixtures/hostile

# Seeds: small files only (libFuzzer's max_len follows the largest seed).
seed() {  # seed NAME FILE [PREFIX_BYTE]: copies FILE into NAME's seeds, after an optional byte
  local dir=$SEEDS/$1 f=$2 b=${3:-}
  [ -f "$f" ] || return 0
  [ "$(stat -c %s "$f")" -le 262144 ] || return 0
  mkdir -p "$dir"
  local to=$dir/$(basename "$f")$b
  if [ -n "$b" ]; then { printf "\\x$(printf %02x "$b")"; cat "$f"; } > "$to"; else cp "$f" "$to"; fi
}
SEEDS=$OUT/seeds.$$  # one set per invocation: two may run side by side on disjoint targets
REPORT=$OUT/${FUZZ_REPORT:-report.md}
trap 'rm -rf "$SEEDS"' EXIT
for f in "$HOSTILE"/*.ply; do seed ply "$f"; done
for f in "$HOSTILE"/*.pcd "$DATA"/scans/pcl-bunny/*.pcd; do seed pcd "$f"; done
# The first lines of the real text clouds (the whole files are megabytes), the 3DTK pose after a NUL.
for f in "$DATA"/scans/libpointmatcher-car/car_cloud40{0,1}.csv; do
  [ -f "$f" ] && head -40 "$f" > "$OUT/$(basename "$f")" && seed text_cloud "$OUT/$(basename "$f")" 0
done
if [ -f "$DATA/scans/3dtk-dat/scan001.3d" ]; then
  { head -40 "$DATA/scans/3dtk-dat/scan001.3d"; printf '\0'; cat "$DATA/scans/3dtk-dat/scan001.frames"; } > "$OUT/scan001.3d"
  seed text_cloud "$OUT/scan001.3d" 1
  { head -40 "$DATA/scans/3dtk-dat/scan001.3d"; printf '\0'; cat "$DATA/scans/3dtk-dat/scan001.pose"; } > "$OUT/scan001p.3d"
  seed text_cloud "$OUT/scan001p.3d" 2
fi
printf 'x,y,z,roll_deg,pitch_deg,yaw_deg\n0,0,0.8,0,0,0\n1.5,2,0.8,0,0,90\n' > "$OUT/poses.csv"
printf '0 0 0 0.8 0 0 0 1\n1.5 1.5 2 0.8 0 0 0.7071068 0.7071068\n' > "$OUT/poses.tum"
seed poses "$OUT/poses.csv"
seed poses "$OUT/poses.tum"
seed poses "$DATA/scans/libpointmatcher-car/carCloudList.csv"
for f in "$ROOT"/worlds/*.yaml "$HOSTILE"/{alias,km3,yaw,dup}.yaml; do seed world_yaml "$f"; done
for f in "$DATA"/floorplans/mit-racecar/*.yaml "$HOSTILE"/res_*.yaml "$HOSTILE"/black.yaml; do
  seed ros_map "$f" 0
done
for f in "$HOSTILE"/*.pgm; do seed ros_map "$f" 1; seed plan_image "$f" 1; done
for f in "$HOSTILE"/huge.png "$DATA"/floorplans/ipa-room-segmentation/Freiburg52_scan.png; do
  seed plan_image "$f" 0
done
for f in "$HOSTILE"/bigbox.sdf $(find "$DATA"/models3d -name '*.sdf' -size -20k 2>/dev/null | head -20); do
  seed sdf "$f"
done
while read -r f; do
  case "${f,,}" in
    *.obj) seed mesh "$f" 0 ;; *.stl) seed mesh "$f" 1 ;; *.dae) seed mesh "$f" 3 ;;
  esac
done < <(find "$DATA"/models3d -type f \( -iname '*.obj' -o -iname '*.stl' -o -iname '*.dae' \) -size -64k 2>/dev/null | head -20)
"$BUILD"/bin/gridnbv config --dump > "$OUT/config.yaml" 2>/dev/null ||
  printf 'scanner:\n  lines: 90\n' > "$OUT/config.yaml"
for f in "$OUT/config.yaml" "$HOSTILE"/{complex,threads}.yaml; do seed config "$f"; done
for f in "$ROOT"/bench/suites/*.yaml; do seed suite "$f"; done

printf '| target | seconds | executions | coverage (edges) | features | corpus | findings |\n' > "$REPORT"
printf '| --- | --- | --- | --- | --- | --- | --- |\n' >> "$REPORT"
found=0
for t in $TARGETS; do
  exe=$BUILD/bin/fuzz_$t
  [ -x "$exe" ] || { echo "fuzz: $exe not built (make fuzz builds it)"; exit 1; }
  mkdir -p "$OUT/corpus/$t" "$OUT/findings/$t" "$SEEDS/$t"
  log=$OUT/$t.log
  echo "== fuzz_$t for ${SECONDS_EACH} s"
  ( cd "$OUT" && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$ROOT/fuzz/lsan.supp "$exe" -max_total_time="$SECONDS_EACH" -timeout=20 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$OUT/findings/$t/" \
      "$OUT/corpus/$t" "$SEEDS/$t" > "$log" 2>&1 )
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  corpus=$(ls "$OUT/corpus/$t" | wc -l)
  # slow-unit-* files are inputs over 10 s, kept to look at; findings are the others
  n=$(ls "$OUT/findings/$t" | grep -cv '^slow-unit-')
  [ "$n" -gt 0 ] && found=1 && tail -30 "$log"
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$t" "$SECONDS_EACH" "${runs:-?}" "${cov:-?}" \
    "${ft:-?}" "$corpus" "$n" >> "$REPORT"
  tail -1 "$REPORT"
done
echo "fuzz: report in $REPORT"
exit $found
