#!/usr/bin/env python3
"""make_mesh_seeds.py CORPUS_DIR: small well-formed meshes for rl-fuzz-mesh,
a cube in every form the readers take: ASCII and binary STL (one with a
header starting with "solid"), OBJ with v, vt, vn and quads, PLY as text
and in both byte orders with normals and an extra element."""
import os
import struct
import sys

CORNERS = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
QUADS = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
TRIANGLES = [(q[0], q[1], q[2]) for q in QUADS] + [(q[0], q[2], q[3]) for q in QUADS]


def stl_ascii():
    out = ["solid cube"]
    for t in TRIANGLES:
        out.append("facet normal 0 0 0\n outer loop")
        out += [" vertex %g %g %g" % CORNERS[i] for i in t]
        out.append(" endloop\nendfacet")
    out.append("endsolid cube\n")
    return "\n".join(out).encode()


def stl_binary(header):
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *[c for i in t for c in CORNERS[i]], 0) for t in TRIANGLES)
    return header.ljust(80, b" ") + struct.pack("<I", len(TRIANGLES)) + body


def obj():
    out = ["# cube", "mtllib cube.mtl", "o cube"]
    out += ["v %g %g %g" % c for c in CORNERS]
    out += ["vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1"]
    out += ["vn %g %g %g" % (2 * c[0] - 1, 2 * c[1] - 1, 2 * c[2] - 1) for c in CORNERS]
    out += ["f " + " ".join("%d/%d/%d" % (i + 1, k + 1, i + 1) for k, i in enumerate(q)) for q in QUADS[:3]]
    out += ["f " + " ".join("%d//%d" % (i - 8, i - 8) for i in q) for q in QUADS[3:5]]
    out += ["f " + " ".join("%d" % (i + 1) for i in QUADS[5])]
    return ("\n".join(out) + "\n").encode()


PLY_HEADER = ("ply\nformat %s 1.0\ncomment a cube\nelement vertex 8\nproperty float x\nproperty double y\n"
              "property uchar z\nproperty float nx\nproperty float ny\nproperty float nz\n"
              "element face 6\nproperty list uchar int vertex_indices\nelement edge 1\n"
              "property int vertex1\nproperty int vertex2\nend_header\n")


def ply(fmt):
    head = (PLY_HEADER % fmt).encode()
    if fmt == "ascii":
        rows = ["%g %g %d %g %g %g" % (c + tuple(2 * v - 1 for v in c)) for c in CORNERS]
        rows += ["4 %d %d %d %d" % q for q in QUADS] + ["0 7"]
        return head + ("\n".join(rows) + "\n").encode()
    o = "<" if fmt == "binary_little_endian" else ">"
    data = b"".join(struct.pack(o + "fdB3f", c[0], c[1], c[2], *(2 * v - 1 for v in c)) for c in CORNERS)
    data += b"".join(struct.pack(o + "B4i", 4, *q) for q in QUADS) + struct.pack(o + "2i", 0, 7)
    return head + data


def main():
    corpus = sys.argv[1]
    os.makedirs(corpus, exist_ok=True)
    files = {
        "cube.stl": stl_ascii(),
        "cube-binary.stl": stl_binary(b"binary cube"),
        "cube-solid-header.stl": stl_binary(b"solid cube, binary"),
        "cube.obj": obj(),
        "cube.ply": ply("ascii"),
        "cube-le.ply": ply("binary_little_endian"),
        "cube-be.ply": ply("binary_big_endian"),
    }
    for name, data in files.items():
        with open(os.path.join(corpus, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
