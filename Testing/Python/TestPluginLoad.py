"""The ParaView plugin in pvbatch: it loads, its OFF reader is the one for .off files, and the
filters of the Skeleton menu run.

usage: pvbatch TestPluginLoad.py DATA_DIR [PLUGIN_FILE]
Without PLUGIN_FILE the plugin must already be loaded through PV_PLUGIN_PATH.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

data_dir = sys.argv[1]
checks = Checks("TestPluginLoad")
check = checks.check


if len(sys.argv) > 2:
    LoadPlugin(sys.argv[2], remote=False, ns=globals())
check("OFFMeshReader proxy exists", "OFFMeshReader" in globals())
check("MeshPreparation proxy exists", "MeshPreparation" in globals())

if not checks.failures:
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

    # Geodesic Distance on the cube, seeded at a corner: the far corner is at the shortest
    # unfolded distance sqrt(1^2 + 2^2) on the unit cube (the exact method is exact here).
    geodesic = GeodesicDistance(Input=preparation, SeedIds=[0], Method="Exact")
    geodesic.UpdatePipeline()
    distances = servermanager.Fetch(geodesic).GetPointData().GetArray("GeodesicDistance")
    check("GeodesicDistance array", distances is not None)
    if distances is not None:
        far = distances.GetValue(6)  # the corner (0.5, 0.5, 0.5), opposite to vertex 0
        check("exact distance to the opposite corner = sqrt(5)", abs(far - 5 ** 0.5) < 1e-9, str(far))

checks.finish()
