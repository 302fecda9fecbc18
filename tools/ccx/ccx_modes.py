#!/usr/bin/env python3
"""CalculiX (ccx) reference eigenfrequencies for the shipped plate meshes: S6 shells.

Subcommands (python3 standard library only, Python >= 3.11 for tomllib):

  inp SCENARIO.toml MESH_NAME MESH.obj OUT.inp [--modes N]
      Second-order (6-node triangle) version of a first-order OBJ mesh by inserting one node at
      the midpoint of every edge (the plates are flat, so this is the gmsh -order 2 mesh of the
      same geometry), written as a free-free ccx *FREQUENCY deck: S6 shells, one *SHELL SECTION
      per part with the scenario's thickness and material, no offset (mid-surface, as our
      model), no boundary conditions. Element connectivity keeps the OBJ's orientation (each
      planar plate is consistently oriented by msh_to_obj.py; ccx needs consistent normals only
      within a plate, where it averages them, and makes knots at folds).
  inp-msh SCENARIO.toml MESH_NAME MESH.msh OUT.inp [--modes N] [--mirror-y]
      The same deck from a gmsh second-order msh 4.1 file (8-node quads, gmsh
      Mesh.ElementOrder = 2 with Mesh.SecondOrderIncomplete = 1, and the few 6-node triangles
      that recombination leaves): S8R for the quads, S6 for the triangles, parts from the
      Physical Surface names. Every element is oriented along the same reference direction as
      tools/mesh/msh_to_obj.py (consistent normals within each flat plate); with --mirror-y
      the y >= 0 half model is reflected in y = 0 and welded on the plane, as msh_to_obj.py.
  dat RUN.dat OUT.csv
      Parses ccx's eigenvalue table into mode,frequency_hz (negative eigenvalues, the rigid
      modes' round-off, give negative frequencies -sqrt(-lambda)/2pi).
  summary CSV [CSV ...] --rigid 6 --elastic 30 [--reference OUT.csv]
      (OUT.csv: mode, finest_hz, extrapolated_hz, what the gtest reads)
      Per elastic mode, the frequencies of the levels (coarse to fine), the last change in %,
      and a Richardson extrapolation from the last three levels (observed order p from the
      three, h ratios taken from sqrt(node counts) recorded in each CSV's header), as CSV.
  compare --ours LABEL=CSV ... --ccx CSV ...
      Markdown table of our levels against the ccx levels and their extrapolation.

Frequencies are in Hz, SI input (m, Pa, kg/m^3).
"""

import argparse
import math
import re
import sys
import tomllib


def read_obj(path):
    """Returns (vertices [(x, y, z)], parts {name: [(a, b, c)] 0-based}) in file order."""
    verts, parts, current = [], {}, None
    with open(path, encoding="ascii") as f:
        for line in f:
            v = line.split()
            if not v:
                continue
            if v[0] == "v":
                verts.append(tuple(float(c) for c in v[1:4]))
            elif v[0] in ("o", "g"):
                current = v[1]
                parts.setdefault(current, [])
            elif v[0] == "f":
                idx = [int(t.split("/")[0]) - 1 for t in v[1:]]
                if len(idx) != 3:
                    raise SystemExit(f"{path}: face with {len(idx)} vertices, expected triangles")
                parts.setdefault(current or "default", []).append(tuple(idx))
    return verts, parts


def scenario_parts(scenario_path, mesh_name):
    """{part: (thickness, (E, nu, rho), material name)} of mesh `mesh_name` in the scenario."""
    with open(scenario_path, "rb") as f:
        sc = tomllib.load(f)
    mats = sc.get("materials", {})
    for m in sc.get("mesh", []):
        if m.get("name") == mesh_name:
            out = {}
            for part, spec in m.get("parts", {}).items():
                mat = mats[spec["material"]]
                out[part] = (float(spec["thickness"]), (float(mat["E"]), float(mat["nu"]),
                             float(mat["rho"])), spec["material"])
            return out
    raise SystemExit(f"{scenario_path}: no [[mesh]] named '{mesh_name}'")


