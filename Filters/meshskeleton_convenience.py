"""One call from a mesh to its skeleton, as arrays and graphs: ``meshskeleton.skeletonize``.

>>> import meshskeleton
>>> result = meshskeleton.skeletonize("dino.off", NumberOfNodeRings=25)  # doctest: +SKIP
>>> result.nodes.shape, result.edges.shape                               # doctest: +SKIP
((80, 3), (79, 2))
>>> result.save("dino.swc")                                              # doctest: +SKIP

``skeletonize`` runs ``vtkMeshSkeleton`` (the whole pipeline in one filter) on a mesh file or a
``vtkPolyData``; its keyword parameters are the filter's settings, named as in the filter and in
ParaView (``NumberOfLandmarks``, ``GeodesicMethod``, ...).
"""
import os

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkPolyDataAlgorithm
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from .MeshSkeletonFilters import (vtkErrorMessageObserver, vtkMeshFileReader, vtkMeshSkeleton,
                                  vtkSkeletonWriter)

__all__ = ["MeshSkeletonError", "Skeleton", "skeletonize", "parameter_names"]


class MeshSkeletonError(RuntimeError):
    """A mesh that cannot be read or skeletonized, or a file that cannot be written; the message
    is the one the filter or writer reported."""


def parameter_names():
    """The keyword parameters of ``skeletonize``: the settings of ``vtkMeshSkeleton`` (each with a
    ``Set``/``Get`` pair that a plain VTK algorithm does not have).

    >>> "NumberOfLandmarks" in parameter_names() and "GeodesicMethod" in parameter_names()
    True
    """
    def settable(obj):
        return {name[3:] for name in dir(obj)
                if name.startswith("Set") and hasattr(obj, "Get" + name[3:])}
    return sorted(settable(vtkMeshSkeleton()) - settable(vtkPolyDataAlgorithm()))


def _apply_parameter(skeleton_filter, name, value):
    """``Set<name>(value)``; a string value names an enumeration constant (``GeodesicMethod=
    "FastMarching"`` calls ``SetGeodesicMethodToFastMarching``, in any case)."""
    if name not in parameter_names():
        raise TypeError(f"skeletonize() got an unknown parameter '{name}'; the parameters are "
                        + ", ".join(parameter_names()))
    if isinstance(value, str):
        prefix = f"Set{name}To"
        choices = {method[len(prefix):].lower(): method for method in dir(skeleton_filter)
                   if method.startswith(prefix)}
        method = choices.get(value.lower().replace("_", "").replace(" ", ""))
        if method is None:
            raise ValueError(f"{name} takes " + ", ".join(sorted(choices)) + f", not '{value}'")
        getattr(skeleton_filter, method)()
        return
    getattr(skeleton_filter, "Set" + name)(value)
    if getattr(skeleton_filter, "Get" + name)() != value:
        raise ValueError(f"{name} = {value!r} is out of range: the filter clamped it to "
                         f"{getattr(skeleton_filter, 'Get' + name)()!r}")


class _Messages:
    """The errors and warnings `algorithm` reports, kept without VTK's file/line prefix (and so
    not printed)."""

    def __init__(self, algorithm):
        self.errors, self.warnings = [], []
        for target in (algorithm, algorithm.GetExecutive()):
            target.AddObserver("ErrorEvent", self._error)
        algorithm.AddObserver("WarningEvent", self._warning)

    @calldata_type(VTK_STRING)
    def _error(self, caller, event, message):
        self.errors.append(vtkErrorMessageObserver.StripPrefix(message or ""))

    @calldata_type(VTK_STRING)
    def _warning(self, caller, event, message):
        self.warnings.append(vtkErrorMessageObserver.StripPrefix(message or ""))

    def first_error(self):
        return self.errors[0] if self.errors else ""


