#!/usr/bin/env python3
"""Replace the cell velocity that potentialFoam writes (fvc::reconstruct(phi)) by U = -grad(Phi),
the (Gauss linear) gradient of its velocity potential, in CASE/0/U (ascii).

Why: in the OpenFOAM v1912 package, fvc::reconstruct on this 2D O-grid returns a wrong second
component in many cells (up to 30 U on the coarse mesh), and the error scales as 1/span: the same
mesh with its z thickness scaled by 0.02 gives 50 times larger values. The flux phi that
potentialFoam writes is right (divergence-free, and the gradient of a smooth Phi), and it is
what scalarTransportFoam transports the temperature with; U serves the output only.

    potential_velocity.py CASE      (after potentialFoam -writePhi and
                                     postProcess -func "grad(Phi)" -time 0)

Writes CASE/potential_velocity.json: the largest and rms difference between potentialFoam's U
and -grad(Phi). Standard library only.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "dam_break_cylinder"))
import dam_break_post as post  # noqa: E402  (OpenFOAM ascii field reader)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    case = argv[0]
    u_path = os.path.join(case, "0", "U")
    grad = post.read_field(os.path.join(case, "0", "grad(Phi)"))
    old = post.read_field(u_path, len(grad))
    if len(old) != len(grad):
        raise RuntimeError(f"{u_path}: {len(old)} cells, grad(Phi) {len(grad)}")
    new = [(-g[0], -g[1], 0.0) for g in grad]
    diffs = [math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in zip(old, new)]
    text = open(u_path).read()
    i, j = text.index("internalField"), text.index("boundaryField")
    body = "internalField   nonuniform List<vector>\n%d\n(\n%s\n)\n;\n\n" % (
        len(new), "\n".join("(%.12g %.12g 0)" % (u[0], u[1]) for u in new))
    with open(u_path, "w") as fh:
        fh.write(text[:i] + body + text[j:])
    with open(os.path.join(case, "potential_velocity.json"), "w") as fh:
        json.dump(dict(reconstruct_minus_grad_phi_max=max(diffs),
                       reconstruct_minus_grad_phi_rms=math.sqrt(sum(d * d for d in diffs) / len(diffs)),
                       cells=len(new)), fh, indent=2)
        fh.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
