"""A contact sheet: the first meshes of a batch in a grid, each its segmented mesh (translucent,
colored by segment) with its skeleton over it and its name, in one PNG rendered offscreen."""
import math
import os

TILE_PIXELS = 256


def cannot_render():
    """Why this VTK cannot render here (a GLX-only build without an X display), or ''."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL render window)
    window = vtkRenderWindow()
    if window.GetClassName() == "vtkXOpenGLRenderWindow" and not os.environ.get("DISPLAY"):
        return "rendering needs an X display with this VTK (GLX only): run under xvfb-run"
    return ""


def _tile(segmentation_file, skeleton_file, name):
    from vtkmodules.vtkCommonCore import vtkLookupTable
    from vtkmodules.vtkFiltersCore import vtkTubeFilter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTextActor

    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    readers = []
    for path in (segmentation_file, skeleton_file):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        readers.append(reader)
    mesh = readers[0].GetOutput()
    bounds = mesh.GetBounds()
    diagonal = math.dist(bounds[0::2], bounds[1::2]) or 1.0

    segments = mesh.GetPointData().GetArray("SegmentId")
    colors = vtkLookupTable()
    count = int(segments.GetRange()[1]) + 1 if segments else 1
    colors.SetNumberOfTableValues(max(1, count))
    colors.SetHueRange(0.0, 0.9)
    colors.SetSaturationRange(0.45, 0.45)
    colors.SetTableRange(0, max(1, count - 1))
    colors.Build()
    mesh_mapper = vtkPolyDataMapper()
    mesh_mapper.SetInputData(mesh)
    if segments:
        mesh_mapper.SetScalarModeToUsePointFieldData()
        mesh_mapper.SelectColorArray("SegmentId")
        mesh_mapper.SetLookupTable(colors)
        mesh_mapper.UseLookupTableScalarRangeOn()
    else:
        mesh_mapper.ScalarVisibilityOff()
    mesh_actor = vtkActor()
    mesh_actor.SetMapper(mesh_mapper)
    mesh_actor.GetProperty().SetOpacity(0.35)
    renderer.AddActor(mesh_actor)

    tubes = vtkTubeFilter()
    tubes.SetInputConnection(readers[1].GetOutputPort())
    tubes.SetRadius(0.006 * diagonal)
    tubes.SetNumberOfSides(8)
    skeleton_mapper = vtkPolyDataMapper()
    skeleton_mapper.SetInputConnection(tubes.GetOutputPort())
    skeleton_mapper.ScalarVisibilityOff()
    skeleton_actor = vtkActor()
    skeleton_actor.SetMapper(skeleton_mapper)
    skeleton_actor.GetProperty().SetColor(0.8, 0.1, 0.1)
    renderer.AddActor(skeleton_actor)

    label = vtkTextActor()
    label.SetInput(name)
    label.GetTextProperty().SetFontSize(14)
    label.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    label.SetPosition(4, 4)
    renderer.AddViewProp(label)
    renderer.ResetCamera(bounds)  # the whole bounding sphere: long shapes are not cut off
    return renderer, (readers, tubes)


def write(entries, png_file):
    """Renders `entries` ([(segmentation.vtp, skeleton.vtp, name)], at least one) into
    `png_file` (written through a temporary file). Returns '' or why it could not."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkWindowToImageFilter
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

    why = cannot_render()
    if why:
        return why
    columns = math.ceil(math.sqrt(len(entries)))
    rows = math.ceil(len(entries) / columns)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(columns * TILE_PIXELS, rows * TILE_PIXELS)
    background = vtkRenderer()  # white under the tiles, and where the last row has none
    background.SetBackground(1.0, 1.0, 1.0)
    window.AddRenderer(background)
    keep = []
    for i, (segmentation_file, skeleton_file, name) in enumerate(entries):
        renderer, pipeline = _tile(segmentation_file, skeleton_file, name)
        column, row = i % columns, i // columns
        renderer.SetViewport(column / columns, 1.0 - (row + 1) / rows,
                             (column + 1) / columns, 1.0 - row / rows)
        window.AddRenderer(renderer)
        keep.append((renderer, pipeline))
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    temporary = f"{png_file}.tmp-{os.getpid()}.png"
    writer = vtkPNGWriter()
    writer.SetFileName(temporary)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if writer.GetErrorCode() != 0:
        return f"cannot write '{png_file}'"
    os.replace(temporary, png_file)
    return ""