def _mesh_input(mesh_or_path):
    """The vtkPolyData to skeletonize: read from a path, or given (vtkPolyData, or an algorithm
    whose first output is one)."""
    if isinstance(mesh_or_path, (str, os.PathLike)):
        path = os.fspath(mesh_or_path)
        if not vtkMeshFileReader.IsSupportedExtension(path):
            raise MeshSkeletonError(f"unsupported format '{path}': expected .off .obj .ply .stl "
                                    ".vtp or .vtk")
        reader = vtkMeshFileReader()
        reader.SetFileName(path)
        messages = _Messages(reader)
        reader.Update()
        if messages.errors:
            raise MeshSkeletonError(messages.first_error())
        return reader.GetOutput()
    if isinstance(mesh_or_path, vtkAlgorithm):
        mesh_or_path.Update()
        mesh_or_path = mesh_or_path.GetOutputDataObject(0)
    if isinstance(mesh_or_path, vtkPolyData):
        return mesh_or_path
    raise TypeError("skeletonize() takes a mesh file name or a vtkPolyData, not "
                    f"{type(mesh_or_path).__name__}")


def _point_array(data, name, dtype):
    array = data.GetPointData().GetArray(name)
    if array is None:
        return numpy.zeros(data.GetNumberOfPoints(), dtype=dtype)
    return vtk_to_numpy(array).astype(dtype)


class Skeleton:
    """The result of ``skeletonize``.

    VTK data: ``skeleton`` (polylines), ``segmented_mesh`` (the prepared mesh with SegmentId),
    ``feature_points``. Arrays over the skeleton's points (one row per point, in point order):
    ``nodes`` (N x 3 positions), ``radius``, ``node_type`` (0 interior, 1 end, 2 junction),
    ``segment_id`` (0 core, i branch i), ``component_id``; over its edges (consecutive points of a
    polyline): ``edges`` (E x 2 point indices), ``branch_id``, ``edge_length``. ``warnings``: what
    the filter warned about.
    """

    def __init__(self, skeleton, segmented_mesh, feature_points, warnings=()):
        self.skeleton = skeleton
        self.segmented_mesh = segmented_mesh
        self.feature_points = feature_points
        self.warnings = list(warnings)
        points = skeleton.GetPoints()
        self.nodes = (vtk_to_numpy(points.GetData()).astype(numpy.float64).reshape(-1, 3)
                      if points is not None else numpy.zeros((0, 3)))
        self.radius = _point_array(skeleton, "Radius", numpy.float64)
        self.node_type = _point_array(skeleton, "NodeType", numpy.int32)
        self.segment_id = _point_array(skeleton, "SegmentId", numpy.int32)
        self.component_id = _point_array(skeleton, "ComponentId", numpy.int32)
        self.edges, self.branch_id = self._edges(skeleton)
        self.edge_length = (numpy.linalg.norm(self.nodes[self.edges[:, 0]]
                                              - self.nodes[self.edges[:, 1]], axis=1)
                            if len(self.edges) else numpy.zeros(0))

    @staticmethod
    def _edges(skeleton):
        """Consecutive points of each polyline, each pair once, with the line's BranchId."""
        branches = skeleton.GetCellData().GetArray("BranchId")
        first_line = skeleton.GetNumberOfVerts()
        connectivity = vtk_to_numpy(skeleton.GetLines().GetConnectivityArray())
        offsets = vtk_to_numpy(skeleton.GetLines().GetOffsetsArray())
        edges, branch_ids, seen = [], [], set()
        for line in range(len(offsets) - 1):
            ids = connectivity[offsets[line]:offsets[line + 1]]
            branch = int(branches.GetValue(first_line + line)) if branches is not None else 0
            for a, b in zip(ids[:-1], ids[1:]):
                key = (min(a, b), max(a, b))
                if a != b and key not in seen:
                    seen.add(key)
                    edges.append((a, b))
                    branch_ids.append(branch)
        return (numpy.array(edges, dtype=numpy.int64).reshape(-1, 2),
                numpy.array(branch_ids, dtype=numpy.int32))

    @property
    def number_of_feature_points(self):
        return self.feature_points.GetNumberOfPoints()

    def to_networkx(self):
        """The skeleton as an undirected ``networkx.Graph``: a node per skeleton point (its index)
        with ``position``, ``radius``, ``node_type``, ``segment``, ``component``; an edge per
        skeleton edge with ``branch`` and ``length``. Needs networkx (``python3-networkx``)."""
        import networkx
        graph = networkx.Graph(name="curve skeleton")
        for index in range(len(self.nodes)):
            graph.add_node(index, position=tuple(self.nodes[index]),
                           radius=float(self.radius[index]),
                           node_type=int(self.node_type[index]),
                           segment=int(self.segment_id[index]),
                           component=int(self.component_id[index]))
        for (a, b), branch, length in zip(self.edges, self.branch_id, self.edge_length):
            graph.add_edge(int(a), int(b), branch=int(branch), length=float(length))
        return graph

    def save(self, path, format=None):
        """Writes the skeleton to ``path`` in the format of its extension, or of ``format``:
        ``vtp`` (VTK XML), ``swc``, ``tgf``, ``json`` (networkx node-link) or ``csv`` (nodes, and
        the edges beside them in ``NAME-edges.csv``). Raises MeshSkeletonError when it cannot."""
        path = os.fspath(path)
        writer = vtkSkeletonWriter.NewForFileName(path, format or "")
        xml = writer is None
        if xml:
            if (format or os.path.splitext(path)[1][1:]).lower() != "vtp":
                raise MeshSkeletonError(f"cannot write '{path}': the formats are vtp, swc, tgf, "
                                        "json and csv")
            # Inline binary data, as mesh-skeleton writes it (VTK 9.2's reader fails on some
            # appended files with Debian 12's current expat), into a string written here:
            # VTK's inline writer crashes when its own file write fails.
            writer = vtkXMLPolyDataWriter()
            writer.SetDataModeToBinary()
            writer.WriteToOutputStringOn()
        writer.SetInputData(self.skeleton)
        messages = _Messages(writer)
        if not writer.Write() or messages.errors:
            raise MeshSkeletonError(messages.first_error() or f"cannot write '{path}'")
        if xml:
            try:
                with open(path, "w") as stream:
                    stream.write(writer.GetOutputString())
            except OSError as error:
                raise MeshSkeletonError(f"cannot write '{path}': {error.strerror}") from None

    def __repr__(self):
        return (f"<Skeleton: {len(self.nodes)} nodes, {len(self.edges)} edges, "
                f"{int(numpy.sum(self.node_type == 1))} ends, "
                f"{self.number_of_feature_points} feature points>")


