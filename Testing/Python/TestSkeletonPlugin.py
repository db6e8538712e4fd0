"""The skeleton filters of the ParaView plugin in pvbatch: the one-click Mesh Skeleton on a closed
genus-0 mesh every clone has (ctest gives CGAL's dino from libcgal-demo), the stage filters chained
(MDS Embedding -> Prominent Segmentation -> Node Ring Skeleton), the default look (tubes, spheres)
and the skeleton writers through Save Data.

usage: pvbatch TestSkeletonPlugin.py MESH.off PLUGIN_FILE TEMP_DIR
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

mesh_file, temp_dir = sys.argv[1], sys.argv[3]

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkFiltersCore import vtkPolyDataConnectivityFilter  # noqa: E402

checks = Checks("TestSkeletonPlugin")
check = checks.check

LoadPlugin(sys.argv[2], remote=False, ns=globals())
for name in ("MeshSkeleton", "ProminentSegmentation", "NodeRingSkeleton", "MDSEmbedding",
             "SkeletonTubes"):
    check(f"{name} proxy exists", name in globals())
if checks.failures:
    checks.finish()


def values(data, name, cells=False):
    attributes = data.GetCellData() if cells else data.GetPointData()
    array = attributes.GetArray(name)
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())] if array else None


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array else None


def check_skeleton(label, skeleton, number_of_feature_points):
    """Lines, one connected piece, one end per feature point; returns the number of ends."""
    check(f"{label}: skeleton has lines", skeleton.GetNumberOfLines() > 0,
          f"{skeleton.GetNumberOfLines()} polylines, {skeleton.GetNumberOfPoints()} points")
    connectivity = vtkPolyDataConnectivityFilter()
    connectivity.SetInputData(skeleton)
    connectivity.SetExtractionModeToAllRegions()
    connectivity.Update()
    regions = connectivity.GetNumberOfExtractedRegions()
    check(f"{label}: skeleton is one connected tree (genus-0 mesh)", regions == 1, f"{regions} regions")
    for name in ("Radius", "SegmentId", "NodeType"):
        check(f"{label}: skeleton point array {name}", values(skeleton, name) is not None)
    check(f"{label}: skeleton cell array BranchId", values(skeleton, "BranchId", True) is not None)
    node_types = values(skeleton, "NodeType") or []
    ends = node_types.count(1)
    check(f"{label}: ends (NodeType 1) = feature points", ends == number_of_feature_points,
          f"{ends} ends, {number_of_feature_points} feature points, {node_types.count(2)} junctions")
    return ends


def check_segmented(label, segmented, feature_points, number_of_feature_points):
    segments = values(segmented, "SegmentId")
    check(f"{label}: segmented mesh has point SegmentId", segments is not None)
    for name in ("FeaturePoint", "ConnectingRing", "GeodesicSum"):
        check(f"{label}: segmented mesh has point {name}", values(segmented, name) is not None)
    check(f"{label}: segmented mesh has cell SegmentId",
          values(segmented, "SegmentId", True) is not None)
    if segments:
        ids = sorted(set(segments))
        check(f"{label}: segment ids are 0..k, k = feature points",
              ids == list(range(number_of_feature_points + 1)), str(ids))
    check(f"{label}: feature points output has one vertex per feature point",
          feature_points.GetNumberOfPoints() == number_of_feature_points
          and feature_points.GetNumberOfVerts() == number_of_feature_points,
          f"{feature_points.GetNumberOfPoints()} points")
    for name in ("PointId", "SegmentId", "GeodesicSum"):
        check(f"{label}: feature points have {name}", values(feature_points, name) is not None)


# ---- The one-click filter ---------------------------------------------------------------------
reader = OpenDataFile(mesh_file)
check("OpenDataFile picks the plugin's OFF reader",
      reader is not None and reader.GetXMLName() == "MeshSkeletonOFFReader",
      reader.GetXMLName() if reader else "None")
skeleton_filter = MeshSkeleton(Input=reader)
skeleton_filter.UpdatePipeline()
skeleton = servermanager.Fetch(skeleton_filter, idx=0)
segmented = servermanager.Fetch(skeleton_filter, idx=1)
feature_points = servermanager.Fetch(skeleton_filter, idx=2)
count = int(field(skeleton, "NumberOfFeaturePoints") or 0)
check("Mesh Skeleton finds feature points", count > 0, f"{count} feature points")
check_skeleton("Mesh Skeleton", skeleton, count)
inside = field(skeleton, "InsideFraction")
check("Mesh Skeleton: InsideFraction >= 0.98", inside is not None and inside >= 0.98, str(inside))
check_segmented("Mesh Skeleton", segmented, feature_points, count)
check("Mesh Skeleton: segmented mesh keeps the triangles",
      segmented.GetNumberOfPolys() > 0, f"{segmented.GetNumberOfPolys()} triangles")
check("output port names",
      [skeleton_filter.GetOutputPortName(i) for i in range(3)]
      == ["Skeleton", "Segmented Mesh", "Feature Points"],
      str([skeleton_filter.GetOutputPortName(i) for i in range(3)]))

# Shown, the segmented mesh is a surface colored by SegmentId (its active scalars).
view = CreateRenderView()
display = Show(OutputPort(skeleton_filter, 1), view)
coloring = list(display.ColorArrayName)
check("segmented mesh is shown as Surface colored by SegmentId",
      display.Representation == "Surface" and coloring == ["POINTS", "SegmentId"],
      f"{display.Representation}, {coloring}")
skeleton_display = Show(OutputPort(skeleton_filter, 0), view)
check("skeleton is shown as Wireframe", skeleton_display.Representation == "Wireframe",
      skeleton_display.Representation)
feature_display = Show(OutputPort(skeleton_filter, 2), view)
check("feature points are shown as spheres (Point Gaussian, Sphere shader)",
      feature_display.Representation == "Point Gaussian" and feature_display.ShaderPreset == "Sphere",
      f"{feature_display.Representation}, {feature_display.ShaderPreset}")
tubes = SkeletonTubes(Input=OutputPort(skeleton_filter, 0))
tubes_display = Show(tubes, view)
tube_data = servermanager.Fetch(tubes)
check("Skeleton Tubes: a surface colored by BranchId",
      tubes_display.Representation == "Surface"
      and list(tubes_display.ColorArrayName) == ["CELLS", "BranchId"]
      and tube_data.GetNumberOfPolys() + tube_data.GetNumberOfStrips() > 0,
      f"{tubes_display.Representation}, {list(tubes_display.ColorArrayName)}")
radius_range = skeleton.GetPointData().GetArray("Radius").GetRange()
tube_bounds = tube_data.GetBounds()
skeleton_bounds = skeleton.GetBounds()
grown = max(max(skeleton_bounds[2 * k] - tube_bounds[2 * k], tube_bounds[2 * k + 1]
                - skeleton_bounds[2 * k + 1]) for k in range(3))
thickest = max(tubes.RadiusScale * radius_range[1], tubes.MinimumRadiusFraction * skeleton.GetLength())
check("Skeleton Tubes: thickness from Radius (the tubes stick out of the skeleton by at most "
      "RadiusScale times the largest Radius)",
      0 < grown <= thickest * (1 + 1e-9), f"{grown:.4g} <= {thickest:.4g}")

# ---- File > Save Data: the skeleton in the other tools' formats ---------------------------------
writer_factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
file_types = writer_factory.GetSupportedFileTypes(skeleton_filter.SMProxy, 0)
for description in ("SWC skeleton", "TGF skeleton", "Skeleton graph"):
    check(f"Save Data offers '{description} (MeshSkeleton)'", description in file_types)
# SaveData takes the first writer of an extension; ParaView's own CSV writer comes first for .csv,
# so the graph writer is named for it (in the GUI: the file type of the Save Data dialog).
for extension, first in (("swc", "# curve skeleton"), ("tgf", "1 "), ("json", "{"),
                         ("csv", "id,x,y,z,radius")):
    path = os.path.join(temp_dir, "plugin-skeleton." + extension)
    if os.path.exists(path):
        os.remove(path)
    if extension == "csv":
        servermanager.writers.SkeletonGraphWriter(Input=OutputPort(skeleton_filter, 0),
                                                  FileName=path).UpdatePipeline()
    else:
        SaveData(path, proxy=OutputPort(skeleton_filter, 0))
    with open(path) as stream:
        check(f"the skeleton written as .{extension} through the plugin",
              stream.readline().startswith(first))

# ---- The stage filters chained ----------------------------------------------------------------
embedding = MDSEmbedding(Input=MeshPreparation(Input=reader), LandmarksPerRound=1)
segmentation = ProminentSegmentation(Input=embedding)
node_rings = NodeRingSkeleton(Input=segmentation)
node_rings.UpdatePipeline()
stage_segmented = servermanager.Fetch(segmentation, idx=0)
stage_features = servermanager.Fetch(segmentation, idx=1)
stage_skeleton = servermanager.Fetch(node_rings)
stage_count = int(field(stage_segmented, "NumberOfFeaturePoints") or 0)
check("Prominent Segmentation finds feature points", stage_count > 0, f"{stage_count}")
check_segmented("stages", stage_segmented, stage_features, stage_count)
check("stages: segmented mesh is in original coordinates",
      stage_segmented.GetBounds() == segmented.GetBounds()
      and stage_segmented.GetPointData().GetArray("OriginalCoordinates") is None,
      str(stage_segmented.GetBounds()))
check("stages: same segmentation as Mesh Skeleton (same landmarks)",
      values(stage_segmented, "SegmentId") == values(segmented, "SegmentId"))
check_skeleton("stages", stage_skeleton, stage_count)
stage_inside = field(stage_skeleton, "InsideFraction")
check("stages: InsideFraction >= 0.98", stage_inside is not None and stage_inside >= 0.98,
      str(stage_inside))

checks.finish()