def write_inp(scenario, mesh_name, obj, out, modes):
    verts, parts = read_obj(obj)
    props = scenario_parts(scenario, mesh_name)
    missing = [p for p in parts if p not in props]
    if missing:
        raise SystemExit(f"{obj}: parts {missing} have no thickness in {scenario}")
    nodes = list(verts)
    mid = {}

    def midpoint(a, b):
        key = (a, b) if a < b else (b, a)
        if key not in mid:
            pa, pb = verts[a], verts[b]
            nodes.append(tuple(0.5 * (pa[i] + pb[i]) for i in range(3)))
            mid[key] = len(nodes) - 1
        return mid[key]

    elements = {}
    for part, tris in parts.items():
        elements[part] = [(a, b, c, midpoint(a, b), midpoint(b, c), midpoint(c, a))
                          for a, b, c in tris]
    lines = [f"** {obj}: {len(verts)} corner + {len(mid)} midside nodes, "
             f"{sum(len(t) for t in parts.values())} S6 elements (tools/ccx/ccx_modes.py)",
             "*NODE, NSET=NALL"]
    lines += [f"{i + 1}, {x:.9g}, {y:.9g}, {z:.9g}" for i, (x, y, z) in enumerate(nodes)]
    eid = 0
    for part in parts:
        lines.append(f"*ELEMENT, TYPE=S6, ELSET={part.upper()}")
        for e in elements[part]:
            eid += 1
            lines.append(f"{eid}, " + ", ".join(str(n + 1) for n in e))
    used_mats = {}
    for part in parts:
        t, emr, name = props[part]
        used_mats[name] = emr
    for name, (e, nu, rho) in used_mats.items():
        lines += [f"*MATERIAL, NAME={name.upper()}", "*ELASTIC", f"{e:.9g}, {nu:.9g}",
                  "*DENSITY", f"{rho:.9g}"]
    for part in parts:
        t, _, name = props[part]
        lines += [f"*SHELL SECTION, ELSET={part.upper()}, MATERIAL={name.upper()}", f"{t:.9g}"]
    lines += ["*STEP", "*FREQUENCY", f"{modes}", "*END STEP"]
    with open(out, "w", encoding="ascii", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    print(f"ccx_modes: {out}: {len(nodes)} nodes ({len(verts)} corner), "
          f"{eid} S6 elements, {len(parts)} parts")


def read_msh2(path, mirror):
    """(nodes [(x, y, z)], corner node count, parts {name: [element 0-based node tuple]}) of a
    second-order gmsh msh 4.1 surface mesh: 8-node quads (type 16) and 6-node triangles
    (type 9), gmsh node order (corners, then edge midpoints). Elements are oriented along
    msh_to_obj.kReference; with mirror the y >= 0 half is reflected in y = 0."""
    import os
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "mesh"))
    import msh_to_obj as mo
    sec = mo.read_sections(path)
    names = mo.parse_physical_names(sec.get("PhysicalNames", ["0"]))
    surf_phys = mo.parse_surface_physicals(sec["Entities"])
    nodes = mo.parse_nodes(sec["Nodes"])
    lines = sec["Elements"]
    n_blocks = int(lines[0].split()[0])
    pos, elems = 1, []
    n_corner = {16: 4, 9: 3}
    for _ in range(n_blocks):
        dim, entity, etype, count = (int(v) for v in lines[pos].split())
        if dim == 2:
            if etype not in n_corner:
                raise SystemExit(f"{path}: surface {entity}: element type {etype}, expected 16 "
                                 "(8-node quad) or 9 (6-node triangle)")
            phys = surf_phys.get(entity, [])
            if len(phys) != 1 or phys[0] not in names:
                raise SystemExit(f"{path}: surface {entity} is not in exactly one named "
                                 "Physical Surface")
            for line in lines[pos + 1: pos + 1 + count]:
                v = [int(t) for t in line.split()]
                elems.append((names[phys[0]], etype, tuple(v[1:])))
        pos += 1 + count
    used = sorted({t for _, _, e in elems for t in e})
    index = {tag: i for i, tag in enumerate(used)}
    coords = [nodes[t] for t in used]
    corner = {index[t] for _, et, e in elems for t in e[:n_corner[et]]}
    elems = [(part, et, tuple(index[t] for t in e)) for part, et, e in elems]
    if mirror:
        image = []
        for i in range(len(coords)):
            x, y, z = coords[i]
            if y < -mo.kPlaneTol:
                raise SystemExit(f"{path}: node at y = {y} < 0: --mirror-y needs a half model")
            if abs(y) <= mo.kPlaneTol:
                coords[i] = (x, 0.0, z)
                image.append(i)
            else:
                image.append(len(coords))
                coords.append((x, -y, z))
        corner |= {image[i] for i in corner}
        elems += [(part, et, tuple(image[t] for t in e)) for part, et, e in list(elems)]

    def oriented(et, e):
        a, b, c = (coords[t] for t in e[:3])
        if et == 16:  # normal from the diagonals (1-3) x (2-4)
            d = coords[e[3]]
            u = [c[i] - a[i] for i in range(3)]
            w = [d[i] - b[i] for i in range(3)]
        else:
            u = [b[i] - a[i] for i in range(3)]
            w = [c[i] - a[i] for i in range(3)]
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        if sum(n[i] * mo.kReference[i] for i in range(3)) >= 0:
            return e
        if et == 16:  # corners 1 4 3 2, midsides 41 34 23 12
            return (e[0], e[3], e[2], e[1], e[7], e[6], e[5], e[4])
        return (e[0], e[2], e[1], e[5], e[4], e[3])

    parts = {}
    for part, et, e in elems:
        parts.setdefault(part, []).append((et, oriented(et, e)))
    return coords, len(corner), parts