def skeletonize(mesh_or_path, **parameters):
    """The curve skeleton of a closed triangle mesh, as a ``Skeleton``.

    ``mesh_or_path``: a mesh file (.off .obj .ply .stl .vtp .vtk), a ``vtkPolyData``, or a VTK
    algorithm producing one. ``parameters``: settings of ``vtkMeshSkeleton`` by name
    (``parameter_names()``), e.g. ``NumberOfLandmarks=64``, ``GeodesicMethod="FastMarching"``
    (a string names the filter's ``Set<Name>To<Value>``). Raises MeshSkeletonError with the
    filter's message when the mesh cannot be read or no skeleton comes out of it, TypeError or
    ValueError for a bad parameter.

    >>> from vtkmodules.vtkFiltersSources import vtkSphereSource
    >>> blob = vtkSphereSource(); blob.SetThetaResolution(24); blob.SetPhiResolution(24)
    >>> result = skeletonize(blob, NumberOfLandmarks=32)
    >>> len(result.nodes) == len(result.radius) == result.skeleton.GetNumberOfPoints()
    True
    >>> skeletonize(blob, NumberOfRings=5)
    Traceback (most recent call last):
    ...
    TypeError: skeletonize() got an unknown parameter 'NumberOfRings'; the parameters are ...
    """
    mesh = _mesh_input(mesh_or_path)
    skeleton_filter = vtkMeshSkeleton()
    for name, value in parameters.items():
        _apply_parameter(skeleton_filter, name, value)
    skeleton_filter.SetInputData(mesh)
    messages = _Messages(skeleton_filter)
    skeleton_filter.Update()
    if messages.errors:
        raise MeshSkeletonError(f"no skeleton: {messages.first_error()}")
    warnings = messages.warnings
    outputs = []
    for port in range(3):
        data = vtkPolyData()
        data.ShallowCopy(skeleton_filter.GetOutput(port))
        outputs.append(data)
    return Skeleton(*outputs, warnings=warnings)
