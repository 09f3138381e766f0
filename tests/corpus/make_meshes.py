#!/usr/bin/env python3
"""Writes the malformed mesh files of meshes/ (STL, OBJ and PLY). Each is
broken in one way; meshes.txt says what RayLab must report."""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "meshes")

TRIANGLE = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def stl(count, triangles, header=b"binary STL"):
    body = b"".join(struct.pack("<12fH", 0.0, 0.0, 1.0, *t, 0) for t in triangles)
    return header.ljust(80, b" ") + struct.pack("<I", count) + body


def ascii_stl(*facets, end=b"endsolid t\n"):
    return b"solid t\n" + b"".join(facets) + end


def facet(*vertices):
    return (b"facet normal 0 0 1\nouter loop\n" + b"".join(b"vertex " + v + b"\n" for v in vertices) +
            b"endloop\nendfacet\n")


def ply_header(fmt, *lines):
    return b"ply\nformat " + fmt + b" 1.0\n" + b"".join(l + b"\n" for l in lines) + b"end_header\n"


VERTEX_XYZ = (b"element vertex 3", b"property float x", b"property float y", b"property float z")
FACE = (b"element face 1", b"property list uchar int vertex_indices")


def binary_ply(order, vertices, faces):
    fmt = b"binary_little_endian" if order == "<" else b"binary_big_endian"
    data = b"".join(struct.pack(order + "3f", *v) for v in vertices)
    data += b"".join(struct.pack(order + "B%di" % len(f), len(f), *f) for f in faces)
    return ply_header(fmt, *VERTEX_XYZ, *FACE) + data


GOOD_VERTICES = ((0, 0, 0), (1, 0, 0), (0, 1, 0))

FILES = {
    # STL
    "empty.stl": b"",
    "short.stl": bytes(range(1, 41)),
    "truncated.stl": stl(10, [TRIANGLE] * 3),
    "count-too-large.stl": stl(0xFFFFFFFF, []),
    "zero-triangles.stl": stl(0, []),
    "nan.stl": stl(2, [TRIANGLE, (0, 0, 0, float("nan"), 0, 0, 0, 1, 0)]),
    "infinite.stl": stl(1, [(0, 0, 0, 1, 0, 0, 0, float("-inf"), 0)]),
    "solid-header-truncated.stl": stl(5, [TRIANGLE], header=b"solid exported by a tool"),
    "ascii-truncated.stl": ascii_stl(facet(b"0 0 0", b"1 0 0", b"0 1 0"))[:70],
    "ascii-bad-number.stl": ascii_stl(facet(b"0 0 0", b"1 0 0", b"0 1,5 0")),
    "ascii-two-vertices.stl": ascii_stl(facet(b"0 0 0", b"1 0 0")),
    "ascii-no-endsolid.stl": ascii_stl(facet(b"0 0 0", b"1 0 0", b"0 1 0"), end=b""),
    "ascii-nul.stl": ascii_stl(facet(b"0 0 0", b"1 0\0 0", b"0 1 0")),
    "ascii-empty-solid.stl": ascii_stl(),
    # OBJ
    "empty.obj": b"# nothing but a comment\n",
    "index-zero.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
    "index-out-of-range.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
    "negative-index-out-of-range.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",
    "index-before-vertex.obj": b"v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n",
    "not-a-number.obj": b"v 0 0 0\nv 1 0 x\nv 0 1 0\nf 1 2 3\n",
    "nan.obj": b"v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n",
    "missing-coordinate.obj": b"v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n",
    "two-corners.obj": b"v 0 0 0\nv 1 0 0\nf 1 2\n",
    "four-parts.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n",
    "normal-out-of-range.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n",
    "texture-out-of-range.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n",
    "huge-index.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 123456789012345678901234567890\n",
    "binary.obj": bytes(range(256)),
    # PLY
    "empty.ply": b"",
    "not-ply.ply": b"solid t\n",
    "unknown-format.ply": b"ply\nformat binary_middle_endian 1.0\nend_header\n",
    "version.ply": b"ply\nformat ascii 2.0\nend_header\n",
    "no-end-header.ply": b"ply\nformat ascii 1.0\n" + b"\n".join(VERTEX_XYZ) + b"\n",
    "unknown-type.ply": b"ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\nend_header\n",
    "count-too-large.ply": ply_header(b"binary_little_endian", b"element vertex 1000000000", *VERTEX_XYZ[1:], *FACE),
    "no-faces.ply": ply_header(b"ascii", *VERTEX_XYZ) + b"0 0 0\n1 0 0\n0 1 0\n",
    "face-before-vertex.ply": ply_header(b"ascii", *FACE, *VERTEX_XYZ) + b"3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n",
    "missing-z.ply": ply_header(b"ascii", *VERTEX_XYZ[:3], *FACE) + b"0 0\n1 0\n0 1\n3 0 1 2\n",
    "index-out-of-range.ply": binary_ply("<", GOOD_VERTICES, [(0, 1, 3)]),
    "negative-index.ply": binary_ply(">", GOOD_VERTICES, [(0, -1, 2)]),
    # (padded, so that the header's counts fit and the face itself is read)
    "two-vertex-face.ply": binary_ply("<", GOOD_VERTICES, [(0, 1)]) + b"\0" * 8,
    "nan.ply": binary_ply("<", ((0, 0, 0), (1, float("nan"), 0), (0, 1, 0)), [(0, 1, 2)]),
    "big-endian-infinite.ply": binary_ply(">", ((0, 0, 0), (1, 0, 0), (0, 1, float("inf"))), [(0, 1, 2)]),
    "truncated.ply": binary_ply("<", GOOD_VERTICES, [(0, 1, 2)])[:-6],
    "ascii-truncated.ply": ply_header(b"ascii", *VERTEX_XYZ, *FACE) + b"0 0 0\n1 0 0\n0 1 0\n3 0 1          \n",
    "ascii-not-a-number.ply": ply_header(b"ascii", *VERTEX_XYZ, *FACE) + b"0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
}


def main():
    os.makedirs(HERE, exist_ok=True)
    for name, data in FILES.items():
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    print("%d files in %s" % (len(FILES), HERE))


if __name__ == "__main__":
    main()
