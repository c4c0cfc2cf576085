# pyNastran's reading of `asefin export nastran fixtures/reference-fin.toml` (sol145.bdf,
# large field): one line per number, card,id,field,value, for tests/it/nastran_export.rs.
# Run: python3 read_export_pynastran.py DIR/sol145.bdf > pynastran_export.csv
import sys
from pyNastran.bdf.bdf import BDF
m = BDF(debug=False)
m.read_bdf(sys.argv[1], xref=False)
out = []
def put(card, i, field, v):
    out.append(f"{card},{i},{field},{float(v)!r}")
for i, g in sorted(m.nodes.items()):
    for k, x in enumerate(g.xyz):
        put("GRID", i, f"x{k+1}", x)
for i, e in sorted(m.elements.items()):
    if e.type == "CQUAD4":
        for k, n in enumerate(e.nodes):
            put("CQUAD4", i, f"g{k+1}", n)
        put("CQUAD4", i, "pid", e.pid)
    elif e.type == "CELAS2":
        put("CELAS2", i, "k", e.k)
for i, p in sorted(m.properties.items()):
    if p.type == "PSHELL":
        put("PSHELL", i, "t", p.t)
for i, mat in sorted(m.materials.items()):
    put("MAT1", i, "e", mat.e); put("MAT1", i, "nu", mat.nu); put("MAT1", i, "rho", mat.rho)
for i, c in sorted(m.caeros.items()):
    for k, x in enumerate(list(c.p1) + [c.x12] + list(c.p4) + [c.x43]):
        put("CAERO1", i, f"f{k+10}", x)
    put("CAERO1", i, "nspan", c.nspan); put("CAERO1", i, "nchord", c.nchord)
put("AERO", 0, "refc", m.aero.cref); put("AERO", 0, "rhoref", m.aero.rho_ref)
for n, mk in enumerate(m.mkaeros):
    for k, x in enumerate(mk.machs):
        put("MKAERO1", n + 1, f"m{k+1}", x)
    for k, x in enumerate(mk.reduced_freqs):
        put("MKAERO1", n + 1, f"k{k+1}", x)
for i, f in sorted(m.flfacts.items()):
    for k, x in enumerate(f.factors):
        put("FLFACT", i, f"f{k+1}", x)
print("\n".join(out))
