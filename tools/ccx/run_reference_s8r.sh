#!/usr/bin/env bash
# CalculiX S8R reference eigenfrequencies (issue 3): the shipped meshes' geometry meshed by gmsh
# as second-order quads (8-node, Blossom recombination of the generator's own Frontal-Delaunay
# triangles; the few triangles it leaves become S6), which ccx expands into C3D20R bricks, far
# less stiff in bending than the S6 wedges of run_reference.sh. Test-time reference only.
#
#   tools/ccx/run_reference_s8r.sh                                 # bogie_frame, levels 1.4 1.0
#   tools/ccx/run_reference_s8r.sh --levels "1.4 1.0 0.7" --meshes "bogie_frame rear_subframe"
#
# For each size factor F: tools/mesh/<mesh>.geo with Mesh.RecombineAll = 1,
# Mesh.ElementOrder = 2, Mesh.SecondOrderIncomplete = 1 appended (Mesh.Algorithm = 8 crashes
# gmsh 4.8.4 on these geometries, so the generator's Algorithm 6 stays), the y >= 0 half
# mirrored, parts and thicknesses as run_reference.sh (ccx_modes.py inp-msh), ccx on one
# thread, eigenvalues to tests/data/solve/ccx/<mesh>_s8r_sf<F>.csv, then
# <mesh>_s8r_summary.csv over all S8R levels present (Richardson from sqrt(corner nodes)).
# Needs gmsh 4.8.4, calculix-ccx 2.20, python3 >= 3.11 (stdlib).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
prog="run_reference_s8r.sh"
levels="1.4 1.0"
meshes="bogie_frame"
# shellcheck source=reference_common.sh
source "$here/reference_common.sh"
ccx_parse_args "$@"
ccx_setup

for f in $levels; do
  lvl="$work/sf$f"
  mkdir -p "$lvl"
  for name in $meshes; do
    read -r scenario mesh_name <<<"$(scenario_of "$name")"
    msh="$lvl/${name}_quad8.msh"
    if [[ ! -s "$msh" ]]; then
      # The generator with the quad options appended (its Include of plates.geo is resolved
      # next to the copy).
      cp "$repo/tools/mesh/plates.geo" "$lvl/plates.geo"
      { cat "$repo/tools/mesh/$name.geo"
        printf 'Mesh.RecombineAll = 1;\nMesh.ElementOrder = 2;\nMesh.SecondOrderIncomplete = 1;\n'
      } >"$lvl/${name}_quad8.geo"
      gmsh "$lvl/${name}_quad8.geo" -2 -format msh41 -nt 1 -v 2 -setnumber size_factor "$f" \
        -o "$msh" >"$lvl/$name.gmsh.log" 2>&1 || true
      if grep -q "Error" "$lvl/$name.gmsh.log" || [[ ! -s "$msh" ]]; then
        cat "$lvl/$name.gmsh.log" >&2; echo "run_reference_s8r.sh: gmsh failed for $name" >&2; exit 1
      fi
    fi
    stem="$lvl/${name}_s8r"
    info="$(python3 "$here/ccx_modes.py" inp-msh "$scenario" "$mesh_name" "$msh" "$stem.inp" --mirror-y --modes 40)"
    echo "$info"
    ccx_run "$lvl" "${name}_s8r" "$name" "$f"
    corner="$(sed -n 's/.*(\([0-9]*\) corner).*/\1/p' <<<"$info" | head -1)"
    python3 "$here/ccx_modes.py" dat "$stem.dat" "$out/${name}_s8r_sf$f.csv" --comment \
      "ccx $ccx_version S8R, $name size_factor $f (gmsh $gmsh_version, tools/mesh/$name.geo, quads): $corner corner nodes, ${info#*: }; $eqs equations; ${secs} s on 1 thread; tools/ccx/run_reference_s8r.sh"
    echo "  ccx $name size factor $f: $eqs equations, ${secs} s"
  done
done

ccx_summaries s8r --element S8R --reference "$out/{name}_s8r_reference.csv"
