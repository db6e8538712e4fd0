"""Prominent segmentation (vtkMeshSkeleton output 1, cell SegmentId) against the human
segmentations of the Princeton segmentation benchmark (Chen, Golovinskiy, Funkhouser 2009).

usage: /usr/bin/python3 BenchmarkPrincetonSegmentation.py [--inversion] [--refine-boundaries]
           [--band-width W] [SEG_BENCHMARK_DIR] [MODEL_ID ...]
       (PYTHONPATH holding the meshskeleton package; default directory ../shared/data/seg_benchmark
       beside the checkout, with off/<id>.off and seg/<id>/<id>_<k>.seg, one label per face)

Metrics, each averaged over the human segmentations of a model:
- Rand index error: 1 - RI over all face pairs (unweighted, as Chen et al.), from the
  contingency table n_ab of (our label a, human label b): same-in-both pairs sum C(n_ab, 2).
- Hamming distance (Huang and Dom, directional, as Chen et al.), area-weighted: every region of
  one segmentation is matched to the region of the other that overlaps it most;
  Rm = 1 - sum_b max_a A_ab / A (missing rate: human regions covered by their best segment),
  Rf = 1 - sum_a max_b A_ab / A (false alarms), Hamming = (Rm + Rf) / 2.
Faces that vtkMeshPreparation dropped (degenerate, duplicate) are matched back by their sorted
vertex ids; unmatched faces form one extra label of their own and are counted.
It prints figures and asserts nothing.
"""
import os
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from skeleton_runs import skeleton_pipeline, take_options

MODELS = [1, 81, 181, 281, 381]


def read_off_faces(path):
    """Vertex coordinates and triangle rows of an OFF file (polygons fanned)."""
    with open(path) as stream:
        tokens = stream.read().split()
    assert tokens[0].endswith("OFF")
    nv, nf = int(tokens[1]), int(tokens[2])
    position = 4
    points = np.array(tokens[position:position + 3 * nv], dtype=np.float64).reshape(nv, 3)
    position += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[position])
        faces.append([int(t) for t in tokens[position + 1:position + 1 + k]])
        position += 1 + k
    return points, faces


def face_areas(points, faces):
    areas = np.zeros(len(faces))
    for f, face in enumerate(faces):
        for j in range(1, len(face) - 1):
            a, b, c = points[face[0]], points[face[j]], points[face[j + 1]]
            areas[f] += 0.5 * np.linalg.norm(np.cross(b - a, c - a))
    return areas


def labels_per_original_face(segmented, points, faces):
    """SegmentId of each face of the .off, mapping faces back when preparation changed them."""
    labels = vtk_to_numpy(segmented.GetCellData().GetArray("SegmentId")).astype(np.int64)
    if segmented.GetNumberOfCells() == len(faces) and segmented.GetNumberOfPoints() == len(points):
        return labels, 0
    # Prepared point i -> original vertex: same order, removed points skipped; match coordinates.
    prepared_points = vtk_to_numpy(segmented.GetPoints().GetData()).astype(np.float64)
    key = {tuple(np.round(p, 9)): i for i, p in enumerate(points)}
    to_original = np.array([key.get(tuple(np.round(p, 9)), -1) for p in prepared_points])
    connectivity = vtk_to_numpy(segmented.GetPolys().GetConnectivityArray())
    offsets = vtk_to_numpy(segmented.GetPolys().GetOffsetsArray())
    by_key = {}
    for c in range(len(offsets) - 1):
        corners = tuple(sorted(to_original[connectivity[offsets[c]:offsets[c + 1]]]))
        by_key[corners] = labels[c]
    unmatched_label = labels.max() + 1
    result = np.array([by_key.get(tuple(sorted(face)), unmatched_label) for face in faces])
    return result, int((result == unmatched_label).sum())


