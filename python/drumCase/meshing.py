"""Meshing a drum case: the OpenFOAM utilities (blockMesh, polyDualMesh,
snappyHexMesh, topoSet/subsetMesh, ...) and checkMesh's quality figures.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import os
import re
import subprocess

from .formats import fmt
from .messages import die


def mesh_steps(P):
    """The utilities (command lines) that follow blockMesh for the case
    parameters P: makeDrumCase runs them, the case's Allrun lists them."""
    steps = []
    if P["mesh"] == "poly":
        steps.append(["polyDualMesh", fmt(P["polyAngle"]), "-overwrite"])
        if P["layout"] == "2d":
            steps.append(["extrudeMesh"])
            steps.append(["createPatch", "-overwrite"])
    if P["mesh"] == "snappy":
        steps.append(["surfaceFeatureExtract"])
        steps.append(["snappyHexMesh", "-overwrite"])
        if P["layout"] == "half":
            steps.append(["changeDictionary"])
    if P["mesh"] == "cartesian":
        steps.append(["topoSet"])
        steps.append(["subsetMesh", "drum", "-patch", "wall", "-overwrite"])
    return steps


def run(cmd, case, log):
    """Run an OpenFOAM utility in the case directory, output to case/log."""
    case = os.path.abspath(case)
    env = dict(os.environ, PWD=case)
    with open(os.path.join(case, log), "w") as f:
        r = subprocess.run(cmd, cwd=case, env=env, stdout=f,
                           stderr=subprocess.STDOUT)
    if r.returncode != 0:
        with open(os.path.join(case, log)) as f:
            tail = f.read()[-2000:]
        die("'%s' failed in %s (see %s):\n%s" % (" ".join(cmd), case, log,
                                                 tail))


def check_mesh(case):
    """checkMesh figures: (nonOrthMax, skewnessMax, cells, failed lines)."""
    case = os.path.abspath(case)
    log = os.path.join(case, "log.checkMesh")
    with open(log, "w") as f:
        subprocess.run(["checkMesh"], cwd=case, env=dict(os.environ, PWD=case),
                       stdout=f, stderr=subprocess.STDOUT)
    text = open(log).read()
    no = re.search(r"Mesh non-orthogonality Max:\s*(\S+)", text)
    sk = re.search(r"Max skewness = (\S+)", text)
    nc = re.search(r"^\s*cells:\s*(\d+)", text, re.M)
    failed = [l.strip() for l in text.splitlines() if "***" in l]
    if "Mesh OK." not in text:
        failed.append("checkMesh did not report 'Mesh OK.'")
    return (float(no.group(1)) if no else float("nan"),
            float(sk.group(1)) if sk else float("nan"),
            int(nc.group(1)) if nc else 0, failed)


def mesh_case(case, P):
    """Mesh the written case: blockMesh and mesh_steps(P), checkMesh on the
    result (and on the O-grid of a polyhedral mesh), its figures printed;
    exits with a message if checkMesh reports a failed check."""
    run(["blockMesh"], case, "log.blockMesh")
    figures = {}
    if P["mesh"] == "poly":
        figures["block"] = check_mesh(case)
        os.rename(os.path.join(case, "log.checkMesh"),
                  os.path.join(case, "log.checkMesh.block"))
    for cmd in mesh_steps(P):
        run(cmd, case, "log." + cmd[0])
    figures[P["mesh"]] = check_mesh(case)
    for kind, (no, sk, nc, failed) in figures.items():
        print("%-9s mesh: %d cells, non-orthogonality max %.2f deg, "
              "skewness max %.3f, failed checks: %s"
              % (kind, nc, no, sk, "; ".join(failed) if failed else "none"))
    no, sk, nc, failed = figures[P["mesh"]]
    if failed:
        die("checkMesh reports failed checks on the %s mesh of %s: %s"
            % (P["mesh"], case, "; ".join(failed)))