def write_inp_msh(scenario, mesh_name, msh, out, modes, mirror):
    coords, n_corner, parts = read_msh2(msh, mirror)
    props = scenario_parts(scenario, mesh_name)
    missing = [p for p in parts if p not in props]
    if missing:
        raise SystemExit(f"{msh}: parts {missing} have no thickness in {scenario}")
    n_quad = sum(1 for es in parts.values() for et, _ in es if et == 16)
    n_tri = sum(1 for es in parts.values() for et, _ in es if et == 9)
    lines = [f"** {msh}: {len(coords)} nodes ({n_corner} corner), {n_quad} S8R + {n_tri} S6 "
             "elements (tools/ccx/ccx_modes.py inp-msh)", "*NODE, NSET=NALL"]
    lines += [f"{i + 1}, {x:.9g}, {y:.9g}, {z:.9g}" for i, (x, y, z) in enumerate(coords)]
    eid = 0
    for part in sorted(parts):
        for et, typ in ((16, "S8R"), (9, "S6")):
            es = [e for t, e in parts[part] if t == et]
            if not es:
                continue
            lines.append(f"*ELEMENT, TYPE={typ}, ELSET={part.upper()}")
            for e in es:
                eid += 1
                lines.append(f"{eid}, " + ", ".join(str(n + 1) for n in e))
    used_mats = {}
    for part in parts:
        t, emr, name = props[part]
        used_mats[name] = emr
    for name, (e, nu, rho) in used_mats.items():
        lines += [f"*MATERIAL, NAME={name.upper()}", "*ELASTIC", f"{e:.9g}, {nu:.9g}",
                  "*DENSITY", f"{rho:.9g}"]
    for part in sorted(parts):
        t, _, name = props[part]
        lines += [f"*SHELL SECTION, ELSET={part.upper()}, MATERIAL={name.upper()}", f"{t:.9g}"]
    lines += ["*STEP", "*FREQUENCY", f"{modes}", "*END STEP"]
    with open(out, "w", encoding="ascii", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    print(f"ccx_modes: {out}: {len(coords)} nodes ({n_corner} corner), "
          f"{n_quad} S8R + {n_tri} S6 elements, {len(parts)} parts")


def read_dat(path):
    """[(mode, frequency Hz)] from the first eigenvalue table of a ccx .dat file."""
    rows, in_table = [], False
    row = re.compile(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$")
    with open(path, encoding="latin-1") as f:
        for line in f:
            if "E I G E N V A L U E   O U T P U T" in line:
                if rows:
                    break
                in_table = True
                continue
            if in_table:
                if "P A R T I C I P" in line or "E F F E C T" in line:
                    break
                m = row.match(line)
                if m:
                    lam = float(m.group(2))
                    f_hz = math.copysign(math.sqrt(abs(lam)) / (2 * math.pi), lam)
                    rows.append((int(m.group(1)), f_hz))
    if not rows:
        raise SystemExit(f"{path}: no eigenvalue output found")
    return rows


def write_csv(path, rows, comment):
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write(f"# {comment}\nmode,frequency_hz\n")
        for m, fr in rows:
            f.write(f"{m},{fr:.6f}\n")


def read_csv(path):
    header, rows = [], []
    with open(path, encoding="ascii") as f:
        for line in f:
            if line.startswith("#"):
                header.append(line[1:].strip())
            elif line[0].isdigit():
                m, fr = line.strip().split(",")
                rows.append(float(fr))
    nodes = None
    for h in header:
        m = re.search(r"(\d+) corner nodes", h)
        if m:
            nodes = int(m.group(1))
    return rows, nodes


def richardson(f1, f2, f3, r12, r23):
    """Extrapolated value and observed order from three levels (h ratios r12 = h1/h2,
    r23 = h2/h3), or (None, None) when the changes do not shrink monotonically."""
    d1, d2 = f2 - f1, f3 - f2
    if d1 == 0 or d2 == 0 or d1 * d2 < 0 or abs(d2) >= abs(d1):
        return None, None
    # Equal ratios: p = ln(d1/d2)/ln r; unequal ones: solve d1/d2 = r23^p (r12^p - 1)/(r23^p - 1)
    # by bisection on p in (0.3, 8).
    target = d1 / d2

    def g(p):
        return r23 ** p * (r12 ** p - 1) / (r23 ** p - 1) - target

    lo, hi = 0.3, 8.0
    if g(lo) * g(hi) > 0:
        return None, None
    for _ in range(100):
        midp = 0.5 * (lo + hi)
        if g(lo) * g(midp) <= 0:
            hi = midp
        else:
            lo = midp
    p = 0.5 * (lo + hi)
    return f3 + d2 / (r23 ** p - 1), p


def summary(csvs, rigid, elastic, reference=None, element="S6"):
    data = [read_csv(c) for c in csvs]
    ref_rows = []
    head = ["elastic_mode"] + [f"level{i}" for i in range(len(csvs))] + ["last_change_pct"]
    if len(csvs) >= 3:
        head += ["richardson_hz", "order", "finest_vs_extrapolated_pct"]
    print("# " + "; ".join(f"level{i} = {c} ({d[1]} corner nodes)" for i, (c, d) in
                          enumerate(zip(csvs, data))))
    print(",".join(head))
    for k in range(elastic):
        fs = [d[0][rigid + k] for d in data]
        row = [str(k + 1)] + [f"{v:.3f}" for v in fs]
        row.append(f"{100 * (fs[-1] - fs[-2]) / fs[-1]:+.3f}" if len(fs) > 1 else "")
        if len(csvs) >= 3:
            n1, n2, n3 = (d[1] for d in data[-3:])
            ext, p = richardson(fs[-3], fs[-2], fs[-1], math.sqrt(n2 / n1), math.sqrt(n3 / n2))
            if ext is None:
                row += ["", "", ""]
            else:
                row += [f"{ext:.3f}", f"{p:.2f}", f"{100 * (fs[-1] - ext) / ext:+.3f}"]
        else:
            ext = None
        ref_rows.append((k + 1, fs[-1], ext if ext is not None else fs[-1]))
        print(",".join(row))
    if reference:
        with open(reference, "w", encoding="ascii", newline="\n") as f:
            script = "run_reference.sh" if element == "S6" else f"run_reference_{element.lower()}.sh"
            f.write(f"# CalculiX {element} reference, elastic modes (the {rigid} rigid ones dropped): finest level "
                    f"{csvs[-1]} and the Richardson value of the last three levels (the finest where the "
                    f"changes do not shrink monotonically); tools/ccx/{script}\n"
                    "mode,finest_hz,extrapolated_hz\n")
            for k, v, e in ref_rows:
                f.write(f"{k},{v:.3f},{e:.3f}\n")


def compare(ours, ccx, rigid, elastic, element="S6"):
    """Markdown table: elastic mode, ours per level (label=csv), ccx per level, ccx Richardson
    value, the finest of ours against the ccx extrapolation (or the finest ccx level when
    the extrapolation is not defined) in %, and how far the finest of ours lies outside the
    interval between ccx's finest level and its extrapolation, in % (0 inside). Modes are paired by order: both lists are sorted,
    so a near-degenerate pair whose order swaps between solvers compares each with the nearest
    of the two."""
    o = [(lab, read_csv(path)) for lab, path in (x.split("=", 1) for x in ours)]
    c = [read_csv(path) for path in ccx]
    clab = [re.sub(r".*_(sf[0-9.]+)\.csv$", r"\1", path) for path in ccx]
    head = (["mode"] + [f"ours {lab} ({d[1]} n)" for lab, d in o]
            + [f"ccx {element} {lab} ({d[1]} n)" for lab, d in zip(clab, c)]
            + ["ccx extrap.", "ours - ccx (%)", "outside interval (%)"])
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    worst = worst_out = 0.0
    for k in range(elastic):
        of = [d[0][k] for _, d in o]  # ours: elastic modes only
        cf = [d[0][rigid + k] for d in c]
        ref = cf[-1]
        ext = None
        if len(c) >= 3:
            n1, n2, n3 = (d[1] for d in c[-3:])
            ext, _ = richardson(cf[-3], cf[-2], cf[-1], math.sqrt(n2 / n1), math.sqrt(n3 / n2))
        if ext is not None:
            ref = ext
        diff = 100 * (of[-1] - ref) / ref
        worst = max(worst, abs(diff))
        lo, hi = min(ref, cf[-1]), max(ref, cf[-1])
        out = 100 * ((of[-1] - hi) / hi if of[-1] > hi else (of[-1] - lo) / lo if of[-1] < lo else 0.0)
        worst_out = max(worst_out, abs(out))
        print("| " + " | ".join([str(k + 1)] + [f"{v:.2f}" for v in of] + [f"{v:.2f}" for v in cf]
                                + [f"{ext:.2f}" if ext is not None else "-", f"{diff:+.2f}", f"{out:+.2f}"]) + " |")
    print(f"\nworst |ours - ccx| over elastic modes 1-{elastic}: {worst:.2f} %; "
          f"worst outside ccx's interval: {worst_out:.2f} %")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("inp")
    a.add_argument("scenario")
    a.add_argument("mesh_name")
    a.add_argument("obj")
    a.add_argument("out")
    a.add_argument("--modes", type=int, default=40)
    a2 = sub.add_parser("inp-msh")
    a2.add_argument("scenario")
    a2.add_argument("mesh_name")
    a2.add_argument("msh")
    a2.add_argument("out")
    a2.add_argument("--modes", type=int, default=40)
    a2.add_argument("--mirror-y", action="store_true")
    b = sub.add_parser("dat")
    b.add_argument("dat")
    b.add_argument("csv")
    b.add_argument("--comment", default="")
    c = sub.add_parser("summary")
    c.add_argument("csv", nargs="+")
    c.add_argument("--rigid", type=int, default=6)
    c.add_argument("--elastic", type=int, default=30)
    c.add_argument("--reference", help="also write mode,frequency_hz,extrapolated here")
    c.add_argument("--element", default="S6", help="element named in the reference file's header")
    d = sub.add_parser("compare")
    d.add_argument("--ours", nargs="+", required=True, help="LABEL=CSV, coarse to fine")
    d.add_argument("--ccx", nargs="+", required=True, help="ccx CSVs, coarse to fine")
    d.add_argument("--rigid", type=int, default=6)
    d.add_argument("--elastic", type=int, default=30)
    d.add_argument("--element", default="S6", help="ccx element named in the table head")
    args = ap.parse_args()
    if args.cmd == "inp":
        write_inp(args.scenario, args.mesh_name, args.obj, args.out, args.modes)
    elif args.cmd == "inp-msh":
        write_inp_msh(args.scenario, args.mesh_name, args.msh, args.out, args.modes, args.mirror_y)
    elif args.cmd == "dat":
        write_csv(args.csv, read_dat(args.dat), args.comment or f"ccx {args.dat}")
    elif args.cmd == "summary":
        summary(args.csv, args.rigid, args.elastic, args.reference, args.element)
    else:
        compare(args.ours, args.ccx, args.rigid, args.elastic, args.element)
    return 0


if __name__ == "__main__":
    sys.exit(main())
