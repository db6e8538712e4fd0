"""The ParaView plugin in pvbatch: it loads, its OFF reader is the one for .off files, and the
filters of the Skeleton menu run.

usage: pvbatch TestPluginLoad.py DATA_DIR [PLUGIN_FILE]
Without PLUGIN_FILE the plugin must already be loaded through PV_PLUGIN_PATH.
"""
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

data_dir = sys.argv[1]
failures = []


def check(what, condition, detail=""):
    print(("  ok     " if condition else "  FAILED ") + what + (f" [{detail}]" if detail else ""))
    if not condition:
        failures.append(what)


if len(sys.argv) > 2:
    LoadPlugin(sys.argv[2], remote=False, ns=globals())
check("OFFMeshReader proxy exists", "OFFMeshReader" in globals())
check("MeshPreparation proxy exists", "MeshPreparation" in globals())

if not failures:
    reader = OpenDataFile(data_dir + "/cube-awkward.off")
    check("OpenDataFile picks the plugin's reader for .off",
          reader is not None and reader.GetXMLName() == "MeshSkeletonOFFReader",
          reader.GetXMLName() if reader else "None")
    preparation = MeshPreparation(Input=reader)
    preparation.UpdatePipeline()
    mesh = servermanager.Fetch(preparation)
    check("cube through the plugin: 8 points", mesh.GetNumberOfPoints() == 8)
    check("cube through the plugin: 12 triangles", mesh.GetNumberOfPolys() == 12)
    check("genus in field data", mesh.GetFieldData().GetArray("Genus").GetValue(0) == 0)

print(f"TestPluginLoad: {len(failures)} check(s) failed")
sys.exit(1 if failures else 0)
