"""What the Python benchmarks share: the vtkMeshSkeleton options they all take on the command
line, and a reader + vtkMeshSkeleton pipeline set up with them.

Options (removed from sys.argv by take_options()):
  --inversion            find the core by the paper's spherical inversion instead of the
                         default flipping (vtkMeshSkeleton.INVERSION)
  --refine-boundaries    move the connecting rings to minimum cuts (SetRefineBoundaries)
  --band-width W         with it, the band's half-width as a fraction of the ring radius
  --rings-from-feature   measure the node rings from PF_i, not from the main tip
                         (SetRingsFromMainTip(False))
  --repair MODE          off, fill-holes, wrap or auto (SetRepair; default: the filter's)
"""
import sys

from meshskeleton import vtkMeshFileReader, vtkMeshSkeleton


class Options:
    inversion = False
    refine = False
    rings_from_feature = False
    band_width = None
    # None: the filter's default; else "off", "fill-holes", "wrap" or "auto".
    repair = None


REPAIR_MODES = {"off": 0, "fill-holes": 1, "wrap": 2, "auto": 3}


def take_options(argv=sys.argv):
    """Parses and removes the shared options from `argv` (in place)."""
    options = Options()
    options.inversion = "--inversion" in argv
    options.refine = "--refine-boundaries" in argv
    options.rings_from_feature = "--rings-from-feature" in argv
    if "--band-width" in argv:
        at = argv.index("--band-width")
        options.band_width = float(argv[at + 1])
        del argv[at:at + 2]
    if "--repair" in argv:
        at = argv.index("--repair")
        options.repair = argv[at + 1]
        if options.repair not in REPAIR_MODES:
            sys.exit(f"--repair: one of {', '.join(REPAIR_MODES)}, not '{options.repair}'")
        del argv[at:at + 2]
    flags = ("--inversion", "--refine-boundaries", "--rings-from-feature")
    argv[:] = [a for a in argv if a not in flags]
    return options


def skeleton_pipeline(path, options):
    """(reader, skeleton) for the mesh file `path`, not updated yet."""
    reader = vtkMeshFileReader()
    reader.SetFileName(path)
    skeleton = vtkMeshSkeleton()
    skeleton.SetInputConnection(reader.GetOutputPort())
    if options.inversion:
        skeleton.SetMirrorMethod(vtkMeshSkeleton.INVERSION)
    if options.rings_from_feature:
        skeleton.SetRingsFromMainTip(False)
    if options.repair is not None:
        skeleton.SetRepair(REPAIR_MODES[options.repair])
    if options.refine:
        skeleton.SetRefineBoundaries(True)
        if options.band_width is not None:
            skeleton.SetRefinementBandWidth(options.band_width)
    return reader, skeleton
