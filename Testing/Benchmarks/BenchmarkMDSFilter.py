"""Times the whole vtkMDSEmbedding filter (geodesic rows included) on mesh files: wall and CPU
seconds, the filter's MDSSeconds, the normalized stress before and after refinement, and the
process's peak resident memory (issue 4's targets: 3k vertices <= 0.1 s, 100k <= 5 s, 1M <= 60 s
and 4 GB on two cores). Prints figures and asserts nothing. Run one mesh per process for a
meaningful peak memory.

usage: PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 BenchmarkMDSFilter.py
       [--method N] [--sampling S] [--landmarks L] [--heatmax V] MESH.off ...
       (N, S as in vtkMDSEmbedding's GeodesicMethods / LandmarkSamplings; V HeatMaximumVertices)
Synthetic meshes: build/bin/WriteArticulatedShape 5 joint 60 {3000|100000|1000000} OUT.off
"""
import resource
import sys
import time

from meshskeleton import vtkMDSEmbedding, vtkMeshPreparation, vtkOFFReader
args = sys.argv[1:]
opts = {"--method": None, "--sampling": None, "--landmarks": None, "--heatmax": None}
files = []
i = 0
while i < len(args):
    if args[i] in opts:
        opts[args[i]] = int(args[i + 1]); i += 2
    else:
        files.append(args[i]); i += 1
for path in files:
    reader = vtkOFFReader(); reader.SetFileName(path)
    prep = vtkMeshPreparation(); prep.SetInputConnection(reader.GetOutputPort()); prep.Update()
    mds = vtkMDSEmbedding(); mds.SetInputData(prep.GetOutput())
    if opts["--method"] is not None: mds.SetGeodesicMethod(opts["--method"])
    if opts["--sampling"] is not None: mds.SetLandmarkSampling(opts["--sampling"])
    if opts["--landmarks"] is not None: mds.SetNumberOfLandmarks(opts["--landmarks"])
    if opts["--heatmax"] is not None: mds.SetHeatMaximumVertices(opts["--heatmax"])
    start = time.perf_counter(); cpu0 = time.process_time()
    mds.Update()
    wall = time.perf_counter() - start; cpu = time.process_time() - cpu0
    out = mds.GetOutput(); f = out.GetFieldData()
    st = f.GetArray("NormalizedStress")
    print(f"{path.split('/')[-1]:20s} N={out.GetNumberOfPoints():8d} filter {wall:7.2f} s (MDSSeconds {f.GetArray('MDSSeconds').GetValue(0):7.2f}, cpu {cpu:7.2f}) "
          f"stress {st.GetValue(0):.5f}->{st.GetValue(1):.5f} peakRSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss/1024:.0f} MB", flush=True)