def contingency(ours, human, weights):
    _, a = np.unique(ours, return_inverse=True)
    _, b = np.unique(human, return_inverse=True)
    table = np.zeros((a.max() + 1, b.max() + 1))
    np.add.at(table, (a, b), weights)
    return table


def rand_index_error(ours, human):
    table = contingency(ours, human, np.ones(len(ours)))
    pairs = lambda x: (x * (x - 1.0) / 2.0).sum()
    total = pairs(np.array([float(len(ours))]))
    both = pairs(table)
    agree = total + 2.0 * both - pairs(table.sum(axis=1)) - pairs(table.sum(axis=0))
    return 1.0 - agree / total


def hamming(ours, human, areas):
    table = contingency(ours, human, areas)
    total = table.sum()
    missing = 1.0 - table.max(axis=0).sum() / total  # human regions -> best segment
    false_alarm = 1.0 - table.max(axis=1).sum() / total  # our segments -> best human region
    return missing, false_alarm, 0.5 * (missing + false_alarm)


def human_scores(seg_dir, ours, areas):
    """(Rand index error, Rm, Rf, Hamming) of the face labels `ours` against every human
    segmentation in `seg_dir`, and the names of those skipped (label count != face count)."""
    scores, skipped = [], []
    for name in sorted(os.listdir(seg_dir)):
        human = np.loadtxt(os.path.join(seg_dir, name), dtype=np.int64)
        if len(human) != len(ours):
            skipped.append((name, len(human)))
            continue
        scores.append((rand_index_error(ours, human),) + hamming(ours, human, areas))
    return scores, skipped


def main():
    # --inversion, --refine-boundaries, --band-width W: see skeleton_runs.py.
    options = take_options()
    default = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared",
                           "data", "seg_benchmark")
    arguments = sys.argv[1:]
    directory = arguments.pop(0) if arguments and not arguments[0].isdigit() else default
    models = [int(a) for a in arguments] or MODELS
    header = f"{'model':>6} {'faces':>6} {'humans':>6} {'features':>8} {'segments':>8} " \
             f"{'unmatched':>9} {'RandErr':>8} {'Rm':>6} {'Rf':>6} {'Hamming':>7} {'seconds':>7}" \
             f"{' refined rejected refineSec' if options.refine else ''}"
    print(header)
    rows = []
    for model in models:
        path = os.path.join(directory, "off", f"{model}.off")
        points, faces = read_off_faces(path)
        areas = face_areas(points, faces)
        _, skeleton = skeleton_pipeline(path, options)
        start = time.time()
        skeleton.Update()
        seconds = time.time() - start
        ours, unmatched = labels_per_original_face(skeleton.GetOutput(1), points, faces)
        scores, skipped = human_scores(os.path.join(directory, "seg", str(model)), ours, areas)
        for name, count in skipped:
            print(f"  {name}: {count} labels for {len(faces)} faces, skipped")
        mean = np.mean(scores, axis=0)
        rows.append(mean)
        print(f"{model:>6} {len(faces):>6} {len(scores):>6} {skeleton.GetNumberOfFeaturePoints():>8} "
              f"{len(np.unique(ours)):>8} {unmatched:>9} {mean[0]:>8.3f} {mean[1]:>6.3f} "
              f"{mean[2]:>6.3f} {mean[3]:>7.3f} {seconds:>7.2f}" + (
                  f" {skeleton.GetNumberOfRefinedBranches():>7} "
                  f"{skeleton.GetNumberOfRejectedRefinements():>8} "
                  f"{skeleton.GetOutput(0).GetFieldData().GetArray('RefinementSeconds').GetValue(0):>10.4f}"
                  if options.refine else ""))
    mean = np.mean(rows, axis=0)
    print(f"{'mean':>6} {'':>6} {'':>6} {'':>8} {'':>8} {'':>9} {mean[0]:>8.3f} {mean[1]:>6.3f} "
          f"{mean[2]:>6.3f} {mean[3]:>7.3f}")


if __name__ == "__main__":
    main()
