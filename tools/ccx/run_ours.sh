#!/usr/bin/env bash
# Our side of the CalculiX comparison (issue 3): nvhreport's free-free shell modes of the bogie
# frame and rear subframe at several mesh refinements, and the table against the ccx S6
# reference files in tests/data/solve/ccx/ (made by tools/ccx/run_reference.sh).
#
#   tools/ccx/run_ours.sh --build build                     # levels 2.0 1.0 0.7 0.5
#   tools/ccx/run_ours.sh --build build --levels "1.0 0.5" --meshes rear_subframe --keep /tmp/ours
#   tools/ccx/run_ours.sh --build build --levels "1.0 0.7 0.5" --bending mindlin --element s8r
#
# --bending dkt|mindlin and --junctions shared|released select our shell variant (the scenario
# keys shell_bending and shell_junctions); --element s6|s8r the CalculiX reference files.
# Meshes: as run_reference.sh (gmsh at size factor F, F = 1 the shipped mesh). Our solve runs in
# the test binary's study hook (CcxReference.StudyMeshFromEnvironment, model = shells only, the
# scenarios' thicknesses). Prints, per mesh, a markdown table: elastic mode, ours per level,
# ccx per level and its Richardson value, and ours (finest) against ccx (extrapolated) in %.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
levels="2.0 1.0 0.7 0.5"
meshes="bogie_frame rear_subframe"
build="$repo/build"
keep=""
bending="dkt"
junctions="shared"
element="s6"

while [[ $# -gt 0 ]]; do
  case "$1" in
    --levels) levels="$2"; shift 2 ;;
    --meshes) meshes="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    --bending) bending="$2"; shift 2 ;;
    --junctions) junctions="$2"; shift 2 ;;
    --element) element="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run_ours.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

tests="$build/tests/nvh_tests"
[[ -x "$tests" ]] || { echo "run_ours.sh: $tests not built" >&2; exit 1; }
if [[ -n "$keep" ]]; then
  work="$keep"; mkdir -p "$work"
else
  work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
fi

for f in $levels; do
  lvl="$work/sf$f"
  mkdir -p "$lvl"
  for name in $meshes; do
    if [[ "$f" == "1" || "$f" == "1.0" ]]; then
      cp "$repo/meshes/$name.obj" "$lvl/$name.obj"
    elif [[ ! -s "$lvl/$name.obj" ]]; then
      command -v gmsh >/dev/null || { echo "run_ours.sh: gmsh not found" >&2; exit 1; }
      gmsh "$repo/tools/mesh/$name.geo" -2 -format msh41 -nt 1 -v 2 -setnumber size_factor "$f" \
        -o "$lvl/$name.msh" >"$lvl/$name.gmsh.log" 2>&1 || true
      if grep -q "Error" "$lvl/$name.gmsh.log" || [[ ! -s "$lvl/$name.msh" ]]; then
        cat "$lvl/$name.gmsh.log" >&2; echo "run_ours.sh: gmsh failed for $name" >&2; exit 1
      fi
      python3 "$repo/tools/mesh/msh_to_obj.py" "$lvl/$name.msh" "$lvl/$name.obj" --mirror-y >/dev/null
    fi
    variant="${name}_ours_${bending}_${junctions}"
    if [[ ! -s "$lvl/$variant.csv" ]]; then
      t0=$(date +%s)
      NVH_CCX_STUDY_BENDING="$bending" NVH_CCX_STUDY_JUNCTION="$junctions" \
      NVH_CCX_STUDY_OBJ="$lvl/$name.obj" NVH_CCX_STUDY_CSV="$lvl/$variant.csv" \
        "$tests" --gtest_filter=CcxReference.StudyMeshFromEnvironment >"$lvl/$variant.log" 2>&1 || {
          cat "$lvl/$variant.log" >&2; exit 1; }
      echo "ours $name size factor $f: $(grep -c '^v ' "$lvl/$name.obj") nodes, $(( $(date +%s) - t0 )) s" >&2
    fi
  done
done

for name in $meshes; do
  ours=()
  for f in $levels; do ours+=("sf$f=$work/sf$f/${name}_ours_${bending}_${junctions}.csv"); done
  mapfile -t ccx < <(ls "$repo/tests/data/solve/ccx/${name}_${element}"_sf*.csv | sed 's/.*_sf\(.*\)\.csv$/\1 &/' | sort -rn | cut -d' ' -f2)
  echo "## $name (ours: $bending, $junctions junctions; ccx ${element^^})"
  python3 "$here/ccx_modes.py" compare --ours "${ours[@]}" --ccx "${ccx[@]}" --element "${element^^}"
done
