# pyNastran's reading of the three field-format decks (small.bdf, large.bdf, free.bdf), one
# number a line: file,card,id,field,value, for tests/it/field_formats.rs.
# Run in this directory: python3 read_pynastran.py > pynastran_field_formats.csv
from pyNastran.bdf.bdf import BDF
for name in ["small", "large", "free"]:
    m = BDF(debug=False)
    m.read_bdf(f"{name}.bdf", xref=False, punch=True)
    def put(card, i, field, v):
        print(f"{name},{card},{i},{field},{float(v)!r}")
    for i, g in sorted(m.nodes.items()):
        for k, x in enumerate(g.xyz):
            put("GRID", i, f"x{k+1}", x)
    for i, e in sorted(m.elements.items()):
        if e.type == "CQUAD4":
            for k, n in enumerate(e.nodes):
                put("CQUAD4", i, f"g{k+1}", n)
        else:
            put("CELAS2", i, "k", e.k)
    for i, c in sorted(m.masses.items()):
        put("CONM2", i, "mass", c.mass)
        put("CONM2", i, "i11", c.I[0]); put("CONM2", i, "i22", c.I[2])
    for i, p in sorted(m.properties.items()):
        put("PSHELL", i, "t", p.t); put("PSHELL", i, "tst", p.tst)
    for i, mat in sorted(m.materials.items()):
        put("MAT1", i, "e", mat.e); put("MAT1", i, "nu", mat.nu); put("MAT1", i, "rho", mat.rho)
    for i, f in sorted(m.flfacts.items()):
        for k, x in enumerate(f.factors):
            put("FLFACT", i, f"f{k+1}", x)
    for i, c in sorted(m.caeros.items()):
        for k, x in enumerate(list(c.p1) + [c.x12] + list(c.p4) + [c.x43]):
            put("CAERO1", i, f"f{k+10}", x)
